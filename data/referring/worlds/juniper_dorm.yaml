# A residence-hall floor written for the session-10 referring records of issue 14 (data/referring/house_dorm_wing.jsonl):
# six student rooms told apart by number, resident, colour and size, two lounges (orange Sunset Lounge, purple TV room),
# two shower rooms sharing a name (Showers A, Showers B), two storage rooms, a purple student room beside the purple
# lounge and a lilac quiet room.
name: juniper dorm
description: The third floor of a residence hall, student rooms on the north side of a corridor and shared rooms on the south.
bounds: [[0, 0], [40, 14]]
start: elevator_lobby
regions:
  - id: corridor
    name: corridor
    kind: free
    shape: {box: [[0, 6], [40, 8]]}
  - id: elevator_lobby
    name: elevator lobby
    kind: free
    shape: {box: [[36, 0], [40, 6]]}
  - id: room_301
    name: Room 301
    attributes: {type: bedroom, color: coral, size: small, owner: Priya}
    shape: {box: [[0, 8], [4, 14]]}
  - id: room_302
    name: Room 302
    attributes: {type: bedroom, color: mint, size: small, owner: Marcus}
    shape: {box: [[4, 8], [8, 14]]}
  - id: room_303
    name: Room 303
    attributes: {type: bedroom, color: maroon, size: large, owner: Sofia}
    shape: {box: [[8, 8], [12, 14]]}
  - id: room_304
    name: Room 304
    attributes: {type: bedroom, color: turquoise, size: large, owner: Jamal}
    shape: {box: [[12, 8], [16, 14]]}
  - id: room_305
    name: Room 305
    attributes: {type: bedroom, color: purple, size: small, owner: Kenji}
    shape: {box: [[16, 8], [20, 14]]}
  - id: room_306
    name: Room 306
    attributes: {type: bedroom, color: mustard, size: small, owner: Elena}
    shape: {box: [[20, 8], [24, 14]]}
  - id: sunset_lounge
    name: Sunset Lounge
    attributes: {type: lounge, color: orange, size: large}
    shape: {box: [[24, 8], [28, 14]]}
  - id: study_room
    name: Study Room
    attributes: {type: study room, color: forest green, size: medium}
    shape: {box: [[28, 8], [32, 14]]}
  - id: kitchenette
    name: kitchenette
    attributes: {type: kitchen, color: red, size: small}
    shape: {box: [[32, 8], [36, 14]]}
  - id: ra_office
    name: RA Office
    attributes: {type: office, color: beige, size: small, owner: Ortiz}
    shape: {box: [[36, 8], [40, 14]]}
  - id: showers_a
    name: Showers A
    attributes: {type: bathroom, color: white, size: medium}
    shape: {box: [[0, 0], [4, 6]]}
  - id: showers_b
    name: Showers B
    attributes: {type: bathroom, color: light grey, size: medium}
    shape: {box: [[4, 0], [8, 6]]}
  - id: laundry
    name: laundry room
    attributes: {type: laundry room, color: pale blue, size: medium}
    shape: {box: [[8, 0], [12, 6]]}
  - id: storage
    name: storage closet
    attributes: {type: storage room, color: brown, size: small}
    shape: {box: [[12, 0], [16, 6]]}
  - id: vending
    name: vending nook
    attributes: {type: vending area, color: lime, size: small}
    shape: {box: [[16, 0], [20, 6]]}
  - id: practice_room
    name: practice room
    attributes: {type: music room, color: navy, size: small}
    shape: {box: [[20, 0], [24, 6]]}
  - id: tv_room
    name: TV room
    attributes: {type: lounge, color: purple, size: medium}
    shape: {box: [[24, 0], [28, 6]]}
  - id: quiet_room
    name: quiet room
    attributes: {type: quiet room, color: lilac, size: small}
    shape: {box: [[28, 0], [32, 6]]}
  - id: bike_room
    name: bike room
    attributes: {type: storage room, color: grey, size: medium}
    shape: {box: [[32, 0], [36, 6]]}
