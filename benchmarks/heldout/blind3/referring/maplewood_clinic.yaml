# A one-floor clinic: 14 rooms along a west and an east corridor; two exam rooms (blue / yellow), two consultation rooms (large / small), two restrooms (west / east wing), two purple offices (Dr. Kim's / Dr. Ruiz's), two green rooms.
# blind3 held-out world for referring expressions.
name: maplewood_clinic
description: "A one-floor clinic: 14 rooms along a west and an east corridor; two exam rooms (blue / yellow), two consultation rooms (large / small), two restrooms (west / east wing), two purple offices (Dr. Kim's / Dr. Ruiz's), two green rooms."
bounds: [[0, 0], [56, 20]]
start: west_corridor
regions:
  - id: west_corridor
    name: west corridor
    kind: free
    shape: {box: [[0, 8], [28, 12]]}
    attributes: {wing: west}
  - id: east_corridor
    name: east corridor
    kind: free
    shape: {box: [[28, 8], [56, 12]]}
    attributes: {wing: east}
  - id: office_kim
    name: "Dr. Kim's office"
    shape: {box: [[0, 12], [8, 20]]}
    attributes: {color: "purple", size: "small", type: "office", wing: "west", owner: "Dr. Kim"}
  - id: office_ruiz
    name: "Dr. Ruiz's office"
    shape: {box: [[8, 12], [16, 20]]}
    attributes: {color: "purple", size: "small", type: "office", wing: "west", owner: "Dr. Ruiz"}
  - id: consult_large
    name: "consultation room"
    shape: {box: [[16, 12], [24, 20]]}
    attributes: {color: "orange", size: "large", type: "consultation room", wing: "west"}
  - id: reception
    name: "reception"
    shape: {box: [[24, 12], [32, 20]]}
    attributes: {color: "beige", size: "large", type: "reception", wing: "central"}
  - id: exam_blue
    name: "exam room"
    shape: {box: [[32, 12], [40, 20]]}
    attributes: {color: "blue", size: "small", type: "exam room", wing: "east"}
  - id: exam_yellow
    name: "exam room"
    shape: {box: [[40, 12], [48, 20]]}
    attributes: {color: "yellow", size: "small", type: "exam room", wing: "east"}
  - id: xray
    name: "X-ray room"
    shape: {box: [[48, 12], [56, 20]]}
    attributes: {color: "grey", size: "large", type: "imaging room", wing: "east"}
  - id: staff_lounge
    name: "staff lounge"
    shape: {box: [[0, 0], [8, 8]]}
    attributes: {color: "red", size: "medium", type: "break room", wing: "west", owner: "staff"}
  - id: consult_small
    name: "consultation room"
    shape: {box: [[8, 0], [16, 8]]}
    attributes: {color: "orange", size: "small", type: "consultation room", wing: "west"}
  - id: restroom_west
    name: "restroom"
    shape: {box: [[16, 0], [24, 8]]}
    attributes: {color: "pink", size: "small", type: "restroom", wing: "west"}
  - id: waiting_room
    name: "waiting room"
    shape: {box: [[24, 0], [32, 8]]}
    attributes: {color: "green", size: "large", type: "waiting room", wing: "central"}
  - id: restroom_east
    name: "restroom"
    shape: {box: [[32, 0], [40, 8]]}
    attributes: {color: "pink", size: "small", type: "restroom", wing: "east"}
  - id: lab
    name: "lab"
    shape: {box: [[40, 0], [48, 8]]}
    attributes: {color: "white", size: "medium", type: "laboratory", wing: "east"}
  - id: dispensary
    name: "dispensary"
    shape: {box: [[48, 0], [56, 8]]}
    attributes: {color: "green", size: "small", type: "pharmacy", wing: "east"}
connections:
  - [west_corridor, east_corridor]
  - [west_corridor, office_kim]
  - [west_corridor, office_ruiz]
  - [west_corridor, consult_large]
  - [west_corridor, reception]
  - [east_corridor, reception]
  - [east_corridor, exam_blue]
  - [east_corridor, exam_yellow]
  - [east_corridor, xray]
  - [west_corridor, staff_lounge]
  - [west_corridor, consult_small]
  - [west_corridor, restroom_west]
  - [west_corridor, waiting_room]
  - [east_corridor, waiting_room]
  - [east_corridor, restroom_east]
  - [east_corridor, lab]
  - [east_corridor, dispensary]
