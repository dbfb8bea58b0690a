# A house of painted rooms: two blue rooms, two restrooms told apart by colour, two bedrooms told apart by
# colour and size. Written for the referring-expression tests (data/referring/README.md).
name: painted house
description: A one-storey house around a long hallway; every room is painted a different colour.
bounds: [[0, 0], [24, 12]]
start: hallway
regions:
  - id: hallway
    name: hallway
    aliases: [corridor]
    kind: free
    shape: {box: [[0, 5], [24, 7]]}
  - id: living_room
    name: living room
    aliases: [lounge]
    shape: {box: [[0, 0], [6, 5]]}
    attributes: {type: living room, color: navy blue, size: large}
  - id: study
    name: study
    aliases: [office]
    shape: {box: [[6, 0], [10, 5]]}
    attributes: {type: study, color: sky blue, size: small, owner: Ana}
  - id: restroom
    name: restroom
    shape: {box: [[10, 0], [13, 5]]}
    attributes: {type: restroom, color: yellow, size: small}
  - id: restroom_2
    name: second restroom
    shape: {box: [[13, 0], [16, 5]]}
    attributes: {type: restroom, color: red, size: small}
  - id: kitchen
    name: kitchen
    shape: {box: [[16, 0], [24, 5]]}
    attributes: {type: kitchen, color: white, size: large}
  - id: master_bedroom
    name: master bedroom
    shape: {box: [[0, 7], [8, 12]]}
    attributes: {type: bedroom, color: green, size: large, owner: Omar}
  - id: bedroom
    name: bedroom
    shape: {box: [[8, 7], [13, 12]]}
    attributes: {type: bedroom, color: pink, size: small, owner: Lea}
  - id: dining_room
    name: dining room
    shape: {box: [[13, 7], [19, 12]]}
    attributes: {type: dining room, color: orange}
  - id: laundry
    name: laundry room
    shape: {box: [[19, 7], [24, 12]]}
    attributes: {type: utility room, color: gray, size: small}
