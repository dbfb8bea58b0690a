# A three-floor office with an east and a west wing, written for the referring-expression benchmark
# (benchmarks/referring.py): two conference rooms, two restrooms, a kitchenette and a break room, offices of
# named people, told apart by wing, floor, size, owner and colour.
name: quay offices
description: Offices on three floors, each with an east and a west wing around a central stair core.
bounds: [[0, 0], [30, 30]]
start: lobby
regions:
  - id: lobby
    name: lobby
    kind: free
    attributes: {floor: 1}
    shape: {box: [[12, 0], [18, 10]]}
  - id: core_2
    name: second floor stair core
    kind: free
    attributes: {floor: 2}
    shape: {box: [[12, 10], [18, 20]]}
  - id: core_3
    name: third floor stair core
    kind: free
    attributes: {floor: 3}
    shape: {box: [[12, 20], [18, 30]]}
  - id: reception
    name: reception
    attributes: {type: reception, floor: 1, wing: west, color: beige, size: large}
    shape: {box: [[6, 0], [12, 5]]}
  - id: mail_room
    name: mail room
    attributes: {type: mail room, floor: 1, wing: west, color: grey, size: small}
    shape: {box: [[6, 5], [12, 10]]}
  - id: break_room
    name: break room
    attributes: {type: break room, floor: 1, wing: east, color: lime, size: large}
    shape: {box: [[18, 0], [24, 5]]}
  - id: restroom_east
    name: restroom
    attributes: {type: restroom, floor: 1, wing: east, color: turquoise, size: small}
    shape: {box: [[18, 5], [24, 10]]}
  - id: server_room
    name: server room
    attributes: {type: server room, floor: 1, wing: east, color: black, size: small}
    shape: {box: [[24, 0], [30, 10]]}
  - id: conference_west
    name: Harbour conference room
    attributes: {type: conference room, floor: 2, wing: west, color: navy, size: large}
    shape: {box: [[6, 10], [12, 15]]}
  - id: restroom_west
    name: restroom
    attributes: {type: restroom, floor: 2, wing: west, color: lavender, size: large}
    shape: {box: [[6, 15], [12, 20]]}
  - id: kitchenette
    name: kitchenette
    attributes: {type: kitchenette, floor: 2, wing: east, color: tomato red, size: small}
    shape: {box: [[18, 10], [24, 15]]}
  - id: conference_east
    name: Lighthouse conference room
    attributes: {type: conference room, floor: 2, wing: east, color: orange, size: small}
    shape: {box: [[18, 15], [24, 20]]}
  - id: office_ana
    name: Ana's office
    attributes: {type: office, floor: 3, wing: west, color: white, size: large, owner: Ana}
    shape: {box: [[6, 20], [12, 25]]}
  - id: office_ben
    name: Ben's office
    attributes: {type: office, floor: 3, wing: west, color: mustard, size: small, owner: Ben}
    shape: {box: [[6, 25], [12, 30]]}
  - id: office_chloe
    name: Chloe's office
    attributes: {type: office, floor: 3, wing: east, color: pink, size: small, owner: Chloe}
    shape: {box: [[18, 20], [24, 25]]}
  - id: library
    name: library
    attributes: {type: library, floor: 3, wing: east, color: forest green, size: large}
    shape: {box: [[18, 25], [24, 30]]}
