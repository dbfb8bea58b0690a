# A stretch of Lakeshore Boulevard with shops, a church and a bus stop, named as on OpenStreetMap. Used by data/patterns_unseen.jsonl (mission commands written for tests only, never learned).
name: lakeshore_blvd
description: A stretch of Lakeshore Boulevard with shops, a church and a bus stop,
  named as on OpenStreetMap.
bounds:
- - 0
  - 0
- - 40
  - 8
start: street
regions:
- id: street
  name: boulevard
  kind: free
  shape:
    box:
    - - 0
      - 0
    - - 40
      - 4
- id: tony_s_deli_grocery
  name: Tony's Deli & Grocery
  shape:
    box:
    - - 0
      - 4
    - - 4
      - 8
- id: n5th_ave_lakeshore_blvd
  name: 5th Ave @ Lakeshore Blvd
  shape:
    box:
    - - 4
      - 4
    - - 8
      - 8
- id: st_brigid_s_church
  name: St. Brigid's Church
  shape:
    box:
    - - 8
      - 4
    - - 12
      - 8
- id: corner_books_ltd
  name: Corner Books, Ltd.
  shape:
    box:
    - - 12
      - 4
    - - 16
      - 8
- id: hotel_marquette_downtown
  name: Hotel Marquette - Downtown
  shape:
    box:
    - - 16
      - 4
    - - 20
      - 8
- id: kessler_pharmacy_12
  name: 'Kessler Pharmacy #12'
  shape:
    box:
    - - 20
      - 4
    - - 24
      - 8
- id: lakeview_park_playground
  name: Lakeview Park Playground
  shape:
    box:
    - - 24
      - 4
    - - 28
      - 8
- id: n1st_street_parking_garage
  name: 1st Street Parking Garage
  shape:
    box:
    - - 28
      - 4
    - - 32
      - 8
- id: dunmore_sons_hardware
  name: Dunmore & Sons Hardware
  shape:
    box:
    - - 32
      - 4
    - - 36
      - 8
- id: cafe_rosalind
  name: Café Rosalind
  shape:
    box:
    - - 36
      - 4
    - - 40
      - 8
connections:
- - street
  - tony_s_deli_grocery
- - street
  - n5th_ave_lakeshore_blvd
- - street
  - st_brigid_s_church
- - street
  - corner_books_ltd
- - street
  - hotel_marquette_downtown
- - street
  - kessler_pharmacy_12
- - street
  - lakeview_park_playground
- - street
  - n1st_street_parking_garage
- - street
  - dunmore_sons_hardware
- - street
  - cafe_rosalind
