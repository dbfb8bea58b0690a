# A two-floor house written for the session-10 referring records of issue 14 (data/referring/house_dorm_wing.jsonl):
# two bathrooms upstairs (white bathroom, teal en-suite) and a mint powder room downstairs, two offices told apart by
# floor and owner (Mr. Grant's navy study downstairs, Dr. Okoye's olive office upstairs), three bedrooms and a nursery
# upstairs told apart by colour, size and owner, two yellows (mustard kitchen, pale yellow nursery) and Leo owning two rooms.
name: hillcrest house
description: A family house on two floors joined by a staircase.
bounds: [[0, 0], [36, 20]]
start: hall
regions:
  - id: hall
    name: hall
    kind: free
    attributes: {floor: 1}
    shape: {box: [[0, 0], [36, 2]]}
  - id: stairs
    name: stairs
    kind: free
    shape: {box: [[0, 2], [4, 18]]}
  - id: landing
    name: landing
    kind: free
    attributes: {floor: 2}
    shape: {box: [[0, 18], [36, 20]]}
  - id: kitchen
    name: kitchen
    attributes: {type: kitchen, floor: 1, color: mustard yellow, size: large}
    shape: {box: [[4, 2], [8, 9]]}
  - id: living_room
    name: living room
    attributes: {type: living room, floor: 1, color: sage green, size: large}
    shape: {box: [[8, 2], [12, 9]]}
  - id: dining_room
    name: dining room
    attributes: {type: dining room, floor: 1, color: burgundy, size: medium}
    shape: {box: [[12, 2], [16, 9]]}
  - id: powder_room
    name: powder room
    attributes: {type: bathroom, floor: 1, color: mint green, size: small}
    shape: {box: [[16, 2], [20, 9]]}
  - id: study
    name: study
    attributes: {type: office, floor: 1, color: navy blue, size: small, owner: Grant}
    shape: {box: [[20, 2], [24, 9]]}
  - id: mudroom
    name: mudroom
    attributes: {type: mudroom, floor: 1, color: grey, size: small}
    shape: {box: [[24, 2], [28, 9]]}
  - id: playroom
    name: playroom
    attributes: {type: playroom, floor: 1, color: orange, size: medium, owner: Leo}
    shape: {box: [[28, 2], [32, 9]]}
  - id: laundry
    name: laundry room
    attributes: {type: laundry room, floor: 1, color: white, size: small}
    shape: {box: [[32, 2], [36, 9]]}
  - id: master_bedroom
    name: master bedroom
    attributes: {type: bedroom, floor: 2, color: lavender, size: large, owner: Ana}
    shape: {box: [[4, 11], [8, 18]]}
  - id: leo_bedroom
    name: Leo's room
    attributes: {type: bedroom, floor: 2, color: sky blue, size: small, owner: Leo}
    shape: {box: [[8, 11], [12, 18]]}
  - id: guest_bedroom
    name: guest bedroom
    attributes: {type: bedroom, floor: 2, color: salmon pink, size: medium}
    shape: {box: [[12, 11], [16, 18]]}
  - id: nursery
    name: nursery
    attributes: {type: nursery, floor: 2, color: pale yellow, size: small, owner: Mia}
    shape: {box: [[16, 11], [20, 18]]}
  - id: bathroom
    name: bathroom
    attributes: {type: bathroom, floor: 2, color: white, size: medium}
    shape: {box: [[20, 11], [24, 18]]}
  - id: ensuite
    name: en-suite
    attributes: {type: bathroom, floor: 2, color: teal, size: small}
    shape: {box: [[24, 11], [28, 18]]}
  - id: office
    name: office
    attributes: {type: office, floor: 2, color: olive, size: small, owner: Okoye}
    shape: {box: [[28, 11], [32, 18]]}
  - id: craft_room
    name: craft room
    attributes: {type: craft room, floor: 2, color: purple, size: small}
    shape: {box: [[32, 11], [36, 18]]}
