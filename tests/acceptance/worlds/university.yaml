# One floor of a university building: two lecture halls, two labs joined by an inner door, a cafeteria,
# two restrooms and a forbidden roof access.
name: university
description: University floor with lecture halls, a chemistry and a physics lab, a cafeteria and a roof access.
bounds: [[0, 0], [50, 26]]
start: elevator_lobby
regions:
  - id: corridor
    name: corridor
    aliases: [hallway, main corridor]
    kind: free
    shape: {box: [[0, 10], [50, 14]]}
  - id: lecture_hall_1
    name: lecture hall 1
    aliases: [big lecture hall, auditorium, lecture hall one]
    shape: {box: [[0, 14], [14, 26]]}
    attributes: {type: lecture hall, size: large}
  - id: lecture_hall_2
    name: lecture hall 2
    aliases: [small lecture hall, lecture hall two]
    shape: {box: [[14, 14], [22, 26]]}
    attributes: {type: lecture hall, size: small}
  - id: chemistry_lab
    name: chemistry lab
    aliases: [chem lab, wet lab]
    shape: {box: [[22, 14], [31, 26]]}
    attributes: {type: lab, color: white}
  - id: physics_lab
    name: physics lab
    aliases: [optics lab]
    shape: {box: [[31, 14], [40, 26]]}
    attributes: {type: lab, color: black}
  - id: cafeteria
    name: cafeteria
    aliases: [canteen, dining hall, food court]
    shape: {box: [[40, 14], [50, 26]]}
    attributes: {type: cafeteria}
  - id: restroom_west
    name: west restroom
    aliases: [west toilet]
    shape: {box: [[0, 0], [5, 10]]}
    attributes: {type: restroom}
  - id: elevator_lobby
    name: elevator lobby
    aliases: [lifts, elevators]
    shape: {box: [[5, 0], [14, 10]]}
    attributes: {type: lobby}
  - id: seminar_room
    name: seminar room
    aliases: [study room]
    shape: {box: [[14, 0], [24, 10]]}
    attributes: {type: seminar room}
  - id: kim_office
    name: Professor Kim's office
    aliases: [Kim's office, office of Professor Kim]
    shape: {box: [[24, 0], [32, 10]]}
    attributes: {type: office, owner: Kim}
  - id: roof_access
    name: roof access
    aliases: [roof stairs, roof door]
    shape: {box: [[32, 0], [38, 10]]}
    attributes: {type: stairs}
  - id: restroom_east
    name: east restroom
    aliases: [east toilet]
    shape: {box: [[38, 0], [44, 10]]}
    attributes: {type: restroom}
  - id: supply_closet
    name: supply closet
    aliases: [storage room]
    shape: {box: [[44, 0], [50, 10]]}
    attributes: {type: storage}
connections:
  - [corridor, lecture_hall_1]
  - [corridor, lecture_hall_2]
  - [corridor, chemistry_lab]
  - [corridor, physics_lab]
  - [corridor, cafeteria]
  - [corridor, restroom_west]
  - [corridor, elevator_lobby]
  - [corridor, seminar_room]
  - [corridor, kim_office]
  - [corridor, roof_access]
  - [corridor, restroom_east]
  - [corridor, supply_closet]
  - [chemistry_lab, physics_lab]
forbidden: [roof_access]
