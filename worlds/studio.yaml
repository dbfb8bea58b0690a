# A live-work studio with exactly ONE meeting room, ONE bedroom, ONE bathroom, ONE office and ONE kitchen,
# so "go to the meeting room" or "the bathroom" is clear here while it is ambiguous in office.yaml and
# house.yaml. "The room" is still ambiguous: there are several rooms.
name: studio
description: A small live-work studio; one meeting room, one bedroom, one bathroom, a home office, a kitchen and a balcony.
bounds: [[0, 0], [18, 10]]
start: entrance
regions:
  - id: entrance
    name: entrance
    aliases: [front door, entryway, door]
    kind: free
    shape: {box: [[0, 0], [4, 6]]}
  - id: living_room
    name: living room
    aliases: [lounge, living area, sitting room]
    shape: {box: [[4, 0], [11, 6]]}
    attributes: {type: living room, size: large, color: grey}
  - id: kitchen
    name: kitchen
    aliases: [kitchenette, cooking area]
    shape: {box: [[11, 0], [16, 6]]}
    attributes: {type: kitchen, color: white}
  - id: balcony
    name: balcony
    aliases: [terrace, deck]
    shape: {box: [[16, 0], [18, 6]]}
    attributes: {type: balcony}
  - id: bedroom
    name: bedroom
    aliases: [sleeping room]
    shape: {box: [[0, 6], [5, 10]]}
    attributes: {type: bedroom, color: blue}
  - id: bathroom
    name: bathroom
    aliases: [restroom, toilet, washroom]
    shape: {box: [[5, 6], [8, 10]]}
    attributes: {type: bathroom, size: small}
  - id: office
    name: home office
    aliases: [office, study, workroom]
    shape: {box: [[8, 6], [12, 10]]}
    attributes: {type: office}
  - id: meeting_room
    name: meeting room
    aliases: [conference room, client room]
    shape: {box: [[12, 6], [18, 10]]}
    attributes: {type: meeting room, color: green}
connections:
  - [entrance, living_room]
  - [living_room, kitchen]
  - [kitchen, balcony]
  - [entrance, bedroom]
  - [bedroom, bathroom]
  - [living_room, bathroom]
  - [living_room, office]
  - [office, meeting_room]
  - [kitchen, meeting_room]
