# Labels for office_floor.yaml (issue 11's labels format), written blind.
# Map frame: interior 0..20 x 0..12 m; corridor y 5..7 (left unlabelled: it becomes free space).
name: office_floor
start: [1.5, 6.0]                 # west end of the corridor, map-frame metres
places:
  - id: office_101
    name: office 101
    aliases: [Anna's office]
    attributes: {owner: Anna, type: office}
    point: [3.5, 8.5]             # grows through free space up to its doors
  - id: office_102
    name: office 102
    aliases: [Ben's office]
    attributes: {owner: Ben, type: office}
    point: [7.0, 8.5]
  - id: meeting_room
    name: meeting room
    aliases: [conference room]
    attributes: {type: meeting room}
    polygon: [[10.1, 7.2], [14.9, 7.2], [14.9, 11.9], [10.1, 11.9]]   # the table inside it is an obstacle
  - id: kitchen
    name: kitchen
    aliases: [break room]
    point: [16.5, 9.5]
  - id: lab
    name: lab
    aliases: [robotics lab]
    polygon: [[0.1, 0.1], [6.9, 0.1], [6.9, 4.8], [0.1, 4.8]]
  - id: server_room
    name: server room
    point: [8.5, 2.1]
  - id: restroom
    name: restroom
    aliases: [toilet]
    point: [12.0, 3.5]
  - id: reception
    name: reception
    aliases: [lobby, front desk]
    # non-convex on purpose: the whole room, notched around the sofa (and the 0.4 m strip behind it)
    polygon: [[13.1, 0.1], [14.9, 0.1], [14.9, 1.4], [17.6, 1.4], [17.6, 0.1], [19.9, 0.1], [19.9, 4.8], [13.1, 4.8]]
forbidden: [server_room]
