# A university campus: halls, a library, a clinic, garages and dining.
# Invented for the short-form names benchmark (benchmarks/short_names.py): long proper names, no
# aliases; people refer to them by short forms (data/referring/short_names.jsonl).
name: alder campus
description: "A university campus: halls, a library, a clinic, garages and dining."
bounds: [[0, 0], [36, 24]]
start: lowell_hall
regions:
  - id: lowell_hall
    name: "Harriet Lowell Hall of Engineering"
    shape: {box: [[0, 0], [6, 6]]}
  - id: health_center
    name: "Okafor Student Health Center"
    shape: {box: [[6, 0], [12, 6]]}
  - id: osei_library
    name: "Dr. Miriam Osei Library & Learning Commons"
    shape: {box: [[12, 0], [18, 6]]}
  - id: grant_stadium
    name: "Tobias Grant Memorial Stadium"
    shape: {box: [[18, 0], [24, 6]]}
  - id: wexley_res
    name: "Wexley Residence Hall"
    shape: {box: [[24, 0], [30, 6]]}
  - id: pruitt_res
    name: "Pruitt Residence Hall"
    shape: {box: [[30, 0], [36, 6]]}
  - id: marine_sciences
    name: "Center for Marine Sciences (CMS)"
    shape: {box: [[0, 6], [6, 12]]}
  - id: kellerman
    name: "School of Business - Kellerman Bldg."
    shape: {box: [[6, 6], [12, 12]]}
  - id: st_brendan
    name: "St. Brendan's Chapel"
    shape: {box: [[12, 6], [18, 12]]}
  - id: bean_counter
    name: "The Bean Counter Cafe"
    shape: {box: [[18, 6], [24, 12]]}
  - id: campus_police
    name: "Campus Police & Safety Office"
    shape: {box: [[24, 6], [30, 12]]}
  - id: north_garage
    name: "North Parking Garage (Lot C)"
    shape: {box: [[30, 6], [36, 12]]}
  - id: south_garage
    name: "South Parking Garage (Lot F)"
    shape: {box: [[0, 12], [6, 18]]}
  - id: bookstore
    name: "Alder University Bookstore"
    shape: {box: [[6, 12], [12, 18]]}
  - id: fitzgerald_pac
    name: "Fitzgerald Center for the Performing Arts"
    shape: {box: [[12, 12], [18, 18]]}
  - id: ramirez_dining
    name: "Ramirez Dining Commons"
    shape: {box: [[18, 12], [24, 18]]}
  - id: main_quad
    name: "The Main Quad"
    shape: {box: [[24, 12], [30, 18]]}
  - id: college_and_pine
    name: "College Ave & Pine St"
    shape: {box: [[30, 12], [36, 18]]}
  - id: aquatic_center
    name: "Lindqvist Aquatic Center"
    shape: {box: [[0, 18], [6, 24]]}
  - id: admissions
    name: "Office of Undergraduate Admissions - Welcome Center"
    shape: {box: [[6, 18], [12, 24]]}
