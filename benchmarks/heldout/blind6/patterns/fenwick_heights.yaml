# Fenwick Heights: a city neighbourhood of 16 mapped landmarks with OpenStreetMap-style names along Cedar Avenue.
# blind6 held-out world: real-world-style names, no attributes, one free connecting region.
name: fenwick_heights
description: "Fenwick Heights: a city neighbourhood of 16 mapped landmarks with OpenStreetMap-style names along Cedar Avenue."
bounds: [[0, 0], [64, 20]]
start: cedar_avenue
regions:
  - id: cedar_avenue
    name: "Cedar Avenue"
    kind: free
    shape: {box: [[0, 8], [64, 12]]}
  - id: kwik_fuel
    name: "Kwik Fuel #22 - Alder Rd."
    shape: {box: [[0, 12], [8, 20]]}
  - id: three_sisters
    name: "Three Sisters Bakery & Caf\u00e9"
    shape: {box: [[8, 12], [16, 20]]}
  - id: bus_stop
    name: "Alder Rd @ Pine Hollow Blvd (Stop 4417)"
    shape: {box: [[16, 12], [24, 20]]}
  - id: lucky_seven
    name: "Lucky 7 Laundromat, Unit B"
    shape: {box: [[24, 12], [32, 20]]}
  - id: rosas
    name: "Rosa's Taqueria / Tortilleria"
    shape: {box: [[32, 12], [40, 20]]}
  - id: ps_118
    name: "Fenwick Heights Elementary School - P.S. 118"
    shape: {box: [[40, 12], [48, 20]]}
  - id: two_rivers_vet
    name: "Two Rivers Veterinary Clinic, P.C."
    shape: {box: [[48, 12], [56, 20]]}
  - id: oakmont
    name: "The Oakmont Apartments @ 2400 Cedar Ave."
    shape: {box: [[56, 12], [64, 20]]}
  - id: greenleaf
    name: "Greenleaf Drugs & Sundries - Fenwick"
    shape: {box: [[0, 0], [8, 8]]}
  - id: st_brendans
    name: "St. Brendan's Church of the Holy Cross"
    shape: {box: [[8, 0], [16, 8]]}
  - id: harbor_fcu
    name: "Harbor Federal Credit Union - Cedar Ave. Branch"
    shape: {box: [[16, 0], [24, 8]]}
  - id: hundred_oaks
    name: "Hundred Oaks Park & Dog Run"
    shape: {box: [[24, 0], [32, 8]]}
  - id: station_9
    name: "Fenwick Fire Dept. Station No. 9"
    shape: {box: [[32, 0], [40, 8]]}
  - id: dollar_mart
    name: "Dollar-Mart, 5th & Cedar"
    shape: {box: [[40, 0], [48, 8]]}
  - id: kings_boxing
    name: "King's Boxing & Fitness, 2nd Fl."
    shape: {box: [[48, 0], [56, 8]]}
  - id: pine_hollow_lib
    name: "Pine Hollow Public Library - Fenwick Branch"
    shape: {box: [[56, 0], [64, 8]]}
connections:
  - [cedar_avenue, kwik_fuel]
  - [cedar_avenue, three_sisters]
  - [cedar_avenue, bus_stop]
  - [cedar_avenue, lucky_seven]
  - [cedar_avenue, rosas]
  - [cedar_avenue, ps_118]
  - [cedar_avenue, two_rivers_vet]
  - [cedar_avenue, oakmont]
  - [cedar_avenue, greenleaf]
  - [cedar_avenue, st_brendans]
  - [cedar_avenue, harbor_fcu]
  - [cedar_avenue, hundred_oaks]
  - [cedar_avenue, station_9]
  - [cedar_avenue, dollar_mart]
  - [cedar_avenue, kings_boxing]
  - [cedar_avenue, pine_hollow_lib]
