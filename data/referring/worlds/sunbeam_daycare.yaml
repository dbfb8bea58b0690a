# A daycare centre written for the session-11 referring records of issue 14 (data/referring/library_daycare.jsonl):
# group rooms named after animals and told apart by teacher, colour, size and floor (two yellows: lemon Butterfly Room
# downstairs, mustard Bumblebee Room upstairs), a sleeping room, an "arts and crafts room" whose name holds "and", a
# health room, the children's toilets downstairs and a staff toilet upstairs, a music room, a gross motor room.
name: sunbeam daycare
description: A daycare centre on two floors; an entrance hall and a corridor downstairs, a hallway upstairs, joined by stairs.
bounds: [[0, 0], [44, 20]]
start: entrance
regions:
  - id: entrance
    name: entrance hall
    kind: free
    attributes: {floor: 1}
    shape: {box: [[0, 0], [4, 2]]}
  - id: corridor
    name: corridor
    kind: free
    attributes: {floor: 1}
    shape: {box: [[4, 0], [44, 2]]}
  - id: stairs
    name: stairs
    kind: free
    shape: {box: [[0, 2], [4, 18]]}
  - id: upstairs_hallway
    name: upstairs hallway
    kind: free
    attributes: {floor: 2}
    shape: {box: [[0, 18], [44, 20]]}
  - id: butterfly_room
    name: Butterfly Room
    attributes: {type: classroom, floor: 1, color: lemon yellow, size: small, owner: Rosa}
    shape: {box: [[4, 2], [8, 9]]}
  - id: ladybug_room
    name: Ladybug Room
    attributes: {type: classroom, floor: 1, color: red, size: medium, owner: Dev}
    shape: {box: [[8, 2], [12, 9]]}
  - id: frog_room
    name: Frog Room
    attributes: {type: classroom, floor: 1, color: green, size: large, owner: Hana}
    shape: {box: [[12, 2], [16, 9]]}
  - id: sleeping_room
    name: sleeping room
    attributes: {type: sleeping room, floor: 1, color: lavender, size: medium}
    shape: {box: [[16, 2], [20, 9]]}
  - id: arts_crafts
    name: arts and crafts room
    attributes: {type: art room, floor: 1, color: orange, size: medium}
    shape: {box: [[20, 2], [24, 9]]}
  - id: health_room
    name: health room
    attributes: {type: first aid room, floor: 1, color: mint, size: small}
    shape: {box: [[24, 2], [28, 9]]}
  - id: kids_toilets
    name: children's toilets
    attributes: {type: restroom, floor: 1, color: sky blue, size: small}
    shape: {box: [[28, 2], [32, 9]]}
  - id: kitchen
    name: kitchen
    attributes: {type: kitchen, floor: 1, color: white, size: small}
    shape: {box: [[32, 2], [36, 9]]}
  - id: motor_room
    name: gross motor room
    attributes: {type: playroom, floor: 1, color: teal, size: large}
    shape: {box: [[36, 2], [40, 9]]}
  - id: owl_room
    name: Owl Room
    attributes: {type: classroom, floor: 2, color: purple, size: medium, owner: Ines}
    shape: {box: [[4, 11], [8, 18]]}
  - id: bumblebee_room
    name: Bumblebee Room
    attributes: {type: classroom, floor: 2, color: mustard, size: large, owner: Omar}
    shape: {box: [[8, 11], [12, 18]]}
  - id: music_room
    name: music room
    attributes: {type: music room, floor: 2, color: navy, size: small}
    shape: {box: [[12, 11], [16, 18]]}
  - id: staff_room
    name: staff room
    attributes: {type: break room, floor: 2, color: beige, size: medium}
    shape: {box: [[16, 11], [20, 18]]}
  - id: director_office
    name: director's office
    attributes: {type: office, floor: 2, color: maroon, size: small, owner: Patel}
    shape: {box: [[20, 11], [24, 18]]}
  - id: staff_toilet
    name: staff toilet
    attributes: {type: restroom, floor: 2, color: grey, size: small}
    shape: {box: [[24, 11], [28, 18]]}
  - id: storage
    name: storage room
    attributes: {type: storage room, floor: 2, color: brown, size: small}
    shape: {box: [[28, 11], [32, 18]]}
