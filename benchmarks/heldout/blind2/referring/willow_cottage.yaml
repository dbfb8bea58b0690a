# Blind held-out world (blind2), referring expressions.
name: willow_cottage
description: 'A two-floor family home: the ground floor around a hall, the upper floor
  around a landing reached by the stairs.'
bounds:
- - 0
  - 0
- - 40
  - 12
start: hall
regions:
- id: hall
  name: hall
  aliases:
  - entrance hall
  kind: free
  shape:
    box:
    - - 0
      - 5
    - - 20
      - 7
  attributes:
    floor: ground
- id: landing
  name: landing
  aliases:
  - upstairs landing
  kind: free
  shape:
    box:
    - - 20
      - 5
    - - 40
      - 7
  attributes:
    floor: upper
- id: kitchen
  name: kitchen
  shape:
    box:
    - - 0
      - 0
    - - 7
      - 5
  attributes:
    type: kitchen
    color: white
    size: medium
    floor: ground
- id: dining_room
  name: dining room
  shape:
    box:
    - - 7
      - 0
    - - 13
      - 5
  attributes:
    type: dining room
    color: orange
    size: medium
    floor: ground
- id: laundry_room
  name: laundry room
  shape:
    box:
    - - 13
      - 0
    - - 20
      - 5
  attributes:
    type: laundry room
    color: grey
    size: small
    floor: ground
- id: living_room
  name: living room
  shape:
    box:
    - - 0
      - 7
    - - 8
      - 12
  attributes:
    type: living room
    color: beige
    size: large
    floor: ground
- id: study
  name: study
  shape:
    box:
    - - 8
      - 7
    - - 14
      - 12
  attributes:
    type: study
    color: brown
    size: small
    owner: Tom
    floor: ground
- id: playroom
  name: playroom
  shape:
    box:
    - - 14
      - 7
    - - 20
      - 12
  attributes:
    type: playroom
    color: yellow
    size: medium
    floor: ground
- id: bedroom_1
  name: bedroom
  shape:
    box:
    - - 20
      - 0
    - - 28
      - 5
  attributes:
    type: bedroom
    color: green
    size: large
    owner: Ana
    floor: upper
- id: bathroom_1
  name: bathroom
  shape:
    box:
    - - 28
      - 0
    - - 32
      - 5
  attributes:
    type: bathroom
    color: blue
    size: small
    floor: upper
- id: bathroom_2
  name: bathroom
  shape:
    box:
    - - 32
      - 0
    - - 36
      - 5
  attributes:
    type: bathroom
    color: yellow
    size: small
    floor: upper
- id: home_office
  name: home office
  shape:
    box:
    - - 36
      - 0
    - - 40
      - 5
  attributes:
    type: office
    color: red
    size: small
    owner: Tom
    floor: upper
- id: bedroom_2
  name: bedroom
  shape:
    box:
    - - 20
      - 7
    - - 27
      - 12
  attributes:
    type: bedroom
    color: pink
    size: small
    owner: Leo
    floor: upper
- id: guest_room
  name: guest room
  shape:
    box:
    - - 27
      - 7
    - - 34
      - 12
  attributes:
    type: guest room
    color: blue
    size: medium
    floor: upper
- id: music_room
  name: music room
  shape:
    box:
    - - 34
      - 7
    - - 40
      - 12
  attributes:
    type: music room
    color: purple
    size: small
    owner: Mia
    floor: upper
connections:
- - hall
  - landing
- - hall
  - kitchen
- - hall
  - dining_room
- - hall
  - laundry_room
- - hall
  - living_room
- - hall
  - study
- - hall
  - playroom
- - landing
  - bedroom_1
- - landing
  - bathroom_1
- - landing
  - bathroom_2
- - landing
  - home_office
- - landing
  - bedroom_2
- - landing
  - guest_room
- - landing
  - music_room
