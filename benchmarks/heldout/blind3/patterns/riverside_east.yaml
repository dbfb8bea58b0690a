# Riverside East: a city district of 16 mapped places (chains with branch suffixes, corners, digits) along one street.
# blind3 held-out world: long real-world-style names, one free street.
name: riverside_east
description: "Riverside East: a city district of 16 mapped places (chains with branch suffixes, corners, digits) along one street."
bounds: [[0, 0], [64, 20]]
start: street
regions:
  - id: street
    name: street
    kind: free
    shape: {box: [[0, 8], [64, 12]]}
  - id: ext_stay
    name: "Extended Stay America - Riverside - Univ. Blvd."
    shape: {box: [[0, 12], [8, 20]]}
  - id: pier_39
    name: "Pier 39"
    shape: {box: [[8, 12], [16, 20]]}
  - id: joes_crab
    name: "Joe's Crab Shack, Harbor Point"
    shape: {box: [[16, 12], [24, 20]]}
  - id: five_guys
    name: "Five Guys"
    shape: {box: [[24, 12], [32, 20]]}
  - id: sisters_bakery
    name: "Sisters Bakery"
    shape: {box: [[32, 12], [40, 20]]}
  - id: main_3rd
    name: "Main St @ 3rd Ave"
    shape: {box: [[40, 12], [48, 20]]}
  - id: commons_1920
    name: "1920 Commons"
    shape: {box: [[48, 12], [56, 20]]}
  - id: bed_bath
    name: "Bed Bath & Beyond - Riverside Plaza"
    shape: {box: [[56, 12], [64, 20]]}
  - id: ups_store
    name: "The UPS Store #4471"
    shape: {box: [[0, 0], [8, 8]]}
  - id: st_marys
    name: "St. Mary's Medical Center - East Campus"
    shape: {box: [[8, 0], [16, 8]]}
  - id: trader_joes
    name: "Trader Joe's"
    shape: {box: [[16, 0], [24, 8]]}
  - id: ac_hotel
    name: "AC Hotel by Marriott Riverside/Downtown"
    shape: {box: [[24, 0], [32, 8]]}
  - id: walgreens
    name: "Walgreens Pharmacy - Harbor Rd."
    shape: {box: [[32, 0], [40, 8]]}
  - id: library
    name: "Riverside Public Library, Eastgate Branch"
    shape: {box: [[40, 0], [48, 8]]}
  - id: dicks
    name: "Dick's Sporting Goods"
    shape: {box: [[48, 0], [56, 8]]}
  - id: harbor_pine
    name: "Harbor Blvd. @ Pine St."
    shape: {box: [[56, 0], [64, 8]]}
connections:
  - [street, ext_stay]
  - [street, pier_39]
  - [street, joes_crab]
  - [street, five_guys]
  - [street, sisters_bakery]
  - [street, main_3rd]
  - [street, commons_1920]
  - [street, bed_bath]
  - [street, ups_store]
  - [street, st_marys]
  - [street, trader_joes]
  - [street, ac_hotel]
  - [street, walgreens]
  - [street, library]
  - [street, dicks]
  - [street, harbor_pine]
