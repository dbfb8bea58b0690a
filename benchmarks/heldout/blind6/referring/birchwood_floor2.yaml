# Birchwood Middle School, second floor: 14 rooms on an east and a west corridor joined by a central atrium; two teal classrooms (large 201 / small 202), two large science labs (lime A / crimson B), two small white restrooms (east / west), two small navy offices (Dr. Alvarez west / Mr. Chen east).
# blind6 held-out world for referring expressions.
name: birchwood_floor2
description: "Birchwood Middle School, second floor: 14 rooms on an east and a west corridor joined by a central atrium; two teal classrooms (large 201 / small 202), two large science labs (lime A / crimson B), two small white restrooms (east / west), two small navy offices (Dr. Alvarez west / Mr. Chen east)."
bounds: [[0, 0], [72, 20]]
start: atrium
regions:
  - id: west_corridor
    name: west corridor
    kind: free
    shape: {box: [[0, 8], [32, 12]]}
    attributes: {wing: west}
  - id: atrium
    name: atrium
    kind: free
    shape: {box: [[32, 8], [40, 12]]}
  - id: east_corridor
    name: east corridor
    kind: free
    shape: {box: [[40, 8], [72, 12]]}
    attributes: {wing: east}
  - id: room_203
    name: "Room 203"
    shape: {box: [[0, 12], [8, 20]]}
    attributes: {color: "maroon", size: "medium", type: "classroom", wing: "west"}
  - id: lab_b
    name: "Lab B"
    shape: {box: [[8, 12], [16, 20]]}
    attributes: {color: "crimson", size: "large", type: "science lab", wing: "west"}
  - id: art_studio
    name: "art studio"
    shape: {box: [[16, 12], [24, 20]]}
    attributes: {color: "orange", size: "large", type: "art room", wing: "west"}
  - id: hawthorne
    name: "Hawthorne Reading Room"
    shape: {box: [[24, 12], [32, 20]]}
    attributes: {color: "beige", size: "large", type: "library", wing: "west"}
  - id: studio_9
    name: "Studio 9"
    shape: {box: [[0, 0], [8, 8]]}
    attributes: {color: "purple", size: "medium", type: "music room", wing: "west"}
  - id: restroom_west
    name: "restroom"
    shape: {box: [[8, 0], [16, 8]]}
    attributes: {color: "white", size: "small", type: "restroom", wing: "west"}
  - id: office_alvarez
    name: "office"
    shape: {box: [[16, 0], [24, 8]]}
    attributes: {color: "navy", size: "small", type: "office", wing: "west", owner: "Dr. Alvarez"}
  - id: room_201
    name: "Room 201"
    shape: {box: [[40, 12], [48, 20]]}
    attributes: {color: "teal", size: "large", type: "classroom", wing: "east", owner: "Ms. Patel"}
  - id: room_202
    name: "Room 202"
    shape: {box: [[48, 12], [56, 20]]}
    attributes: {color: "teal", size: "small", type: "classroom", wing: "east", owner: "Mr. Okoro"}
  - id: lab_a
    name: "Lab A"
    shape: {box: [[56, 12], [64, 20]]}
    attributes: {color: "lime", size: "large", type: "science lab", wing: "east"}
  - id: the_nook
    name: "The Nook"
    shape: {box: [[64, 12], [72, 20]]}
    attributes: {color: "mustard", size: "medium", type: "staff lounge", wing: "east"}
  - id: restroom_east
    name: "restroom"
    shape: {box: [[40, 0], [48, 8]]}
    attributes: {color: "white", size: "small", type: "restroom", wing: "east"}
  - id: office_chen
    name: "office"
    shape: {box: [[48, 0], [56, 8]]}
    attributes: {color: "navy", size: "small", type: "office", wing: "east", owner: "Mr. Chen"}
  - id: supply_closet
    name: "supply closet"
    shape: {box: [[56, 0], [64, 8]]}
    attributes: {color: "grey", size: "small", type: "storage room", wing: "east"}
connections:
  - [west_corridor, atrium]
  - [atrium, east_corridor]
  - [west_corridor, room_203]
  - [west_corridor, lab_b]
  - [west_corridor, art_studio]
  - [west_corridor, hawthorne]
  - [west_corridor, studio_9]
  - [west_corridor, restroom_west]
  - [west_corridor, office_alvarez]
  - [east_corridor, room_201]
  - [east_corridor, room_202]
  - [east_corridor, lab_a]
  - [east_corridor, the_nook]
  - [east_corridor, restroom_east]
  - [east_corridor, office_chen]
  - [east_corridor, supply_closet]
