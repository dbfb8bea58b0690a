# Held-out world for mission-pattern commands (written blind).
name: college_town
description: Main St. of a small college town, shops and services on both sides of the street.
bounds:
- - 0
  - 0
- - 36
  - 20
start: main_street
regions:
- id: main_street
  name: Main St.
  aliases:
  - Main Street
  kind: free
  shape:
    box:
    - - 0
      - 8
    - - 36
      - 12
- id: ben_jerrys
  name: Ben & Jerry's - College Ave.
  shape:
    box:
    - - 0
      - 12
    - - 6
      - 20
- id: hillcrest_grill
  name: Hillcrest Sports Bar & Grill
  shape:
    box:
    - - 6
      - 12
    - - 12
      - 20
- id: westgate_food_court
  name: Westgate Mall Food Court
  shape:
    box:
    - - 12
      - 12
    - - 18
      - 20
- id: maple_fifth_garage
  name: Maple & 5th Parking Garage
  shape:
    box:
    - - 18
      - 12
    - - 24
      - 20
- id: st_judes_church
  name: St. Jude's Episcopal Church
  shape:
    box:
    - - 24
      - 12
    - - 30
      - 20
- id: two_brothers_hardware
  name: Two Brothers Hardware
  shape:
    box:
    - - 30
      - 12
    - - 36
      - 20
- id: comfort_inn
  name: Comfort Inn & Suites - Airport Rd.
  shape:
    box:
    - - 0
      - 0
    - - 6
      - 8
- id: laundromat_22nd
  name: 22nd Street Laundromat
  shape:
    box:
    - - 6
      - 0
    - - 12
      - 8
- id: blue_heron_books
  name: Blue Heron Books/Cafe
  shape:
    box:
    - - 12
      - 0
    - - 18
      - 8
- id: omalleys_pub
  name: O'Malley's Irish Pub
  shape:
    box:
    - - 18
      - 0
    - - 24
      - 8
- id: jefferson_school
  name: Jefferson Middle School
  shape:
    box:
    - - 24
      - 0
    - - 30
      - 8
- id: fire_station_9
  name: Fire Station No. 9
  shape:
    box:
    - - 30
      - 0
    - - 36
      - 8
connections:
- - main_street
  - ben_jerrys
- - main_street
  - hillcrest_grill
- - main_street
  - westgate_food_court
- - main_street
  - maple_fifth_garage
- - main_street
  - st_judes_church
- - main_street
  - two_brothers_hardware
- - main_street
  - comfort_inn
- - main_street
  - laundromat_22nd
- - main_street
  - blue_heron_books
- - main_street
  - omalleys_pub
- - main_street
  - jefferson_school
- - main_street
  - fire_station_9
- - jefferson_school
  - fire_station_9
