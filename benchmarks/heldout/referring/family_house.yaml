# Held-out world for referring expressions (written blind): a two-floor family house whose rooms are
# told apart by attributes (colour, size, owner, floor). Two bathrooms and two bedrooms share a name;
# two rooms are green (a living room and a bedroom) and two are blue (a study and a playroom).
# The world format's `attributes` field carries colour, size, owner and floor.
name: family_house
description: A two-floor family house; the ground floor around a hall, the upper floor around a landing, joined by the stairs.
bounds: [[0, 0], [44, 18]]
start: hall
regions:
  - id: hall
    name: hall
    aliases: [entrance hall]
    kind: free
    shape: {box: [[0, 6], [20, 10]]}
    attributes: {floor: ground}
  - id: stairs
    name: staircase
    aliases: [stairs]
    kind: free
    shape: {box: [[20, 6], [24, 10]]}
  - id: landing
    name: landing
    aliases: [upstairs hallway]
    kind: free
    shape: {box: [[24, 6], [44, 10]]}
    attributes: {floor: upstairs}
  - id: living_room
    name: living room
    aliases: [lounge]
    shape: {box: [[0, 10], [8, 18]]}
    attributes: {type: living room, color: green, size: large, floor: ground}
  - id: kitchen
    name: kitchen
    shape: {box: [[8, 10], [14, 18]]}
    attributes: {type: kitchen, color: white, floor: ground}
  - id: dining_room
    name: dining room
    shape: {box: [[14, 10], [20, 18]]}
    attributes: {type: dining room, color: orange, floor: ground}
  - id: bathroom_yellow
    name: bathroom
    shape: {box: [[0, 0], [5, 6]]}
    attributes: {type: bathroom, color: yellow, size: small, floor: ground}
  - id: study
    name: study
    shape: {box: [[5, 0], [12, 6]]}
    attributes: {type: study, color: blue, owner: Priya, floor: ground}
  - id: bedroom_green
    name: bedroom
    shape: {box: [[24, 10], [32, 18]]}
    attributes: {type: bedroom, color: green, size: large, owner: Tom, floor: upstairs}
  - id: bedroom_pink
    name: bedroom
    shape: {box: [[32, 10], [38, 18]]}
    attributes: {type: bedroom, color: pink, size: small, owner: Mia, floor: upstairs}
  - id: bathroom_red
    name: bathroom
    shape: {box: [[38, 10], [44, 18]]}
    attributes: {type: bathroom, color: red, size: large, floor: upstairs}
  - id: playroom
    name: playroom
    shape: {box: [[24, 0], [32, 6]]}
    attributes: {type: playroom, color: blue, floor: upstairs}
  - id: laundry_room
    name: laundry room
    shape: {box: [[32, 0], [38, 6]]}
    attributes: {type: laundry room, color: grey, floor: upstairs}
connections:
  - [hall, living_room]
  - [hall, kitchen]
  - [hall, dining_room]
  - [kitchen, dining_room]
  - [hall, bathroom_yellow]
  - [hall, study]
  - [hall, stairs]
  - [stairs, landing]
  - [landing, bedroom_green]
  - [landing, bedroom_pink]
  - [landing, bathroom_red]
  - [bedroom_pink, bathroom_red]
  - [landing, playroom]
  - [landing, laundry_room]
