# A two-floor school: 16 rooms along a ground-floor and a second-floor corridor joined by the stairs; two science labs (ground / second floor), two classrooms (blue / yellow), two restrooms (ground / second floor), two small purple offices (Mr. Haddad's / Dr. Brooks's); two rooms each in red, grey, yellow, blue.
# blind4 held-out world for referring expressions.
name: alder_creek_school
description: "A two-floor school: 16 rooms along a ground-floor and a second-floor corridor joined by the stairs; two science labs (ground / second floor), two classrooms (blue / yellow), two restrooms (ground / second floor), two small purple offices (Mr. Haddad's / Dr. Brooks's); two rooms each in red, grey, yellow, blue."
bounds: [[0, 0], [72, 20]]
start: ground_corridor
regions:
  - id: ground_corridor
    name: ground-floor corridor
    kind: free
    shape: {box: [[0, 8], [32, 12]]}
    attributes: {floor: ground}
  - id: stairs
    name: stairs
    kind: free
    shape: {box: [[32, 8], [40, 12]]}
  - id: upper_corridor
    name: second-floor corridor
    kind: free
    shape: {box: [[40, 8], [72, 12]]}
    attributes: {floor: second}
  - id: lab_ground
    name: "science lab"
    shape: {box: [[0, 12], [8, 20]]}
    attributes: {color: "green", size: "large", type: "science lab", floor: "ground"}
  - id: class_blue
    name: "classroom"
    shape: {box: [[8, 12], [16, 20]]}
    attributes: {color: "blue", size: "small", type: "classroom", floor: "ground"}
  - id: class_yellow
    name: "classroom"
    shape: {box: [[16, 12], [24, 20]]}
    attributes: {color: "yellow", size: "small", type: "classroom", floor: "ground"}
  - id: music_room
    name: "music room"
    shape: {box: [[24, 12], [32, 20]]}
    attributes: {color: "red", size: "large", type: "music room", floor: "ground"}
  - id: gym
    name: "gym"
    shape: {box: [[0, 0], [8, 8]]}
    attributes: {color: "grey", size: "large", type: "gym", floor: "ground"}
  - id: cafeteria
    name: "cafeteria"
    shape: {box: [[8, 0], [16, 8]]}
    attributes: {color: "yellow", size: "large", type: "cafeteria", floor: "ground"}
  - id: health_room
    name: "health room"
    shape: {box: [[16, 0], [24, 8]]}
    attributes: {color: "white", size: "small", type: "health room", floor: "ground", owner: "Nurse Patel"}
  - id: restroom_ground
    name: "restroom"
    shape: {box: [[24, 0], [32, 8]]}
    attributes: {color: "pink", size: "small", type: "restroom", floor: "ground"}
  - id: lab_upper
    name: "science lab"
    shape: {box: [[40, 12], [48, 20]]}
    attributes: {color: "green", size: "large", type: "science lab", floor: "second"}
  - id: art_room
    name: "art room"
    shape: {box: [[48, 12], [56, 20]]}
    attributes: {color: "orange", size: "large", type: "art room", floor: "second", owner: "Ms. Reyes"}
  - id: library
    name: "library"
    shape: {box: [[56, 12], [64, 20]]}
    attributes: {color: "blue", size: "large", type: "library", floor: "second"}
  - id: counselor_office
    name: "counselor's office"
    shape: {box: [[64, 12], [72, 20]]}
    attributes: {color: "purple", size: "small", type: "office", floor: "second", owner: "Mr. Haddad"}
  - id: principal_office
    name: "principal's office"
    shape: {box: [[40, 0], [48, 8]]}
    attributes: {color: "purple", size: "small", type: "office", floor: "second", owner: "Dr. Brooks"}
  - id: restroom_upper
    name: "restroom"
    shape: {box: [[48, 0], [56, 8]]}
    attributes: {color: "pink", size: "small", type: "restroom", floor: "second"}
  - id: teachers_lounge
    name: "teachers' lounge"
    shape: {box: [[56, 0], [64, 8]]}
    attributes: {color: "red", size: "medium", type: "staff room", floor: "second", owner: "staff"}
  - id: computer_lab
    name: "computer lab"
    shape: {box: [[64, 0], [72, 8]]}
    attributes: {color: "grey", size: "medium", type: "computer lab", floor: "second"}
connections:
  - [ground_corridor, stairs]
  - [stairs, upper_corridor]
  - [ground_corridor, lab_ground]
  - [ground_corridor, class_blue]
  - [ground_corridor, class_yellow]
  - [ground_corridor, music_room]
  - [ground_corridor, gym]
  - [ground_corridor, cafeteria]
  - [ground_corridor, health_room]
  - [ground_corridor, restroom_ground]
  - [upper_corridor, lab_upper]
  - [upper_corridor, art_room]
  - [upper_corridor, library]
  - [upper_corridor, counselor_office]
  - [upper_corridor, principal_office]
  - [upper_corridor, restroom_upper]
  - [upper_corridor, teachers_lounge]
  - [upper_corridor, computer_lab]
