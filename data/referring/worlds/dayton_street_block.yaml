# A US downtown block of chain stores, names as a mapping service gives them.
# Written by data/referring/make_brand_worlds.py.
name: dayton street block
description: A US downtown block of chain stores, names as a mapping service gives
  them.
bounds:
- - 0
  - 0
- - 36
  - 24
start: courtyard
regions:
- id: courtyard
  name: Courtyard by Marriott Dayton Street
  shape:
    box:
    - - 0
      - 0
    - - 6
      - 6
- id: hilton_garden
  name: Hilton Garden Inn Downtown - 5th Ave
  shape:
    box:
    - - 6
      - 0
    - - 12
      - 6
- id: wells_atm
  name: Wells Fargo ATM - Dayton & 5th
  shape:
    box:
    - - 12
      - 0
    - - 18
      - 6
- id: walgreens
  name: 'Walgreens #04471'
  shape:
    box:
    - - 18
      - 0
    - - 24
      - 6
- id: dunkin
  name: Dunkin' - 5th St
  shape:
    box:
    - - 24
      - 0
    - - 30
      - 6
- id: chipotle
  name: Chipotle - Dayton St.
  shape:
    box:
    - - 30
      - 0
    - - 36
      - 6
- id: amc
  name: AMC Dayton 12
  shape:
    box:
    - - 0
      - 6
    - - 6
      - 12
- id: ace
  name: 'Ace - Dayton Street #1182'
  shape:
    box:
    - - 6
      - 6
    - - 12
      - 12
- id: trader_joes
  name: 'Trader Joe''s #552'
  shape:
    box:
    - - 12
      - 6
    - - 18
      - 12
- id: fedex_office
  name: 'FedEx Office #2231'
  shape:
    box:
    - - 18
      - 6
    - - 24
      - 12
- id: planet_fitness
  name: Planet Fitness - Downtown Dayton
  shape:
    box:
    - - 24
      - 6
    - - 30
      - 12
- id: laz
  name: LAZ - 5th Street Garage
  shape:
    box:
    - - 30
      - 6
    - - 36
      - 12
- id: booksamillion
  name: 'Books-A-Million #310'
  shape:
    box:
    - - 0
      - 12
    - - 6
      - 18
- id: verizon
  name: Verizon - Cellular Sales
  shape:
    box:
    - - 6
      - 12
    - - 12
      - 18
- id: chevron
  name: 'Chevron #90211'
  shape:
    box:
    - - 12
      - 12
    - - 18
      - 18
- id: target
  name: Target - Dayton Downtown
  shape:
    box:
    - - 18
      - 12
    - - 24
      - 18
- id: mcdonalds
  name: McDonald's - 5th & Dayton
  shape:
    box:
    - - 24
      - 12
    - - 30
      - 18
- id: jersey_mikes
  name: Jersey Mike's - Dayton St
  shape:
    box:
    - - 30
      - 12
    - - 36
      - 18
- id: sherwin
  name: 'Sherwin-Williams Paint Store #3391'
  shape:
    box:
    - - 0
      - 18
    - - 6
      - 24
- id: gnc
  name: GNC - Dayton Street
  shape:
    box:
    - - 6
      - 18
    - - 12
      - 24
- id: ulta
  name: Ulta Beauty
  shape:
    box:
    - - 12
      - 18
    - - 18
      - 24
- id: supercuts
  name: Supercuts - Dayton
  shape:
    box:
    - - 18
      - 18
    - - 24
      - 24
- id: bofa
  name: Bank of America Financial Center
  shape:
    box:
    - - 24
      - 18
    - - 30
      - 24
- id: ross
  name: Ross Dress for Less
  shape:
    box:
    - - 30
      - 18
    - - 36
      - 24
