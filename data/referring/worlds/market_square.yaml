# An invented market square whose places carry long proper names of shops, pubs, chains with store numbers,
# a street corner and a cemetery, for partial and informal references (data/referring/README.md).
name: market square
description: Four blocks around the market square.
bounds: [[0, 0], [40, 20]]
start: square
regions:
  - id: square
    name: Market Square
    shape: {box: [[0, 0], [8, 20]]}
  - id: kowalski_plumbing
    name: Kowalski Bros. Plumbing Supply
    shape: {box: [[8, 0], [16, 5]]}
  - id: mama_rosas
    name: Mama Rosa's Trattoria & Bar
    shape: {box: [[16, 0], [24, 5]]}
  - id: mcginty
    name: McGinty's Irish Pub
    shape: {box: [[24, 0], [32, 5]]}
  - id: cvs_118
    name: "CVS Pharmacy #118"
    shape: {box: [[32, 0], [40, 5]]}
  - id: peets_elm
    name: "Peet's Coffee @ Elm St"
    shape: {box: [[8, 5], [16, 10]]}
  - id: peets_oak
    name: "Peet's Coffee @ Oak Ave"
    shape: {box: [[16, 5], [24, 10]]}
  - id: residences
    name: The Residences at 12 Mill Rd.
    shape: {box: [[24, 5], [32, 10]]}
  - id: st_anne
    name: St. Anne & St. Joachim Cemetery
    shape: {box: [[32, 5], [40, 10]]}
  - id: greenfield_library
    name: Greenfield Public Library
    shape: {box: [[8, 10], [16, 15]]}
  - id: holiday_inn
    name: Holiday Inn Express & Suites - Harbor Blvd.
    shape: {box: [[16, 10], [24, 15]]}
  - id: riverside_mall_court
    name: Riverside Mall Food Court
    shape: {box: [[24, 10], [32, 15]]}
  - id: bellas_bakery
    name: Bella's Bakery
    shape: {box: [[32, 10], [40, 15]]}
  - id: bellas_boutique
    name: Bella's Boutique
    shape: {box: [[8, 15], [24, 20]]}
  - id: oconnor_park
    name: O'Connor Memorial Park
    shape: {box: [[24, 15], [40, 20]]}
