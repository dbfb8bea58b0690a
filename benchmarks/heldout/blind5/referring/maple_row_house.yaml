# A two-floor family home: 14 rooms along a ground-floor hallway and an upstairs landing joined by the stairs; two small white bathrooms (ground / upstairs), two small blue offices (Ana's / Ben's), two green bedrooms (large master / medium guest), two small grey rooms (laundry downstairs / storage upstairs).
# blind5 held-out world for referring expressions.
name: maple_row_house
description: "A two-floor family home: 14 rooms along a ground-floor hallway and an upstairs landing joined by the stairs; two small white bathrooms (ground / upstairs), two small blue offices (Ana's / Ben's), two green bedrooms (large master / medium guest), two small grey rooms (laundry downstairs / storage upstairs)."
bounds: [[0, 0], [72, 20]]
start: hallway
regions:
  - id: hallway
    name: hallway
    kind: free
    shape: {box: [[0, 8], [32, 12]]}
    attributes: {floor: ground}
  - id: stairs
    name: stairs
    kind: free
    shape: {box: [[32, 8], [40, 12]]}
  - id: landing
    name: landing
    kind: free
    shape: {box: [[40, 8], [72, 12]]}
    attributes: {floor: second}
  - id: kitchen
    name: "kitchen"
    shape: {box: [[0, 12], [8, 20]]}
    attributes: {color: "yellow", size: "large", type: "kitchen", floor: "ground"}
  - id: living_room
    name: "living room"
    shape: {box: [[8, 12], [16, 20]]}
    attributes: {color: "red", size: "large", type: "living room", floor: "ground"}
  - id: dining_room
    name: "dining room"
    shape: {box: [[16, 12], [24, 20]]}
    attributes: {color: "brown", size: "medium", type: "dining room", floor: "ground"}
  - id: bathroom_ground
    name: "bathroom"
    shape: {box: [[24, 12], [32, 20]]}
    attributes: {color: "white", size: "small", type: "bathroom", floor: "ground"}
  - id: office_ana
    name: "office"
    shape: {box: [[0, 0], [8, 8]]}
    attributes: {color: "blue", size: "small", type: "office", floor: "ground", owner: "Ana"}
  - id: office_ben
    name: "office"
    shape: {box: [[8, 0], [16, 8]]}
    attributes: {color: "blue", size: "small", type: "office", floor: "ground", owner: "Ben"}
  - id: laundry_room
    name: "laundry room"
    shape: {box: [[16, 0], [24, 8]]}
    attributes: {color: "grey", size: "small", type: "laundry room", floor: "ground"}
  - id: master_bedroom
    name: "master bedroom"
    shape: {box: [[40, 12], [48, 20]]}
    attributes: {color: "green", size: "large", type: "bedroom", floor: "second"}
  - id: guest_bedroom
    name: "guest bedroom"
    shape: {box: [[48, 12], [56, 20]]}
    attributes: {color: "green", size: "medium", type: "bedroom", floor: "second"}
  - id: mia_bedroom
    name: "bedroom"
    shape: {box: [[56, 12], [64, 20]]}
    attributes: {color: "pink", size: "small", type: "bedroom", floor: "second", owner: "Mia"}
  - id: bathroom_upper
    name: "bathroom"
    shape: {box: [[64, 12], [72, 20]]}
    attributes: {color: "white", size: "small", type: "bathroom", floor: "second"}
  - id: study
    name: "study"
    shape: {box: [[40, 0], [48, 8]]}
    attributes: {color: "purple", size: "medium", type: "study", floor: "second", owner: "Leo"}
  - id: playroom
    name: "playroom"
    shape: {box: [[48, 0], [56, 8]]}
    attributes: {color: "orange", size: "medium", type: "playroom", floor: "second"}
  - id: storage_room
    name: "storage room"
    shape: {box: [[56, 0], [64, 8]]}
    attributes: {color: "grey", size: "small", type: "storage room", floor: "second"}
connections:
  - [hallway, stairs]
  - [stairs, landing]
  - [hallway, kitchen]
  - [hallway, living_room]
  - [hallway, dining_room]
  - [hallway, bathroom_ground]
  - [hallway, office_ana]
  - [hallway, office_ben]
  - [hallway, laundry_room]
  - [landing, master_bedroom]
  - [landing, guest_bedroom]
  - [landing, mia_bedroom]
  - [landing, bathroom_upper]
  - [landing, study]
  - [landing, playroom]
  - [landing, storage_room]
