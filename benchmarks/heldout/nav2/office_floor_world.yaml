# Hand-written stand-in for the imported office_floor (same place ids, rooms as boxes), so that the
# nav2 commands can be scored on a checkout without `clarinav world import`.  score.py prefers a real
# import of office_floor.yaml + labels.yaml when the command exists.
name: office_floor
description: An office floor with a corridor, two offices, a meeting room, a kitchen, a lab, a server room, a restroom and reception.
bounds: [[0, 0], [20, 12]]
start: corridor
regions:
  - {id: corridor, name: corridor, kind: free, shape: {box: [[0, 5], [20, 7]]}}
  - {id: office_101, name: office 101, aliases: ["Anna's office"], attributes: {owner: Anna, type: office}, shape: {box: [[0, 7], [5, 12]]}}
  - {id: office_102, name: office 102, aliases: ["Ben's office"], attributes: {owner: Ben, type: office}, shape: {box: [[5, 7], [10, 12]]}}
  - {id: meeting_room, name: meeting room, aliases: [conference room], attributes: {type: meeting room}, shape: {box: [[10, 7], [15, 12]]}}
  - {id: kitchen, name: kitchen, aliases: [break room], shape: {box: [[15, 7], [20, 12]]}}
  - {id: lab, name: lab, aliases: [robotics lab], shape: {box: [[0, 0], [7, 5]]}}
  - {id: server_room, name: server room, shape: {box: [[7, 0], [10, 5]]}}
  - {id: restroom, name: restroom, aliases: [toilet], shape: {box: [[10, 0], [13, 5]]}}
  - {id: reception, name: reception, aliases: [lobby, front desk], shape: {box: [[13, 0], [20, 5]]}}
connections:
  - [corridor, office_101]
  - [corridor, office_102]
  - [office_101, office_102]
  - [corridor, meeting_room]
  - [corridor, kitchen]
  - [corridor, lab]
  - [corridor, server_room]
  - [corridor, restroom]
  - [corridor, reception]
forbidden: [server_room]
