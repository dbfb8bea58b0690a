# A waterfront district: a hospital with two towers, a ferry terminal, shops, a motel and street corners.
# Written after the short-form rules, to check them (benchmarks/short_names.py --data
# data/referring/short_names_check.jsonl): long proper names, no aliases.
name: harwick waterfront
description: "A waterfront district: a hospital with two towers, a ferry terminal, shops, a motel and street corners."
bounds: [[0, 0], [36, 24]]
start: ferry_terminal
regions:
  - id: mercy_east
    name: "Mercy General Hospital - East Tower"
    shape: {box: [[0, 0], [6, 6]]}
  - id: mercy_west
    name: "Mercy General Hospital - West Tower"
    shape: {box: [[6, 0], [12, 6]]}
  - id: ferry_terminal
    name: "Pier 39 Ferry Terminal"
    shape: {box: [[12, 0], [18, 6]]}
  - id: chipotle
    name: "Chipotle Mexican Grill #1875"
    shape: {box: [[18, 0], [24, 6]]}
  - id: luckys
    name: "Lucky's Market & Deli"
    shape: {box: [[24, 0], [30, 6]]}
  - id: harbor_at_pier
    name: "Harbor Blvd @ Pier Rd"
    shape: {box: [[30, 0], [36, 6]]}
  - id: washington_5th
    name: "Washington St & 5th Ave"
    shape: {box: [[0, 6], [6, 12]]}
  - id: patel_dental
    name: "Dr. Patel's Family Dental"
    shape: {box: [[6, 6], [12, 12]]}
  - id: wells_fargo
    name: "Wells Fargo ATM - Harbor Blvd."
    shape: {box: [[12, 6], [18, 12]]}
  - id: starlight
    name: "Starlight Motel"
    shape: {box: [[18, 6], [24, 12]]}
  - id: comfort_inn
    name: "Comfort Inn & Suites Waterfront"
    shape: {box: [[24, 6], [30, 12]]}
  - id: aquarium
    name: "Aquarium of the Bay"
    shape: {box: [[30, 6], [36, 12]]}
  - id: captain_mikes
    name: "Captain Mike's Fish & Chips"
    shape: {box: [[0, 12], [6, 18]]}
  - id: lighthouse
    name: "The Lighthouse Bar & Grill"
    shape: {box: [[6, 12], [12, 18]]}
  - id: maritime_museum
    name: "Harwick Maritime Museum"
    shape: {box: [[12, 12], [18, 18]]}
  - id: st_jude
    name: "St. Jude's Catholic Church"
    shape: {box: [[18, 12], [24, 18]]}
  - id: post_office
    name: "US Post Office - Harwick Station"
    shape: {box: [[24, 12], [30, 18]]}
  - id: fedex
    name: "FedEx Office Print & Ship Center"
    shape: {box: [[30, 12], [36, 18]]}
  - id: hertz
    name: "Hertz Car Rental, Terminal B"
    shape: {box: [[0, 18], [6, 24]]}
  - id: daycare
    name: "Little Sprouts Daycare"
    shape: {box: [[6, 18], [12, 24]]}
  - id: bay_view
    name: "Bay View Apartments, Bldg 4"
    shape: {box: [[12, 18], [18, 24]]}
  - id: golds_gym
    name: "Gold's Gym Waterfront"
    shape: {box: [[18, 18], [24, 24]]}
