# A two-floor office whose rooms are told apart by owner, floor, size and colour: two kitchenettes, three
# meeting rooms, offices of named people (data/referring/README.md).
name: loft office
description: Two floors of a converted warehouse joined by a stairwell.
bounds: [[0, 0], [30, 20]]
start: stairwell
regions:
  - id: stairwell
    name: stairwell
    aliases: [stairs]
    kind: free
    shape: {box: [[12, 8], [18, 12]]}
  - id: corridor_ground
    name: ground floor corridor
    kind: free
    shape: {box: [[0, 8], [12, 12]]}
    attributes: {floor: 1}
  - id: corridor_upper
    name: upper corridor
    kind: free
    shape: {box: [[18, 8], [30, 12]]}
    attributes: {floor: 2}
  - id: kitchenette_1
    name: ground floor kitchenette
    shape: {box: [[0, 0], [4, 8]]}
    attributes: {type: kitchenette, floor: 1, color: lime green, size: small}
  - id: kitchenette_2
    name: upper kitchenette
    shape: {box: [[18, 0], [22, 8]]}
    attributes: {type: kitchenette, floor: 2, color: terracotta, size: large}
  - id: meeting_teal
    name: Harbour meeting room
    shape: {box: [[4, 0], [8, 8]]}
    attributes: {type: meeting room, floor: 1, color: teal, size: large}
  - id: meeting_plum
    name: Orchard meeting room
    shape: {box: [[8, 0], [12, 8]]}
    attributes: {type: meeting room, floor: 1, color: plum, size: small}
  - id: meeting_gold
    name: Summit meeting room
    shape: {box: [[22, 0], [26, 8]]}
    attributes: {type: meeting room, floor: 2, color: mustard yellow, size: medium}
  - id: office_priya
    name: Priya's office
    shape: {box: [[26, 0], [30, 8]]}
    attributes: {type: office, owner: Priya, floor: 2, color: white}
  - id: office_tomas
    name: Tomás's office
    shape: {box: [[0, 12], [6, 20]]}
    attributes: {type: office, owner: Tomás, floor: 1, color: sky blue}
  - id: office_june
    name: June's office
    shape: {box: [[18, 12], [24, 20]]}
    attributes: {type: office, owner: June, floor: 2, color: navy}
  - id: server_room
    name: server room
    shape: {box: [[6, 12], [12, 20]]}
    attributes: {type: server room, floor: 1, color: black}
  - id: lounge
    name: lounge
    aliases: [break area]
    shape: {box: [[24, 12], [30, 20]]}
    attributes: {type: lounge, floor: 2, color: orange, size: large}
