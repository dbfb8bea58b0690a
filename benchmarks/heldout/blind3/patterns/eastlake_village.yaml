# Eastlake Village: a city district of 16 mapped places (chains with branch suffixes, corners, digits) along one street.
# blind3 held-out world: long real-world-style names, one free street.
name: eastlake_village
description: "Eastlake Village: a city district of 16 mapped places (chains with branch suffixes, corners, digits) along one street."
bounds: [[0, 0], [64, 20]]
start: street
regions:
  - id: street
    name: street
    kind: free
    shape: {box: [[0, 8], [64, 12]]}
  - id: chick_fil_a
    name: "Chick-fil-A - Eastlake Mall"
    shape: {box: [[0, 12], [8, 20]]}
  - id: cvs
    name: "CVS Pharmacy #2280, Lakeview Rd."
    shape: {box: [[8, 12], [16, 20]]}
  - id: pho_24
    name: "Pho 24"
    shape: {box: [[16, 12], [24, 20]]}
  - id: sams_club
    name: "Sam's Club - Eastlake"
    shape: {box: [[24, 12], [32, 20]]}
  - id: ben_jerrys
    name: "Ben & Jerry's"
    shape: {box: [[32, 12], [40, 20]]}
  - id: lake_oak
    name: "Lake Ave @ Oak St"
    shape: {box: [[40, 12], [48, 20]]}
  - id: holiday_inn
    name: "Holiday Inn Express & Suites - Eastlake - Airport Rd."
    shape: {box: [[48, 12], [56, 20]]}
  - id: barnes_noble
    name: "Barnes & Noble, Eastlake Mall"
    shape: {box: [[56, 12], [64, 20]]}
  - id: five_points
    name: "Five Points Station"
    shape: {box: [[0, 0], [8, 8]]}
  - id: ymca
    name: "YMCA - Eastlake Family Branch"
    shape: {box: [[8, 0], [16, 8]]}
  - id: degrees_800
    name: "800 Degrees Woodfired Kitchen"
    shape: {box: [[16, 0], [24, 8]]}
  - id: st_johns
    name: "St. John's Lutheran Church"
    shape: {box: [[24, 0], [32, 8]]}
  - id: ace_hardware
    name: "Ace Hardware / Eastlake Garden Center"
    shape: {box: [[32, 0], [40, 8]]}
  - id: dr_patel
    name: "Dr. Patel's Family Dentistry"
    shape: {box: [[40, 0], [48, 8]]}
  - id: two_brothers
    name: "Two Brothers Deli & Grill"
    shape: {box: [[48, 0], [56, 8]]}
  - id: kroger
    name: "Kroger Marketplace, 1150 Lake Ave."
    shape: {box: [[56, 0], [64, 8]]}
connections:
  - [street, chick_fil_a]
  - [street, cvs]
  - [street, pho_24]
  - [street, sams_club]
  - [street, ben_jerrys]
  - [street, lake_oak]
  - [street, holiday_inn]
  - [street, barnes_noble]
  - [street, five_points]
  - [street, ymca]
  - [street, degrees_800]
  - [street, st_johns]
  - [street, ace_hardware]
  - [street, dr_patel]
  - [street, two_brothers]
  - [street, kroger]
