# Hatchery Cowork, floors 1 and 2: 14 rooms on a floor-1 and a floor-2 corridor joined by the stair and lift lobby; two kitchens (small yellow kitchenette on floor 1, medium red café bar on floor 2), two phone booths (orange 1 / lime 2), four meeting rooms (small green Huddle Room Fern and large navy Boardroom on floor 1, small beige Huddle Room Birch and large maroon Conference Room Summit on floor 2), two large open studios (white A / grey B), two small teal private offices (104 Priya Nair / 201 Marcus Bell), a lavender quiet room, a large pink members' lounge; the Design team has two rooms (Fern, Studio A).
# blind8 held-out world for referring expressions.
name: hatchery_cowork
description: "Hatchery Cowork, floors 1 and 2: 14 rooms on a floor-1 and a floor-2 corridor joined by the stair and lift lobby; two kitchens (small yellow kitchenette on floor 1, medium red caf\u00e9 bar on floor 2), two phone booths (orange 1 / lime 2), four meeting rooms (small green Huddle Room Fern and large navy Boardroom on floor 1, small beige Huddle Room Birch and large maroon Conference Room Summit on floor 2), two large open studios (white A / grey B), two small teal private offices (104 Priya Nair / 201 Marcus Bell), a lavender quiet room, a large pink members' lounge; the Design team has two rooms (Fern, Studio A)."
bounds: [[0, 0], [72, 20]]
start: stair_lobby
regions:
  - id: corridor_1
    name: floor 1 corridor
    kind: free
    shape: {box: [[0, 8], [32, 12]]}
    attributes: {floor: "1"}
  - id: stair_lobby
    name: stair and lift lobby
    kind: free
    shape: {box: [[32, 8], [40, 12]]}
  - id: corridor_2
    name: floor 2 corridor
    kind: free
    shape: {box: [[40, 8], [72, 12]]}
    attributes: {floor: "2"}
  - id: kitchenette
    name: "kitchenette"
    shape: {box: [[0, 12], [8, 20]]}
    attributes: {color: "yellow", size: "small", type: "kitchen", floor: "1"}
  - id: phone_booth_1
    name: "phone booth 1"
    shape: {box: [[8, 12], [16, 20]]}
    attributes: {color: "orange", size: "small", type: "phone booth", floor: "1"}
  - id: huddle_fern
    name: "Huddle Room Fern"
    shape: {box: [[16, 12], [24, 20]]}
    attributes: {color: "green", size: "small", type: "meeting room", floor: "1", owner: "Design team"}
  - id: boardroom
    name: "Boardroom"
    shape: {box: [[24, 12], [32, 20]]}
    attributes: {color: "navy", size: "large", type: "meeting room", floor: "1", owner: "Leadership team"}
  - id: studio_a
    name: "Open Studio A"
    shape: {box: [[0, 0], [8, 8]]}
    attributes: {color: "white", size: "large", type: "open workspace", floor: "1", owner: "Design team"}
  - id: office_104
    name: "Office 104"
    shape: {box: [[8, 0], [16, 8]]}
    attributes: {color: "teal", size: "small", type: "private office", floor: "1", owner: "Priya Nair"}
  - id: quiet_room
    name: "quiet room"
    shape: {box: [[16, 0], [24, 8]]}
    attributes: {color: "lavender", size: "medium", type: "focus room", floor: "1"}
  - id: cafe_bar
    name: "caf\u00e9 bar"
    shape: {box: [[40, 12], [48, 20]]}
    attributes: {color: "red", size: "medium", type: "kitchen", floor: "2"}
  - id: phone_booth_2
    name: "phone booth 2"
    shape: {box: [[48, 12], [56, 20]]}
    attributes: {color: "lime", size: "small", type: "phone booth", floor: "2"}
  - id: huddle_birch
    name: "Huddle Room Birch"
    shape: {box: [[56, 12], [64, 20]]}
    attributes: {color: "beige", size: "small", type: "meeting room", floor: "2", owner: "Sales team"}
  - id: summit_room
    name: "Conference Room Summit"
    shape: {box: [[64, 12], [72, 20]]}
    attributes: {color: "maroon", size: "large", type: "meeting room", floor: "2"}
  - id: studio_b
    name: "Open Studio B"
    shape: {box: [[40, 0], [48, 8]]}
    attributes: {color: "grey", size: "large", type: "open workspace", floor: "2", owner: "Engineering team"}
  - id: office_201
    name: "Office 201"
    shape: {box: [[48, 0], [56, 8]]}
    attributes: {color: "teal", size: "small", type: "private office", floor: "2", owner: "Marcus Bell"}
  - id: lounge
    name: "members' lounge"
    shape: {box: [[56, 0], [64, 8]]}
    attributes: {color: "pink", size: "large", type: "lounge", floor: "2"}
connections:
  - [corridor_1, stair_lobby]
  - [stair_lobby, corridor_2]
  - [corridor_1, kitchenette]
  - [corridor_1, phone_booth_1]
  - [corridor_1, huddle_fern]
  - [corridor_1, boardroom]
  - [corridor_1, studio_a]
  - [corridor_1, office_104]
  - [corridor_1, quiet_room]
  - [corridor_2, cafe_bar]
  - [corridor_2, phone_booth_2]
  - [corridor_2, huddle_birch]
  - [corridor_2, summit_room]
  - [corridor_2, studio_b]
  - [corridor_2, office_201]
  - [corridor_2, lounge]
