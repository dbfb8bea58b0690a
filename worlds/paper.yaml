# The paper's setting: red, green and blue rooms reached through free space.
name: paper
description: Three coloured rooms around a central hall; the robot starts in the south-west corner.
bounds: [[0, 0], [12, 9]]
start: start_area
regions:
  - id: hall
    name: hall
    aliases: [free space, central hall, open area]
    kind: free
    shape: {box: [[0, 3], [12, 6]]}
  - id: start_area
    name: start area
    aliases: [home, charging station, starting point]
    kind: free
    shape: {box: [[0, 0], [4, 3]]}
  - id: red_room
    name: red room
    shape: {box: [[0, 6], [4, 9]]}
    attributes: {color: red, size: small}
  - id: green_room
    name: green room
    shape: {box: [[8, 6], [12, 9]]}
    attributes: {color: green, size: small}
  - id: blue_room
    name: blue room
    shape: {box: [[5, 0], [9, 3]]}
    attributes: {color: blue, size: large}
connections:
  - [hall, start_area]
  - [hall, red_room]
  - [hall, green_room]
  - [hall, blue_room]
