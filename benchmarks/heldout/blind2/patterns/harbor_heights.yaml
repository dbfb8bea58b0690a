# Blind held-out world (blind2), mission-pattern commands.
name: harbor_heights
description: 'A dense midtown block along Broadway: shops, a clinic, a church, a school
  and a station.'
bounds:
- - 0
  - 0
- - 36
  - 20
start: broadway
regions:
- id: broadway
  name: Broadway
  aliases:
  - the street
  kind: free
  shape:
    box:
    - - 0
      - 8
    - - 36
      - 12
- id: stop_and_shop
  name: Stop & Shop
  shape:
    box:
    - - 0.0
      - 12
    - - 6.0
      - 20
- id: seventh_ave_w42
  name: 7th Ave @ W 42nd St
  aliases:
  - 7th and 42nd
  shape:
    box:
    - - 6.0
      - 12
    - - 12.0
      - 20
- id: dr_lee_dental
  name: Dr. Lee's Dental Clinic
  shape:
    box:
    - - 12.0
      - 12
    - - 18.0
      - 20
- id: omalleys_pub
  name: O'Malley's Pub & Grill
  shape:
    box:
    - - 18.0
      - 12
    - - 24.0
      - 20
- id: st_marys_church
  name: St. Mary's Church
  shape:
    box:
    - - 24.0
      - 12
    - - 30.0
      - 20
- id: cvs_fifth_st
  name: CVS Pharmacy - 5th St.
  shape:
    box:
    - - 30.0
      - 12
    - - 36.0
      - 20
- id: ps_118
  name: P.S. 118 Elementary School
  shape:
    box:
    - - 0.0
      - 0
    - - 6.0
      - 8
- id: hudson_station
  name: Hudson Yards Station - Platform 2
  shape:
    box:
    - - 6.0
      - 0
    - - 12.0
      - 8
- id: fitness_24h
  name: 24-Hour Fitness
  shape:
    box:
    - - 12.0
      - 0
    - - 18.0
      - 8
- id: home_depot_canal
  name: The Home Depot @ Canal St.
  shape:
    box:
    - - 18.0
      - 0
    - - 24.0
      - 8
- id: marriott_downtown
  name: Courtyard by Marriott, Downtown
  shape:
    box:
    - - 24.0
      - 0
    - - 30.0
      - 8
- id: bens_bagels
  name: Ben's Bagels & Co.
  shape:
    box:
    - - 30.0
      - 0
    - - 36.0
      - 8
connections:
- - broadway
  - stop_and_shop
- - broadway
  - seventh_ave_w42
- - broadway
  - dr_lee_dental
- - broadway
  - omalleys_pub
- - broadway
  - st_marys_church
- - broadway
  - cvs_fifth_st
- - broadway
  - ps_118
- - broadway
  - hudson_station
- - broadway
  - fitness_24h
- - broadway
  - home_depot_canal
- - broadway
  - marriott_downtown
- - broadway
  - bens_bagels
