# The Marlowe, a boutique hotel, floors 2 and 3: 14 rooms on a second-floor and a third-floor corridor joined by the lift lobby; two teal double rooms (small 201 on floor 2 / large 302 on floor 3, both Mr. Haddad's), a turquoise double (202), ivory single 203 vs cream double 205, maroon Garden Suite vs crimson Room 301, three large suites (maroon, navy, gold), two grey linen rooms (one per floor), two single rooms (ivory 203, lavender 305), two rooms of Ms. Ito (202, 305).
# blind7 held-out world for referring expressions.
name: marlowe_hotel
description: "The Marlowe, a boutique hotel, floors 2 and 3: 14 rooms on a second-floor and a third-floor corridor joined by the lift lobby; two teal double rooms (small 201 on floor 2 / large 302 on floor 3, both Mr. Haddad's), a turquoise double (202), ivory single 203 vs cream double 205, maroon Garden Suite vs crimson Room 301, three large suites (maroon, navy, gold), two grey linen rooms (one per floor), two single rooms (ivory 203, lavender 305), two rooms of Ms. Ito (202, 305)."
bounds: [[0, 0], [72, 20]]
start: lift_lobby
regions:
  - id: corridor_2
    name: second-floor corridor
    kind: free
    shape: {box: [[0, 8], [32, 12]]}
    attributes: {floor: "2"}
  - id: lift_lobby
    name: lift lobby
    kind: free
    shape: {box: [[32, 8], [40, 12]]}
  - id: corridor_3
    name: third-floor corridor
    kind: free
    shape: {box: [[40, 8], [72, 12]]}
    attributes: {floor: "3"}
  - id: room_201
    name: "Room 201"
    shape: {box: [[0, 12], [8, 20]]}
    attributes: {color: "teal", size: "small", type: "double room", floor: "2", owner: "Mr. Haddad", view: "courtyard"}
  - id: room_202
    name: "Room 202"
    shape: {box: [[8, 12], [16, 20]]}
    attributes: {color: "turquoise", size: "large", type: "double room", floor: "2", owner: "Ms. Ito", view: "street"}
  - id: room_203
    name: "Room 203"
    shape: {box: [[16, 12], [24, 20]]}
    attributes: {color: "ivory", size: "small", type: "single room", floor: "2", view: "courtyard"}
  - id: garden_suite
    name: "Garden Suite"
    shape: {box: [[24, 12], [32, 20]]}
    attributes: {color: "maroon", size: "large", type: "suite", floor: "2", owner: "Dr. Kowalski", view: "garden"}
  - id: linen_2
    name: "linen room"
    shape: {box: [[0, 0], [8, 8]]}
    attributes: {color: "grey", size: "small", type: "linen room", floor: "2"}
  - id: reading_lounge
    name: "reading lounge"
    shape: {box: [[8, 0], [16, 8]]}
    attributes: {color: "green", size: "medium", type: "lounge", floor: "2", view: "garden"}
  - id: room_205
    name: "Room 205"
    shape: {box: [[16, 0], [24, 8]]}
    attributes: {color: "cream", size: "medium", type: "double room", floor: "2", owner: "Mrs. Alvarez", view: "street"}
  - id: room_301
    name: "Room 301"
    shape: {box: [[40, 12], [48, 20]]}
    attributes: {color: "crimson", size: "small", type: "double room", floor: "3", owner: "Professor Lin", view: "courtyard"}
  - id: room_302
    name: "Room 302"
    shape: {box: [[48, 12], [56, 20]]}
    attributes: {color: "teal", size: "large", type: "double room", floor: "3", owner: "Mr. Haddad", view: "sea"}
  - id: harbour_suite
    name: "Harbour Suite"
    shape: {box: [[56, 12], [64, 20]]}
    attributes: {color: "navy", size: "large", type: "suite", floor: "3", owner: "Sir Edward Blake", view: "sea"}
  - id: rooftop_suite
    name: "Rooftop Suite"
    shape: {box: [[64, 12], [72, 20]]}
    attributes: {color: "gold", size: "large", type: "suite", floor: "3", view: "sea"}
  - id: linen_3
    name: "linen room"
    shape: {box: [[40, 0], [48, 8]]}
    attributes: {color: "grey", size: "small", type: "linen room", floor: "3"}
  - id: fitness_room
    name: "fitness room"
    shape: {box: [[48, 0], [56, 8]]}
    attributes: {color: "black", size: "medium", type: "gym", floor: "3", view: "street"}
  - id: room_305
    name: "Room 305"
    shape: {box: [[56, 0], [64, 8]]}
    attributes: {color: "lavender", size: "small", type: "single room", floor: "3", owner: "Ms. Ito", view: "courtyard"}
connections:
  - [corridor_2, lift_lobby]
  - [lift_lobby, corridor_3]
  - [corridor_2, room_201]
  - [corridor_2, room_202]
  - [corridor_2, room_203]
  - [corridor_2, garden_suite]
  - [corridor_2, linen_2]
  - [corridor_2, reading_lounge]
  - [corridor_2, room_205]
  - [corridor_3, room_301]
  - [corridor_3, room_302]
  - [corridor_3, harbour_suite]
  - [corridor_3, rooftop_suite]
  - [corridor_3, linen_3]
  - [corridor_3, fitness_room]
  - [corridor_3, room_305]
