# A family house: two bedrooms and two bathrooms make "the bedroom" and "the bathroom" ambiguous.
name: house
description: A two-bedroom house around a central hallway, with a garden at the back.
bounds: [[0, 0], [20, 16]]
start: entrance
regions:
  - id: hallway
    name: hallway
    aliases: [hall, corridor, passage]
    kind: free
    shape: {box: [[8, 0], [12, 12]]}
  - id: entrance
    name: entrance
    aliases: [front door, entryway, porch]
    kind: free
    shape: {box: [[12, 0], [20, 2]]}
  - id: living_room
    name: living room
    aliases: [lounge, sitting room, tv room]
    shape: {box: [[0, 0], [8, 6]]}
    attributes: {type: living room, size: large, color: beige}
  - id: kitchen
    name: kitchen
    aliases: [cooking area]
    shape: {box: [[0, 6], [8, 12]]}
    attributes: {type: kitchen, color: white}
  - id: master_bedroom
    name: master bedroom
    aliases: [main bedroom, parents' bedroom, big bedroom]
    shape: {box: [[12, 2], [20, 8]]}
    attributes: {type: bedroom, size: large, color: purple}
  - id: kids_bedroom
    name: kids' bedroom
    aliases: [children's room, small bedroom, nursery]
    shape: {box: [[12, 8], [17, 12]]}
    attributes: {type: bedroom, size: small, color: yellow}
  - id: main_bathroom
    name: main bathroom
    aliases: [big bathroom, family bathroom]
    shape: {box: [[17, 8], [20, 12]]}
    attributes: {type: bathroom, size: large}
  - id: guest_bathroom
    name: guest bathroom
    aliases: [small bathroom, powder room, guest toilet]
    shape: {box: [[8, 12], [11, 16]]}
    attributes: {type: bathroom, size: small}
  - id: garden
    name: garden
    aliases: [backyard, yard]
    shape: {box: [[0, 12], [8, 16]]}
    attributes: {type: garden, color: green}
  - id: garage
    name: garage
    aliases: [car port]
    shape: {box: [[11, 12], [20, 16]]}
    attributes: {type: garage}
connections:
  - [hallway, entrance]
  - [hallway, living_room]
  - [hallway, kitchen]
  - [hallway, master_bedroom]
  - [hallway, kids_bedroom]
  - [kids_bedroom, main_bathroom]
  - [master_bedroom, main_bathroom]
  - [hallway, guest_bathroom]
  - [kitchen, garden]
  - [guest_bathroom, garage]
  - [entrance, master_bedroom]
forbidden: [garage]
