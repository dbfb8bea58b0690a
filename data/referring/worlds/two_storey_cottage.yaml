# A two-storey cottage whose rooms are told apart by floor, owner, size and colour: two bathrooms (one per
# floor), three bedrooms, a den and a sunroom (data/referring/README.md).
name: two storey cottage
description: A cottage with a ground floor and an upper floor joined by stairs.
bounds: [[0, 0], [30, 20]]
start: entry
regions:
  - id: entry
    name: entry hall
    kind: free
    attributes: {floor: 1}
    shape: {box: [[0, 0], [6, 10]]}
  - id: stairs
    name: stairs
    kind: free
    attributes: {floor: 1}
    shape: {box: [[6, 0], [9, 10]]}
  - id: landing
    name: landing
    kind: free
    attributes: {floor: 2}
    shape: {box: [[0, 10], [9, 20]]}
  - id: kitchen
    name: kitchen
    attributes: {type: kitchen, floor: 1, color: butter yellow, size: large}
    shape: {box: [[9, 0], [16, 5]]}
  - id: bath_down
    name: downstairs bathroom
    attributes: {type: bathroom, floor: 1, color: mint green, size: small}
    shape: {box: [[16, 0], [20, 5]]}
  - id: den
    name: den
    attributes: {type: living room, floor: 1, color: brown, size: large}
    shape: {box: [[20, 0], [30, 5]]}
  - id: sunroom
    name: sunroom
    attributes: {type: sunroom, floor: 1, color: orange, size: small}
    shape: {box: [[9, 5], [30, 10]]}
  - id: bath_up
    name: upstairs bathroom
    attributes: {type: bathroom, floor: 2, color: white, size: large}
    shape: {box: [[9, 10], [14, 20]]}
  - id: bedroom_kai
    name: Kai's bedroom
    attributes: {type: bedroom, floor: 2, color: blue, size: small, owner: Kai}
    shape: {box: [[14, 10], [19, 20]]}
  - id: bedroom_noor
    name: Noor's bedroom
    attributes: {type: bedroom, floor: 2, color: purple, size: small, owner: Noor}
    shape: {box: [[19, 10], [24, 20]]}
  - id: bedroom_main
    name: main bedroom
    attributes: {type: bedroom, floor: 2, color: grey, size: large, owner: [Sam, Alex]}
    shape: {box: [[24, 10], [30, 20]]}
