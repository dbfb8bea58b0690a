# A small apartment with a trapezoid kitchen. The bathroom is reached only through the study, and the
# balcony is forbidden.
name: apartment
description: Small apartment around a hallway; bathroom behind the study; forbidden balcony.
bounds: [[0, 0], [12, 10]]
start: entryway
regions:
  - id: entryway
    name: entryway
    aliases: [front door, entrance]
    kind: free
    shape: {box: [[4, 0], [8, 2]]}
  - id: hallway
    name: hallway
    aliases: [hall, passage]
    kind: free
    shape: {box: [[4, 2], [6, 10]]}
  - id: living_room
    name: living room
    aliases: [lounge, sitting room]
    shape: {box: [[0, 0], [4, 5]]}
    attributes: {type: living room, size: large, color: grey}
  - id: kitchen
    name: kitchen
    aliases: [kitchenette]
    shape: {polygon: [[0, 5], [4, 5], [4, 10], [1, 10]]}
    attributes: {type: kitchen, color: white}
  - id: bedroom
    name: bedroom
    aliases: [sleeping room, Sam's bedroom]
    shape: {box: [[6, 5], [12, 10]]}
    attributes: {type: bedroom, owner: Sam, color: blue}
  - id: study
    name: study
    aliases: [home office, work room]
    shape: {box: [[6, 2], [10, 5]]}
    attributes: {type: office, color: green}
  - id: bathroom
    name: bathroom
    aliases: [toilet, washroom]
    shape: {box: [[10, 2], [12, 5]]}
    attributes: {type: bathroom}
  - id: balcony
    name: balcony
    aliases: [terrace]
    shape: {box: [[8, 0], [12, 2]]}
    attributes: {type: balcony}
connections:
  - [hallway, entryway]
  - [hallway, living_room]
  - [hallway, kitchen]
  - [hallway, bedroom]
  - [hallway, study]
  - [study, bathroom]
  - [entryway, living_room]
  - [study, balcony]
forbidden: [balcony]
