# A school written for the session-9 referring records of issue 14 (data/referring/office_school.jsonl): two
# floors with a north and a south wing; classrooms told apart by teacher (owner), colour and size (101 and 102
# both yellow, differing by size; 201 and 203 both light blue, differing by size), places whose names do not
# say the type (Oak Hall is the cafeteria, the Stacks the library, Curie the science lab, Turing the computer
# lab, Mozart the music room, Sick Bay the infirmary), two purple rooms upstairs (art and music) and two
# white restrooms on different floors.
name: hollis school
description: A two-floor school with a north and a south wing and a central entrance hall and staircase.
bounds: [[0, 0], [40, 22]]
start: entrance
regions:
  - id: entrance
    name: entrance hall
    kind: free
    attributes: {floor: 1}
    shape: {box: [[16, 0], [24, 12]]}
  - id: staircase
    name: staircase
    kind: free
    attributes: {floor: 2}
    shape: {box: [[16, 12], [24, 22]]}
  - id: room_101
    name: Room 101
    attributes: {type: classroom, floor: 1, wing: north, color: yellow, size: small, owner: Okafor}
    shape: {box: [[0, 0], [5, 5]]}
  - id: room_102
    name: Room 102
    attributes: {type: classroom, floor: 1, wing: north, color: yellow, size: large, owner: Diaz}
    shape: {box: [[5, 0], [11, 5]]}
  - id: lane_office
    name: Lane Suite
    attributes: {type: office, floor: 1, wing: north, color: beige, size: small, owner: Lane}
    shape: {box: [[11, 0], [16, 5]]}
  - id: sick_bay
    name: Sick Bay
    attributes: {type: infirmary, floor: 1, wing: north, color: pink, size: small}
    shape: {box: [[0, 5], [6, 10]]}
  - id: lavatories_a
    name: Lavatories A
    attributes: {type: restroom, floor: 1, wing: north, color: white, size: small}
    shape: {box: [[6, 5], [11, 10]]}
  - id: staff_room
    name: Common Room
    attributes: {type: staff room, floor: 1, wing: north, color: teal, size: small}
    shape: {box: [[11, 5], [16, 10]]}
  - id: oak_hall
    name: Oak Hall
    attributes: {type: cafeteria, floor: 1, wing: south, color: orange, size: large}
    shape: {box: [[24, 0], [32, 5]]}
  - id: stacks
    name: the Stacks
    attributes: {type: library, floor: 1, wing: south, color: burgundy, size: large}
    shape: {box: [[24, 5], [32, 10]]}
  - id: fieldhouse
    name: Fieldhouse
    attributes: {type: gymnasium, floor: 1, wing: south, color: navy, size: large}
    shape: {box: [[32, 0], [40, 10]]}
  - id: room_201
    name: Room 201
    attributes: {type: classroom, floor: 2, wing: north, color: light blue, size: small, owner: Chen}
    shape: {box: [[0, 12], [5, 17]]}
  - id: room_202
    name: Room 202
    attributes: {type: classroom, floor: 2, wing: north, color: forest green, size: small, owner: Patel}
    shape: {box: [[5, 12], [11, 17]]}
  - id: room_203
    name: Room 203
    attributes: {type: classroom, floor: 2, wing: north, color: light blue, size: large, owner: Ito}
    shape: {box: [[11, 12], [16, 17]]}
  - id: lavatories_b
    name: Lavatories B
    attributes: {type: restroom, floor: 2, wing: north, color: white, size: small}
    shape: {box: [[0, 17], [8, 22]]}
  - id: quiet_room
    name: Quiet Room
    attributes: {type: counselling room, floor: 2, wing: north, color: lilac, size: small}
    shape: {box: [[8, 17], [16, 22]]}
  - id: curie
    name: Curie
    attributes: {type: science lab, floor: 2, wing: south, color: white, size: large}
    shape: {box: [[24, 12], [32, 17]]}
  - id: turing
    name: Turing
    attributes: {type: computer lab, floor: 2, wing: south, color: grey, size: small}
    shape: {box: [[32, 12], [40, 17]]}
  - id: studio
    name: Studio
    attributes: {type: art room, floor: 2, wing: south, color: purple, size: small}
    shape: {box: [[24, 17], [32, 22]]}
  - id: mozart
    name: Mozart
    attributes: {type: music room, floor: 2, wing: south, color: purple, size: large}
    shape: {box: [[32, 17], [40, 22]]}
