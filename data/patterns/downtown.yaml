# A downtown block of shops and offices on one avenue. Used by data/patterns.jsonl (mission-pattern sentences).
name: downtown
description: A downtown block of shops and offices on one avenue.
bounds:
- [0, 0]
- [28, 8]
start: avenue
regions:
- id: avenue
  name: avenue
  kind: free
  shape:
    box:
    - [0, 0]
    - [28, 4]
- id: golden_dragon_restaurant
  name: Golden Dragon Restaurant
  shape:
    box:
    - [0, 4]
    - [4, 8]
- id: city_hall
  name: City Hall
  shape:
    box:
    - [4, 4]
    - [8, 8]
- id: central_post_office
  name: Central Post Office
  shape:
    box:
    - [8, 4]
    - [12, 8]
- id: maple_street_pharmacy
  name: Maple Street Pharmacy
  shape:
    box:
    - [12, 4]
    - [16, 8]
- id: regal_cinema
  name: Regal Cinema
  shape:
    box:
    - [16, 4]
    - [20, 8]
- id: union_square_fountain
  name: Union Square Fountain
  shape:
    box:
    - [20, 4]
    - [24, 8]
- id: fire_station
  name: Fire Station
  shape:
    box:
    - [24, 4]
    - [28, 8]
connections:
- [avenue, golden_dragon_restaurant]
- [avenue, city_hall]
- [avenue, central_post_office]
- [avenue, maple_street_pharmacy]
- [avenue, regal_cinema]
- [avenue, union_square_fountain]
- [avenue, fire_station]
