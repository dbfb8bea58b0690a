# A harbour town: landmarks along one waterfront street. Used by data/patterns.jsonl (mission-pattern sentences).
name: harbor_town
description: 'A harbour town: landmarks along one waterfront street.'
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
- id: riverside_public_library
  name: Riverside Public Library
  shape:
    box:
    - [0, 4]
    - [4, 8]
- id: saint_anne_cathedral
  name: Saint Anne Cathedral
  shape:
    box:
    - [4, 4]
    - [8, 8]
- id: harbor_fish_market
  name: Harbor Fish Market
  shape:
    box:
    - [8, 4]
    - [12, 8]
- id: old_mill_bakery
  name: Old Mill Bakery
  shape:
    box:
    - [12, 4]
    - [16, 8]
- id: grand_central_station
  name: Grand Central Station
  shape:
    box:
    - [16, 4]
    - [20, 8]
- id: lincoln_memorial_park
  name: Lincoln Memorial Park
  shape:
    box:
    - [20, 4]
    - [24, 8]
- id: blue_heron_cafe
  name: Blue Heron Cafe
  shape:
    box:
    - [24, 4]
    - [28, 8]
connections:
- [avenue, riverside_public_library]
- [avenue, saint_anne_cathedral]
- [avenue, harbor_fish_market]
- [avenue, old_mill_bakery]
- [avenue, grand_central_station]
- [avenue, lincoln_memorial_park]
- [avenue, blue_heron_cafe]
