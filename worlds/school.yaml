# A school floor: three classrooms, two labs and two restrooms make "the classroom", "the lab" and "the
# restroom" ambiguous here (the lab is unique in office.yaml). The boiler room is forbidden.
name: school
description: A school floor along one corridor; three classrooms, chemistry and biology labs, a gym, a library and a cafeteria.
bounds: [[0, 0], [40, 20]]
start: main_entrance
regions:
  - id: corridor
    name: corridor
    aliases: [hallway, hall, main corridor]
    kind: free
    shape: {box: [[0, 8], [40, 12]]}
  - id: main_entrance
    name: main entrance
    aliases: [entrance, front door, school entrance]
    kind: free
    shape: {box: [[0, 12], [5, 20]]}
  - id: west_restroom
    name: west restroom
    aliases: [west toilets, restroom by the entrance, west bathroom]
    shape: {box: [[5, 12], [8, 20]]}
    attributes: {type: restroom, side: west}
  - id: classroom_1
    name: classroom 1
    aliases: [first classroom, room 1, yellow classroom]
    shape: {box: [[8, 12], [14, 20]]}
    attributes: {type: classroom, number: 1, color: yellow, size: small}
  - id: classroom_2
    name: classroom 2
    aliases: [second classroom, room 2, green classroom]
    shape: {box: [[14, 12], [20, 20]]}
    attributes: {type: classroom, number: 2, color: green, size: small}
  - id: classroom_3
    name: classroom 3
    aliases: [third classroom, room 3, blue classroom, big classroom]
    shape: {box: [[20, 12], [26, 20]]}
    attributes: {type: classroom, number: 3, color: blue, size: large}
  - id: library
    name: library
    aliases: [reading room, book room]
    shape: {box: [[26, 12], [33, 20]]}
    attributes: {type: library}
  - id: principal_office
    name: principal's office
    aliases: [head's office, office of the principal]
    shape: {box: [[33, 12], [40, 20]]}
    attributes: {type: office, owner: principal}
  - id: chemistry_lab
    name: chemistry lab
    aliases: [chem lab, chemistry laboratory]
    shape: {box: [[0, 0], [7, 8]]}
    attributes: {type: lab, subject: chemistry}
  - id: biology_lab
    name: biology lab
    aliases: [bio lab, biology laboratory]
    shape: {box: [[7, 0], [14, 8]]}
    attributes: {type: lab, subject: biology}
  - id: boiler_room
    name: boiler room
    aliases: [plant room, heating room]
    shape: {box: [[14, 0], [17, 8]]}
    attributes: {type: utility}
  - id: gym
    name: gym
    aliases: [gymnasium, sports hall]
    shape: {box: [[17, 0], [26, 8]]}
    attributes: {type: gym, size: large}
  - id: cafeteria
    name: cafeteria
    aliases: [canteen, lunch room, dining hall]
    shape: {box: [[26, 0], [32, 8]]}
    attributes: {type: cafeteria}
  - id: east_restroom
    name: east restroom
    aliases: [east toilets, restroom by the cafeteria, east bathroom]
    shape: {box: [[32, 0], [35, 8]]}
    attributes: {type: restroom, side: east}
  - id: staff_room
    name: staff room
    aliases: [teachers' lounge, staff lounge]
    shape: {box: [[35, 0], [40, 8]]}
    attributes: {type: staff room}
connections:
  - [corridor, main_entrance]
  - [corridor, west_restroom]
  - [corridor, classroom_1]
  - [corridor, classroom_2]
  - [corridor, classroom_3]
  - [corridor, library]
  - [corridor, principal_office]
  - [corridor, chemistry_lab]
  - [corridor, biology_lab]
  - [corridor, boiler_room]
  - [corridor, gym]
  - [corridor, cafeteria]
  - [corridor, east_restroom]
  - [corridor, staff_room]
  - [chemistry_lab, biology_lab]
  - [classroom_1, classroom_2]
  - [boiler_room, gym]
forbidden: [boiler_room]
