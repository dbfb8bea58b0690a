# A museum whose galleries carry donors' names. Used by data/patterns_clauses*.jsonl (mission commands written for tests only, never learned).
name: halvorsen_museum
description: A museum of galleries and halls named after donors.
bounds:
- - 0
  - 0
- - 48
  - 8
start: floor
regions:
- id: floor
  name: main concourse
  kind: free
  shape:
    box:
    - - 0
      - 0
    - - 48
      - 4
- id: hall_of_ancient_egypt
  name: Hall of Ancient Egypt
  shape:
    box:
    - - 0
      - 4
    - - 4
      - 8
- id: marquette_gallery_of_modern_art
  name: Marquette Gallery of Modern Art
  shape:
    box:
    - - 4
      - 4
    - - 8
      - 8
- id: the_whitford_sculpture_court
  name: The Whitford Sculpture Court
  shape:
    box:
    - - 8
      - 4
    - - 12
      - 8
- id: children_s_discovery_room
  name: Children's Discovery Room
  shape:
    box:
    - - 12
      - 4
    - - 16
      - 8
- id: gift_shop_bookstore
  name: Gift Shop & Bookstore
  shape:
    box:
    - - 16
      - 4
    - - 20
      - 8
- id: east_wing_cafe
  name: East Wing Café
  shape:
    box:
    - - 20
      - 4
    - - 24
      - 8
- id: coat_check
  name: Coat Check
  shape:
    box:
    - - 24
      - 4
    - - 28
      - 8
- id: gallery_12_dutch_masters
  name: Gallery 12 - Dutch Masters
  shape:
    box:
    - - 28
      - 4
    - - 32
      - 8
- id: oberlin_hall_of_minerals
  name: Oberlin Hall of Minerals
  shape:
    box:
    - - 32
      - 4
    - - 36
      - 8
- id: planetarium_lobby
  name: Planetarium Lobby
  shape:
    box:
    - - 36
      - 4
    - - 40
      - 8
- id: conservation_studio
  name: Conservation Studio
  shape:
    box:
    - - 40
      - 4
    - - 44
      - 8
- id: van_rensselaer_reading_room
  name: Van Rensselaer Reading Room
  shape:
    box:
    - - 44
      - 4
    - - 48
      - 8
connections:
- - floor
  - hall_of_ancient_egypt
- - floor
  - marquette_gallery_of_modern_art
- - floor
  - the_whitford_sculpture_court
- - floor
  - children_s_discovery_room
- - floor
  - gift_shop_bookstore
- - floor
  - east_wing_cafe
- - floor
  - coat_check
- - floor
  - gallery_12_dutch_masters
- - floor
  - oberlin_hall_of_minerals
- - floor
  - planetarium_lobby
- - floor
  - conservation_studio
- - floor
  - van_rensselaer_reading_room
