# A flat around one corridor whose rooms are told apart by colour, size and owner: two bathrooms (teal and
# lilac), three bedrooms (a pink nursery, a blue guest room, a large cream main bedroom), a grey office and
# a red gym. Written for the translation records of data/referring/referring.jsonl (issue 14).
name: garden flat
description: A ground-floor flat around one corridor, with a garden terrace at the end.
bounds: [[0, 0], [36, 12]]
start: corridor
regions:
  - id: corridor
    name: corridor
    aliases: [passage]
    kind: free
    shape: {box: [[0, 5], [36, 7]]}
  - id: lounge
    name: lounge
    shape: {box: [[0, 0], [7, 5]]}
    attributes: {type: living room, color: beige, size: large}
  - id: kitchen
    name: kitchen
    shape: {box: [[7, 0], [13, 5]]}
    attributes: {type: kitchen, color: olive, size: large}
  - id: pantry
    name: pantry
    shape: {box: [[13, 0], [16, 5]]}
    attributes: {type: pantry, color: white, size: small}
  - id: bathroom
    name: bathroom
    shape: {box: [[16, 0], [20, 5]]}
    attributes: {type: bathroom, color: teal, size: large}
  - id: guest_bathroom
    name: guest bathroom
    shape: {box: [[20, 0], [23, 5]]}
    attributes: {type: bathroom, color: lilac, size: small}
  - id: office
    name: office
    shape: {box: [[23, 0], [28, 5]]}
    attributes: {type: study, color: grey, size: small, owner: Raj}
  - id: gym
    name: gym
    shape: {box: [[28, 0], [36, 5]]}
    attributes: {type: exercise room, color: red, size: large}
  - id: nursery
    name: nursery
    shape: {box: [[0, 7], [6, 12]]}
    attributes: {type: bedroom, color: pink, size: small, owner: Mia}
  - id: guest_room
    name: guest room
    shape: {box: [[6, 7], [12, 12]]}
    attributes: {type: bedroom, color: blue, size: small}
  - id: main_bedroom
    name: main bedroom
    shape: {box: [[12, 7], [20, 12]]}
    attributes: {type: bedroom, color: cream, size: large, owner: [Dan, Eve]}
  - id: dining_room
    name: dining room
    shape: {box: [[20, 7], [27, 12]]}
    attributes: {type: dining room, color: yellow, size: large}
  - id: terrace
    name: terrace
    kind: free
    shape: {box: [[27, 7], [36, 12]]}
    attributes: {type: terrace, color: green}
