# A two-floor house written for the phrasing records of issue 14 (data/referring/phrasing.jsonl and
# phrasing_check.jsonl): a blue and a light-blue room of different types, two bathrooms told apart by floor
# and colour (a green one upstairs, a white one downstairs), three bedrooms told apart by colour, size and owner, so that quantifiers ("the blue ones",
# "every room upstairs", "both bathrooms") and attributes after the noun denote a known set.
name: maple house
description: A family house on two floors; the bedrooms are upstairs.
bounds: [[0, 0], [36, 20]]
start: hall
regions:
  - id: hall
    name: hall
    kind: free
    attributes: {floor: 1}
    shape: {box: [[0, 0], [4, 10]]}
  - id: landing
    name: landing
    kind: free
    attributes: {floor: 2}
    shape: {box: [[0, 10], [4, 20]]}
  - id: kitchen
    name: kitchen
    attributes: {type: kitchen, floor: 1, color: yellow, size: large}
    shape: {box: [[4, 0], [10, 5]]}
  - id: dining_room
    name: dining room
    attributes: {type: dining room, floor: 1, color: red, size: large}
    shape: {box: [[10, 0], [16, 5]]}
  - id: living_room
    name: living room
    aliases: [lounge]
    attributes: {type: living room, floor: 1, color: blue, size: large}
    shape: {box: [[16, 0], [24, 5]]}
  - id: study
    name: study
    attributes: {type: study, floor: 1, color: green, size: small, owner: Rosa}
    shape: {box: [[24, 0], [28, 5]]}
  - id: bath_down
    name: bathroom
    attributes: {type: bathroom, floor: 1, color: white, size: small}
    shape: {box: [[28, 0], [31, 5]]}
  - id: garage
    name: garage
    attributes: {type: garage, floor: 1, color: grey, size: large}
    shape: {box: [[31, 0], [36, 10]]}
  - id: bath_up
    name: bathroom
    attributes: {type: bathroom, floor: 2, color: green, size: small}
    shape: {box: [[4, 10], [8, 15]]}
  - id: master_bedroom
    name: master bedroom
    attributes: {type: bedroom, floor: 2, color: purple, size: large, owner: [Rosa, Tom]}
    shape: {box: [[8, 10], [16, 20]]}
  - id: bed_milo
    name: bedroom
    aliases: [Milo's room]
    attributes: {type: bedroom, floor: 2, color: orange, size: small, owner: Milo}
    shape: {box: [[16, 10], [21, 20]]}
  - id: guest_room
    name: guest room
    attributes: {type: bedroom, floor: 2, color: light blue, size: small}
    shape: {box: [[21, 10], [26, 20]]}
  - id: nursery
    name: nursery
    attributes: {type: nursery, floor: 2, color: pink, size: small}
    shape: {box: [[26, 10], [31, 20]]}
