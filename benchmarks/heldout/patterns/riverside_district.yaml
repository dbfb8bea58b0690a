# Held-out world for mission-pattern commands (written blind).
name: riverside_district
description: 'A riverside downtown block: a hotel, a hospital, shops and a station along Commerce Street.'
bounds:
- - 0
  - 0
- - 36
  - 20
start: commerce_street
regions:
- id: commerce_street
  name: Commerce Street
  aliases:
  - Commerce St.
  kind: free
  shape:
    box:
    - - 0
      - 8
    - - 36
      - 12
- id: grand_union_hotel
  name: Grand Union Hotel & Suites - Riverside
  shape:
    box:
    - - 0
      - 12
    - - 6
      - 20
  aliases:
  - Grand Union Hotel
- id: st_agnes_hospital
  name: St. Agnes Children's Hospital
  shape:
    box:
    - - 6
      - 12
    - - 12
      - 20
  aliases:
  - Saint Agnes Children's Hospital
- id: seventh_ave_kessler
  name: 7th Ave @ Kessler Blvd
  shape:
    box:
    - - 12
      - 12
    - - 18
      - 20
  aliases:
  - 7th Avenue and Kessler Boulevard
- id: papa_lous_pizza
  name: Papa Lou's Pizza & Wings
  shape:
    box:
    - - 18
      - 12
    - - 24
      - 20
- id: riverside_library
  name: Riverside Public Library - Branch No. 4
  shape:
    box:
    - - 24
      - 12
    - - 30
      - 20
- id: three_sisters_bakery
  name: The Three Sisters Bakery
  shape:
    box:
    - - 30
      - 12
    - - 36
      - 20
- id: harbor_point_apartments
  name: Harbor Point Apartments
  shape:
    box:
    - - 0
      - 0
    - - 6
      - 8
- id: marquette_tower
  name: 1200 Marquette Tower
  shape:
    box:
    - - 6
      - 0
    - - 12
      - 8
- id: union_station
  name: Union Station / Platform 2
  shape:
    box:
    - - 12
      - 0
    - - 18
      - 8
- id: kwik_fill
  name: 'Kwik-Fill Gas & Go #118'
  shape:
    box:
    - - 18
      - 0
    - - 24
      - 8
- id: okafor_dental
  name: Dr. Okafor's Dental Clinic
  shape:
    box:
    - - 24
      - 0
    - - 30
      - 8
connections:
- - commerce_street
  - grand_union_hotel
- - commerce_street
  - st_agnes_hospital
- - commerce_street
  - seventh_ave_kessler
- - commerce_street
  - papa_lous_pizza
- - commerce_street
  - riverside_library
- - commerce_street
  - three_sisters_bakery
- - commerce_street
  - harbor_point_apartments
- - commerce_street
  - marquette_tower
- - commerce_street
  - union_station
- - commerce_street
  - kwik_fill
- - commerce_street
  - okafor_dental
- - papa_lous_pizza
  - riverside_library
