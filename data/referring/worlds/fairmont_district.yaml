# A city district of hotels, shops and street corners, names as a mapping service gives them.
# Invented for the short-form names benchmark (benchmarks/short_names.py): long proper names, no
# aliases; people refer to them by short forms (data/referring/short_names.jsonl).
name: fairmont district
description: "A city district of hotels, shops and street corners, names as a mapping service gives them."
bounds: [[0, 0], [36, 24]]
start: extended_stay
regions:
  - id: extended_stay
    name: "Extended Stay America - Fairmont - Univ. Blvd."
    shape: {box: [[0, 0], [6, 6]]}
  - id: hi_express_airport
    name: "Holiday Inn Express & Suites - Airport Rd."
    shape: {box: [[6, 0], [12, 6]]}
  - id: hi_downtown
    name: "Holiday Inn Fairmont Downtown"
    shape: {box: [[12, 0], [18, 6]]}
  - id: kroger
    name: "Kroger Marketplace, 1150 Lake Ave."
    shape: {box: [[18, 0], [24, 6]]}
  - id: main_at_3rd
    name: "Main St @ 3rd Ave"
    shape: {box: [[24, 0], [30, 6]]}
  - id: elm_and_oak
    name: "Elm St & Oak Blvd"
    shape: {box: [[30, 0], [36, 6]]}
  - id: st_catherine
    name: "St. Catherine's Hospital"
    shape: {box: [[0, 6], [6, 12]]}
  - id: ups_store
    name: "The UPS Store #4471"
    shape: {box: [[6, 6], [12, 12]]}
  - id: crab_shack
    name: "Joe's Crab Shack, Harbor Point"
    shape: {box: [[12, 6], [18, 12]]}
  - id: sisters_bakery
    name: "Sisters Bakery"
    shape: {box: [[18, 6], [24, 12]]}
  - id: target_north
    name: "Target - Fairmont North"
    shape: {box: [[24, 6], [30, 12]]}
  - id: subway
    name: "Subway #2210"
    shape: {box: [[30, 6], [36, 12]]}
  - id: five_guys
    name: "Five Guys Burgers and Fries"
    shape: {box: [[0, 12], [6, 18]]}
  - id: commons
    name: "The Commons at Willow Creek"
    shape: {box: [[6, 12], [12, 18]]}
  - id: city_hall
    name: "Fairmont City Hall"
    shape: {box: [[12, 12], [18, 18]]}
  - id: library
    name: "Fairmont Public Library - Main Branch"
    shape: {box: [[18, 12], [24, 18]]}
  - id: walgreens_lake
    name: "Walgreens #9921 - Lake Ave."
    shape: {box: [[24, 12], [30, 18]]}
  - id: walgreens_elm
    name: "Walgreens - Elm St."
    shape: {box: [[30, 12], [36, 18]]}
  - id: riverside_park
    name: "Riverside Park & Boat Launch"
    shape: {box: [[0, 18], [6, 24]]}
  - id: mfa
    name: "Museum of Fine Arts Fairmont"
    shape: {box: [[6, 18], [12, 24]]}
  - id: pnc_bank
    name: "PNC Bank - Oak Blvd. Branch"
    shape: {box: [[12, 18], [18, 24]]}
  - id: greyhound
    name: "Greyhound Bus Station, 22 Depot St."
    shape: {box: [[18, 18], [24, 24]]}
