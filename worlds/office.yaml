# An office floor. Two meeting rooms make "the meeting room" ambiguous here. The server room is forbidden,
# and it is also the shortest way from the lab to Ben's office, so the planner must go around it.
name: office
description: An office floor with a long corridor, two meeting rooms, offices, a lab and a forbidden server room.
bounds: [[0, 0], [40, 20]]
start: lobby
regions:
  - id: corridor
    name: corridor
    aliases: [hallway, hall]
    kind: free
    shape: {box: [[0, 8], [40, 12]]}
  - id: lobby
    name: lobby
    aliases: [entrance, reception]
    shape: {box: [[0, 12], [8, 20]]}
    attributes: {type: lobby}
  - id: meeting_room_a
    name: meeting room A
    aliases: [big meeting room, large meeting room, conference room A, boardroom]
    shape: {box: [[8, 12], [18, 20]]}
    attributes: {type: meeting room, size: large, color: blue}
  - id: meeting_room_b
    name: meeting room B
    aliases: [small meeting room, conference room B, huddle room]
    shape: {box: [[18, 12], [24, 20]]}
    attributes: {type: meeting room, size: small, color: orange}
  - id: kitchen
    name: kitchen
    aliases: [kitchenette, coffee corner, break room]
    shape: {box: [[24, 12], [32, 20]]}
    attributes: {type: kitchen}
  - id: ana_office
    name: Ana's office
    aliases: [office of Ana, Ana's room]
    shape: {box: [[32, 12], [40, 20]]}
    attributes: {type: office, owner: Ana}
  - id: lab
    name: lab
    aliases: [laboratory, robotics lab]
    shape: {box: [[0, 0], [10, 8]]}
    attributes: {type: lab}
  - id: server_room
    name: server room
    aliases: [data room]
    shape: {box: [[10, 0], [16, 8]]}
    attributes: {type: server room}
  - id: ben_office
    name: Ben's office
    aliases: [office of Ben, Ben's room]
    shape: {box: [[16, 0], [24, 8]]}
    attributes: {type: office, owner: Ben}
  - id: restroom
    name: restroom
    aliases: [toilet, bathroom, washroom]
    shape: {box: [[24, 0], [30, 8]]}
    attributes: {type: restroom}
  - id: library
    name: library
    aliases: [reading room, quiet room]
    shape: {box: [[30, 0], [40, 8]]}
    attributes: {type: library}
connections:
  - [corridor, lobby]
  - [corridor, meeting_room_a]
  - [corridor, meeting_room_b]
  - [corridor, kitchen]
  - [corridor, ana_office]
  - [corridor, lab]
  - [corridor, ben_office]
  - [corridor, restroom]
  - [corridor, library]
  - [lab, server_room]
  - [server_room, ben_office]
  - [server_room, corridor]
forbidden: [server_room]
