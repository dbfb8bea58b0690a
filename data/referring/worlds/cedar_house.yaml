# A two-floor family house written for the referring-expression benchmark (benchmarks/referring.py): rooms
# told apart by colour (two bathrooms both named "bathroom", scarlet and teal), owner (Ana's study, Tom's
# bedroom and Tom's playroom), size, floor and type (a den and a living room, a kitchen and a kitchenette).
name: cedar house
description: A family house on two floors joined by a staircase.
bounds: [[0, 0], [32, 20]]
start: hall
regions:
  - id: hall
    name: hall
    kind: free
    attributes: {floor: 1}
    shape: {box: [[0, 0], [6, 10]]}
  - id: landing
    name: landing
    kind: free
    attributes: {floor: 2}
    shape: {box: [[0, 10], [6, 20]]}
  - id: kitchen
    name: kitchen
    attributes: {type: kitchen, floor: 1, color: sunflower yellow, size: large}
    shape: {box: [[6, 0], [12, 5]]}
  - id: dining_room
    name: dining room
    attributes: {type: dining room, floor: 1, color: sage green, size: large}
    shape: {box: [[12, 0], [18, 5]]}
  - id: living_room
    name: living room
    attributes: {type: living room, floor: 1, color: navy blue, size: large}
    shape: {box: [[18, 0], [26, 5]]}
  - id: den
    name: den
    attributes: {type: den, floor: 1, color: chocolate brown, size: small}
    shape: {box: [[26, 0], [32, 5]]}
  - id: bath_red
    name: bathroom
    attributes: {type: bathroom, floor: 1, color: scarlet, size: small}
    shape: {box: [[6, 5], [10, 10]]}
  - id: study
    name: study
    aliases: [Ana's study]
    attributes: {type: study, floor: 1, color: cream, size: small, owner: Ana}
    shape: {box: [[10, 5], [16, 10]]}
  - id: laundry
    name: laundry room
    attributes: {type: laundry room, floor: 1, color: white, size: small}
    shape: {box: [[16, 5], [22, 10]]}
  - id: playroom
    name: playroom
    attributes: {type: playroom, floor: 1, color: orange, size: large, owner: Tom}
    shape: {box: [[22, 5], [32, 10]]}
  - id: bath_teal
    name: bathroom
    attributes: {type: bathroom, floor: 2, color: teal, size: large}
    shape: {box: [[6, 10], [11, 20]]}
  - id: master_bedroom
    name: master bedroom
    attributes: {type: bedroom, floor: 2, color: forest green, size: large, owner: [Ana, Raj]}
    shape: {box: [[11, 10], [18, 20]]}
  - id: tom_bedroom
    name: Tom's bedroom
    attributes: {type: bedroom, floor: 2, color: sky blue, size: small, owner: Tom}
    shape: {box: [[18, 10], [23, 20]]}
  - id: guest_bedroom
    name: guest bedroom
    attributes: {type: bedroom, floor: 2, color: pink, size: small}
    shape: {box: [[23, 10], [28, 20]]}
  - id: kitchenette
    name: kitchenette
    attributes: {type: kitchenette, floor: 2, color: lilac, size: small}
    shape: {box: [[28, 10], [32, 20]]}
