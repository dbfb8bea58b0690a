# Northfield University: a campus of 16 mapped places (buildings with long names and acronyms, numbered lots and rooms, a bus stop) along one central promenade.
# blind4 held-out world: long real-world-style names, one free connecting region.
name: northfield_campus
description: "Northfield University: a campus of 16 mapped places (buildings with long names and acronyms, numbered lots and rooms, a bus stop) along one central promenade."
bounds: [[0, 0], [64, 20]]
start: promenade
regions:
  - id: promenade
    name: central promenade
    kind: free
    shape: {box: [[0, 8], [64, 12]]}
  - id: hcme
    name: "Hartwell Center for Molecular Engineering (HCME)"
    shape: {box: [[0, 12], [8, 20]]}
  - id: lot_14
    name: "Lot 14 - Faculty/Staff"
    shape: {box: [[8, 12], [16, 20]]}
  - id: lot_7
    name: "Lot 7 - Visitor Pay Parking"
    shape: {box: [[16, 12], [24, 20]]}
  - id: olin_120
    name: "Olin Hall, Room 120"
    shape: {box: [[24, 12], [32, 20]]}
  - id: kessler_library
    name: "Kessler Memorial Library"
    shape: {box: [[32, 12], [40, 20]]}
  - id: tate_union
    name: "Tate Student Union"
    shape: {box: [[40, 12], [48, 20]]}
  - id: beaumont_rec
    name: "Beaumont Recreation & Aquatics Center"
    shape: {box: [[48, 12], [56, 20]]}
  - id: health_services
    name: "Student Health Services - Whitcomb Bldg."
    shape: {box: [[56, 12], [64, 20]]}
  - id: founders_quad
    name: "Founders' Quad"
    shape: {box: [[0, 0], [8, 8]]}
  - id: ridley_stadium
    name: "Ridley Stadium, Gate 4"
    shape: {box: [[8, 0], [16, 8]]}
  - id: harmon_dining
    name: "Harmon Dining Commons"
    shape: {box: [[16, 0], [24, 8]]}
  - id: st_brendans
    name: "St. Brendan's Chapel"
    shape: {box: [[24, 0], [32, 8]]}
  - id: admissions
    name: "Office of Undergraduate Admissions - Welcome Center"
    shape: {box: [[32, 0], [40, 8]]}
  - id: observatory
    name: "McAllister Observatory & Planetarium"
    shape: {box: [[40, 0], [48, 8]]}
  - id: loop_stop_3
    name: "Campus Loop Stop #3 (Elm St. & College Ave.)"
    shape: {box: [[48, 0], [56, 8]]}
  - id: pemberton
    name: "Pemberton Hall (Residence Hall)"
    shape: {box: [[56, 0], [64, 8]]}
connections:
  - [promenade, hcme]
  - [promenade, lot_14]
  - [promenade, lot_7]
  - [promenade, olin_120]
  - [promenade, kessler_library]
  - [promenade, tate_union]
  - [promenade, beaumont_rec]
  - [promenade, health_services]
  - [promenade, founders_quad]
  - [promenade, ridley_stadium]
  - [promenade, harmon_dining]
  - [promenade, st_brendans]
  - [promenade, admissions]
  - [promenade, observatory]
  - [promenade, loop_stop_3]
  - [promenade, pemberton]
