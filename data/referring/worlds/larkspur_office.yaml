# An office floor written for the session-9 referring records of issue 14 (data/referring/office_school.jsonl):
# two floors with a west and an east wing; meeting rooms named after trees (the names do not say the type),
# two navy ones that differ only by size (Aspen, Willow) and a third upstairs (Summit), two small ones
# upstairs that differ only by colour (Juniper sage, Cedar maroon), offices named after their owners, two of
# them differing only by owner (Ana and Li, both lavender and small), two phone booths in near reds
# (crimson, scarlet), two white restrooms on different floors and wings.
name: larkspur office
description: A two-floor office with a west and an east wing on each floor and a stair core in the middle.
bounds: [[0, 0], [40, 22]]
start: lobby
regions:
  - id: lobby
    name: lobby
    kind: free
    attributes: {floor: 1}
    shape: {box: [[16, 0], [24, 12]]}
  - id: stair_core
    name: stair core
    kind: free
    attributes: {floor: 2}
    shape: {box: [[16, 12], [24, 22]]}
  - id: reception
    name: front desk
    attributes: {type: reception, floor: 1, wing: west, color: beige, size: large}
    shape: {box: [[10, 0], [16, 5]]}
  - id: aspen
    name: Aspen
    attributes: {type: meeting room, floor: 1, wing: west, color: navy, size: large}
    shape: {box: [[0, 0], [10, 5]]}
  - id: willow
    name: Willow
    attributes: {type: meeting room, floor: 1, wing: west, color: navy, size: small}
    shape: {box: [[0, 5], [5, 10]]}
  - id: wc_1
    name: WC 1
    attributes: {type: restroom, floor: 1, wing: west, color: white, size: small}
    shape: {box: [[5, 5], [10, 10]]}
  - id: booth_1
    name: Booth 1
    attributes: {type: phone booth, floor: 1, wing: west, color: crimson, size: small}
    shape: {box: [[10, 5], [13, 10]]}
  - id: booth_2
    name: Booth 2
    attributes: {type: phone booth, floor: 1, wing: west, color: scarlet, size: small}
    shape: {box: [[13, 5], [16, 10]]}
  - id: galley
    name: the Galley
    attributes: {type: kitchen, floor: 1, wing: east, color: orange, size: large}
    shape: {box: [[24, 0], [32, 5]]}
  - id: rack_room
    name: Rack Room
    attributes: {type: server room, floor: 1, wing: east, color: black, size: small}
    shape: {box: [[32, 0], [40, 5]]}
  - id: wellness
    name: Oasis
    attributes: {type: wellness room, floor: 1, wing: east, color: mint, size: small}
    shape: {box: [[24, 5], [30, 10]]}
  - id: depot
    name: Depot
    attributes: {type: storage room, floor: 1, wing: east, color: grey, size: large}
    shape: {box: [[30, 5], [40, 10]]}
  - id: office_ana
    name: Ana Ruiz
    attributes: {type: office, floor: 2, wing: west, color: lavender, size: small, owner: Ana}
    shape: {box: [[0, 12], [5, 17]]}
  - id: office_tom
    name: Tom Becker
    attributes: {type: office, floor: 2, wing: west, color: peach, size: large, owner: Tom}
    shape: {box: [[5, 12], [11, 17]]}
  - id: office_li
    name: Li Wei
    attributes: {type: office, floor: 2, wing: west, color: lavender, size: small, owner: Li}
    shape: {box: [[11, 12], [16, 17]]}
  - id: nest
    name: the Nest
    attributes: {type: lounge, floor: 2, wing: west, color: mustard, size: large}
    shape: {box: [[0, 17], [10, 22]]}
  - id: wc_2
    name: WC 2
    attributes: {type: restroom, floor: 2, wing: west, color: white, size: small}
    shape: {box: [[10, 17], [16, 22]]}
  - id: juniper
    name: Juniper
    attributes: {type: meeting room, floor: 2, wing: east, color: sage, size: small}
    shape: {box: [[24, 12], [30, 17]]}
  - id: cedar
    name: Cedar
    attributes: {type: meeting room, floor: 2, wing: east, color: maroon, size: small}
    shape: {box: [[30, 12], [36, 17]]}
  - id: print_hub
    name: Print Hub
    attributes: {type: copy room, floor: 2, wing: east, color: grey, size: small}
    shape: {box: [[36, 12], [40, 17]]}
  - id: snack_bar
    name: Snack Bar
    attributes: {type: kitchenette, floor: 2, wing: east, color: yellow, size: small}
    shape: {box: [[24, 17], [32, 22]]}
  - id: summit
    name: Summit
    attributes: {type: meeting room, floor: 2, wing: east, color: navy, size: large}
    shape: {box: [[32, 17], [40, 22]]}
