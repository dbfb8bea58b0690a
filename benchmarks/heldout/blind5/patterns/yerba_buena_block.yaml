# Yerba Buena block: a downtown city block of 16 mapped places with brand and proper names (hotel, ATM, pharmacy, cafe, cinema, shops, hospital, post office, fire station, library, gym, parking) along Market Street.
# blind5 held-out world: real-world-style names, one free connecting region.
name: yerba_buena_block
description: "Yerba Buena block: a downtown city block of 16 mapped places with brand and proper names (hotel, ATM, pharmacy, cafe, cinema, shops, hospital, post office, fire station, library, gym, parking) along Market Street."
bounds: [[0, 0], [64, 20]]
start: market_street
regions:
  - id: market_street
    name: Market Street
    kind: free
    shape: {box: [[0, 8], [64, 12]]}
  - id: holiday_inn
    name: "Holiday Inn Express & Suites Downtown"
    shape: {box: [[0, 12], [8, 20]]}
  - id: wells_fargo
    name: "Wells Fargo ATM - 5th & Mission"
    shape: {box: [[8, 12], [16, 20]]}
  - id: walgreens
    name: "Walgreens #4410"
    shape: {box: [[16, 12], [24, 20]]}
  - id: blue_bottle
    name: "Blue Bottle (Mint Plaza)"
    shape: {box: [[24, 12], [32, 20]]}
  - id: chipotle
    name: "Chipotle #1187"
    shape: {box: [[32, 12], [40, 20]]}
  - id: amc_metreon
    name: "AMC Metreon 16"
    shape: {box: [[40, 12], [48, 20]]}
  - id: home_depot
    name: "The Home Depot, Store 6218"
    shape: {box: [[48, 12], [56, 20]]}
  - id: trader_joes
    name: "Trader Joe's #236"
    shape: {box: [[56, 12], [64, 20]]}
  - id: fedex_office
    name: "FedEx Office #0172"
    shape: {box: [[0, 0], [8, 8]]}
  - id: st_marys
    name: "St. Mary's Medical Center"
    shape: {box: [[8, 0], [16, 8]]}
  - id: usps_rincon
    name: "USPS - Rincon Finance Station"
    shape: {box: [[16, 0], [24, 8]]}
  - id: engine_13
    name: "SFFD Engine Co. 13"
    shape: {box: [[24, 0], [32, 8]]}
  - id: okafor_branch
    name: "Lillian Okafor Branch"
    shape: {box: [[32, 0], [40, 8]]}
  - id: equinox
    name: "Equinox Sports Club Downtown"
    shape: {box: [[40, 0], [48, 8]]}
  - id: impark_118
    name: "Impark #118 (Mission & 4th)"
    shape: {box: [[48, 0], [56, 8]]}
  - id: barnes_noble
    name: "Barnes & Noble - Yerba Buena"
    shape: {box: [[56, 0], [64, 8]]}
connections:
  - [market_street, holiday_inn]
  - [market_street, wells_fargo]
  - [market_street, walgreens]
  - [market_street, blue_bottle]
  - [market_street, chipotle]
  - [market_street, amc_metreon]
  - [market_street, home_depot]
  - [market_street, trader_joes]
  - [market_street, fedex_office]
  - [market_street, st_marys]
  - [market_street, usps_rincon]
  - [market_street, engine_13]
  - [market_street, okafor_branch]
  - [market_street, equinox]
  - [market_street, impark_118]
  - [market_street, barnes_noble]
