# A hospital floor with 40 convex regions. Two wards (A in the west, B in the east) each have eight numbered
# patient rooms and a nurse station, which makes "room 3" or "the nurse station" ambiguous. The operating
# theatre is forbidden: it is the shortcut from radiology and the emergency department into the surgical
# block, and the only way into sterile supply, so "go to sterile supply" cannot be done. The MRI room is
# forbidden too (strong magnetic field) and separates the staff room from the laboratory's east side.
name: hospital
description: A hospital floor with two wards of numbered patient rooms, a pharmacy, a surgical block with a forbidden operating theatre, radiology and a laboratory.
bounds: [[0, 0], [60, 40]]
start: main_entrance
regions:
  # --- main corridor, split into three convex pieces -------------------------------------------------
  - id: corridor_west
    name: west corridor
    aliases: [west hallway, main corridor west]
    kind: free
    shape: {box: [[0, 18], [20, 22]]}
  - id: corridor_central
    name: central corridor
    aliases: [central hallway, main corridor]
    kind: free
    shape: {box: [[20, 18], [40, 22]]}
  - id: corridor_east
    name: east corridor
    aliases: [east hallway, main corridor east]
    kind: free
    shape: {box: [[40, 18], [60, 22]]}
  # --- south-west: entrance, lobby, cafeteria, pharmacy -------------------------------------------------
  - id: main_entrance
    name: main entrance
    aliases: [entrance, front door, entry]
    kind: free
    shape: {box: [[0, 0], [10, 6]]}
  - id: lobby
    name: lobby
    aliases: [reception, waiting area, front desk]
    kind: free
    shape: {box: [[0, 6], [10, 18]]}
    attributes: {type: lobby}
  - id: cafeteria
    name: cafeteria
    aliases: [canteen, cafe, dining hall]
    shape: {box: [[10, 0], [18, 10]]}
    attributes: {type: cafeteria}
  - id: pharmacy
    name: pharmacy
    aliases: [dispensary, drug store, medication room]
    shape: {box: [[10, 10], [18, 18]]}
    attributes: {type: pharmacy}
  # --- emergency and radiology ----------------------------------------------------------------------------
  - id: emergency
    name: emergency department
    aliases: [emergency room, ER, A&E, casualty]
    shape: {box: [[18, 0], [26, 8]]}
    attributes: {type: emergency}
  - id: radiology
    name: radiology
    aliases: [x-ray room, imaging, x-ray]
    shape: {box: [[18, 8], [26, 18]]}
    attributes: {type: imaging}
  # --- surgical block -----------------------------------------------------------------------------------
  - id: surgical_hall
    name: surgical hall
    aliases: [surgery corridor, theatre corridor]
    kind: free
    shape: {box: [[26, 14], [46, 18]]}
  - id: operating_theatre
    name: operating theatre
    aliases: [operating room, OR, surgery, theatre]
    shape: {box: [[26, 6], [36, 14]]}
    attributes: {type: operating room, sterile: true}
  - id: pre_op
    name: pre-op room
    aliases: [pre-operative room, preparation room, prep room]
    shape: {box: [[36, 6], [41, 14]]}
    attributes: {type: surgical}
  - id: recovery
    name: recovery room
    aliases: [recovery, post-op room, recovery ward]
    shape: {box: [[41, 6], [46, 14]]}
    attributes: {type: surgical}
  - id: sterile_supply
    name: sterile supply
    aliases: [sterile store, instrument store, supply room]
    shape: {box: [[26, 0], [36, 6]]}
    attributes: {type: storage, sterile: true}
  - id: scrub_room
    name: scrub room
    aliases: [scrub area, washing room]
    shape: {box: [[36, 0], [46, 6]]}
    attributes: {type: surgical}
  # --- south-east: laboratory, staff room, MRI ----------------------------------------------------------
  - id: laboratory
    name: laboratory
    aliases: [lab, pathology lab, blood lab]
    shape: {box: [[46, 10], [60, 18]]}
    attributes: {type: lab}
  - id: staff_room
    name: staff room
    aliases: [staff lounge, break room]
    shape: {box: [[46, 0], [53, 10]]}
    attributes: {type: staff}
  - id: mri_room
    name: MRI room
    aliases: [MRI, scanner room, magnet room]
    shape: {box: [[53, 0], [60, 10]]}
    attributes: {type: imaging, magnetic: true}
  # --- centre north: elevators and chapel ----------------------------------------------------------------
  - id: elevator_lobby
    name: elevator lobby
    aliases: [lifts, elevators, lift lobby]
    kind: free
    shape: {box: [[28, 22], [32, 32]]}
  - id: chapel
    name: chapel
    aliases: [prayer room, quiet room]
    shape: {box: [[28, 32], [32, 40]]}
    attributes: {type: chapel}
  # --- ward A (west) --------------------------------------------------------------------------------------
  - id: ward_a_hall
    name: ward A hallway
    aliases: [ward A corridor, west ward hallway]
    kind: free
    shape: {box: [[0, 29], [28, 32]]}
    attributes: {ward: A}
  - id: ward_a_nurse_station
    name: ward A nurse station
    aliases: [nurse station A, nurses' station A, nurse station]
    shape: {box: [[12, 22], [16, 29]]}
    attributes: {ward: A, type: nurse station}
  - id: ward_a_room_1
    name: ward A room 1
    aliases: [room A1, A1, room 1]
    shape: {box: [[0, 22], [7, 29]]}
    attributes: {ward: A, number: 1, type: patient room, beds: 2}
  - id: ward_a_room_2
    name: ward A room 2
    aliases: [room A2, A2, room 2]
    shape: {box: [[7, 22], [12, 29]]}
    attributes: {ward: A, number: 2, type: patient room, beds: 1}
  - id: ward_a_room_3
    name: ward A room 3
    aliases: [room A3, A3, room 3]
    shape: {box: [[16, 22], [22, 29]]}
    attributes: {ward: A, number: 3, type: patient room, beds: 1}
  - id: ward_a_room_4
    name: ward A room 4
    aliases: [room A4, A4, room 4]
    shape: {box: [[22, 22], [28, 29]]}
    attributes: {ward: A, number: 4, type: patient room, beds: 2}
  - id: ward_a_room_5
    name: ward A room 5
    aliases: [room A5, A5, room 5]
    shape: {box: [[0, 32], [7, 40]]}
    attributes: {ward: A, number: 5, type: patient room, beds: 2}
  - id: ward_a_room_6
    name: ward A room 6
    aliases: [room A6, A6, room 6]
    shape: {box: [[7, 32], [14, 40]]}
    attributes: {ward: A, number: 6, type: patient room, beds: 2}
  - id: ward_a_room_7
    name: ward A room 7
    aliases: [room A7, A7, room 7]
    shape: {box: [[14, 32], [21, 40]]}
    attributes: {ward: A, number: 7, type: patient room, beds: 1}
  - id: ward_a_room_8
    name: ward A room 8
    aliases: [room A8, A8, room 8]
    shape: {box: [[21, 32], [28, 40]]}
    attributes: {ward: A, number: 8, type: patient room, beds: 4}
  # --- ward B (east) --------------------------------------------------------------------------------------
  - id: ward_b_hall
    name: ward B hallway
    aliases: [ward B corridor, east ward hallway]
    kind: free
    shape: {box: [[32, 29], [60, 32]]}
    attributes: {ward: B}
  - id: ward_b_nurse_station
    name: ward B nurse station
    aliases: [nurse station B, nurses' station B, nurse station]
    shape: {box: [[44, 22], [48, 29]]}
    attributes: {ward: B, type: nurse station}
  - id: ward_b_room_1
    name: ward B room 1
    aliases: [room B1, B1, room 1]
    shape: {box: [[32, 22], [39, 29]]}
    attributes: {ward: B, number: 1, type: patient room, beds: 2}
  - id: ward_b_room_2
    name: ward B room 2
    aliases: [room B2, B2, room 2]
    shape: {box: [[39, 22], [44, 29]]}
    attributes: {ward: B, number: 2, type: patient room, beds: 1}
  - id: ward_b_room_3
    name: ward B room 3
    aliases: [room B3, B3, room 3]
    shape: {box: [[48, 22], [54, 29]]}
    attributes: {ward: B, number: 3, type: patient room, beds: 1}
  - id: ward_b_room_4
    name: ward B room 4
    aliases: [room B4, B4, room 4]
    shape: {box: [[54, 22], [60, 29]]}
    attributes: {ward: B, number: 4, type: patient room, beds: 2}
  - id: ward_b_room_5
    name: ward B room 5
    aliases: [room B5, B5, room 5]
    shape: {box: [[32, 32], [39, 40]]}
    attributes: {ward: B, number: 5, type: patient room, beds: 2}
  - id: ward_b_room_6
    name: ward B room 6
    aliases: [room B6, B6, room 6]
    shape: {box: [[39, 32], [46, 40]]}
    attributes: {ward: B, number: 6, type: patient room, beds: 1}
  - id: ward_b_room_7
    name: ward B room 7
    aliases: [room B7, B7, room 7]
    shape: {box: [[46, 32], [53, 40]]}
    attributes: {ward: B, number: 7, type: patient room, beds: 2}
  - id: ward_b_room_8
    name: ward B room 8
    aliases: [room B8, B8, room 8]
    shape: {box: [[53, 32], [60, 40]]}
    attributes: {ward: B, number: 8, type: patient room, beds: 4, isolation: true}
connections:
  - [main_entrance, lobby]
  - [main_entrance, cafeteria]
  - [lobby, cafeteria]
  - [lobby, corridor_west]
  - [pharmacy, corridor_west]
  - [cafeteria, emergency]
  - [emergency, radiology]
  - [radiology, corridor_central]
  - [radiology, operating_theatre]
  - [emergency, operating_theatre]
  - [corridor_west, corridor_central]
  - [corridor_central, corridor_east]
  - [corridor_central, surgical_hall]
  - [surgical_hall, operating_theatre]
  - [surgical_hall, pre_op]
  - [surgical_hall, recovery]
  - [operating_theatre, pre_op]
  - [operating_theatre, sterile_supply]
  - [pre_op, recovery]
  - [pre_op, scrub_room]
  - [corridor_east, laboratory]
  - [laboratory, staff_room]
  - [laboratory, mri_room]
  - [staff_room, mri_room]
  - [corridor_central, elevator_lobby]
  - [elevator_lobby, chapel]
  - [elevator_lobby, ward_a_hall]
  - [elevator_lobby, ward_b_hall]
  - [corridor_west, ward_a_nurse_station]
  - [ward_a_nurse_station, ward_a_hall]
  - [ward_a_hall, ward_a_room_1]
  - [ward_a_hall, ward_a_room_2]
  - [ward_a_hall, ward_a_room_3]
  - [ward_a_hall, ward_a_room_4]
  - [ward_a_hall, ward_a_room_5]
  - [ward_a_hall, ward_a_room_6]
  - [ward_a_hall, ward_a_room_7]
  - [ward_a_hall, ward_a_room_8]
  - [corridor_east, ward_b_nurse_station]
  - [ward_b_nurse_station, ward_b_hall]
  - [ward_b_hall, ward_b_room_1]
  - [ward_b_hall, ward_b_room_2]
  - [ward_b_hall, ward_b_room_3]
  - [ward_b_hall, ward_b_room_4]
  - [ward_b_hall, ward_b_room_5]
  - [ward_b_hall, ward_b_room_6]
  - [ward_b_hall, ward_b_room_7]
  - [ward_b_hall, ward_b_room_8]
forbidden: [operating_theatre, mri_room]
