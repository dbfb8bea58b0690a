# Blind held-out world (blind2), mission-pattern commands.
name: maple_grove
description: 'A suburban main street along Maple Avenue: a bank, groceries, a post
  office, fast food and city offices.'
bounds:
- - 0
  - 0
- - 42
  - 20
start: maple_avenue
regions:
- id: maple_avenue
  name: Maple Avenue
  aliases:
  - Maple Ave.
  kind: free
  shape:
    box:
    - - 0
      - 8
    - - 42
      - 12
- id: trader_joes
  name: Trader Joe's
  shape:
    box:
    - - 0.0
      - 12
    - - 6.0
      - 20
- id: main_at_3rd
  name: Main St @ 3rd Ave
  shape:
    box:
    - - 6.0
      - 12
    - - 12.0
      - 20
- id: wells_fargo_maple
  name: Wells Fargo Bank - Maple Branch
  shape:
    box:
    - - 12.0
      - 12
    - - 18.0
      - 20
- id: kaiser_urgent_care
  name: Kaiser Permanente Urgent Care
  shape:
    box:
    - - 18.0
      - 12
    - - 24.0
      - 20
- id: att_store
  name: AT&T Store
  shape:
    box:
    - - 24.0
      - 12
    - - 30.0
      - 20
- id: lowes
  name: Lowe's Home Improvement
  shape:
    box:
    - - 30.0
      - 12
    - - 36.0
      - 20
- id: elm_post_office
  name: Elm St. Post Office
  shape:
    box:
    - - 36.0
      - 12
    - - 42.0
      - 20
- id: mcdonalds_1022
  name: 'McDonald''s #1022'
  shape:
    box:
    - - 0.0
      - 0
    - - 7.0
      - 8
- id: whole_foods_elm
  name: Whole Foods Market, Elm Plaza
  shape:
    box:
    - - 7.0
      - 0
    - - 14.0
      - 8
- id: dunkin
  name: Dunkin' Donuts
  shape:
    box:
    - - 14.0
      - 0
    - - 21.0
      - 8
- id: dr_patel_eye
  name: Dr. Patel's Eye Care
  shape:
    box:
    - - 21.0
      - 0
    - - 28.0
      - 8
- id: city_hall_annex
  name: Building 7 - City Hall Annex
  shape:
    box:
    - - 28.0
      - 0
    - - 35.0
      - 8
- id: h_and_m
  name: H&M
  shape:
    box:
    - - 35.0
      - 0
    - - 42.0
      - 8
connections:
- - maple_avenue
  - trader_joes
- - maple_avenue
  - main_at_3rd
- - maple_avenue
  - wells_fargo_maple
- - maple_avenue
  - kaiser_urgent_care
- - maple_avenue
  - att_store
- - maple_avenue
  - lowes
- - maple_avenue
  - elm_post_office
- - maple_avenue
  - mcdonalds_1022
- - maple_avenue
  - whole_foods_elm
- - maple_avenue
  - dunkin
- - maple_avenue
  - dr_patel_eye
- - maple_avenue
  - city_hall_annex
- - maple_avenue
  - h_and_m
