# A two-floor school wing written for the session-10 referring records of issue 14 (data/referring/house_dorm_wing.jsonl):
# classrooms told apart by teacher (owner, said with a title), colour, size and floor (A101/A102 both yellow, A201/A202
# both light green), names that do not say the type (Commons is the cafeteria, Media Center the library, Health Office the
# infirmary), two science labs, two offices with owners, two blue restrooms sharing a name (Restrooms 1, Restrooms 2), two
# purple rooms upstairs and a lilac guidance office.
name: ashford wing
description: The east wing of a school on two floors, with a front lobby, a stairwell and an upper hallway.
bounds: [[0, 0], [40, 20]]
start: lobby
regions:
  - id: lobby
    name: front lobby
    kind: free
    attributes: {floor: 1}
    shape: {box: [[0, 0], [40, 2]]}
  - id: stairwell
    name: stairwell
    kind: free
    shape: {box: [[0, 2], [4, 18]]}
  - id: upper_hall
    name: upper hallway
    kind: free
    attributes: {floor: 2}
    shape: {box: [[0, 18], [40, 20]]}
  - id: a101
    name: A101
    attributes: {type: classroom, floor: 1, color: yellow, size: large, owner: Kim}
    shape: {box: [[4, 2], [8, 9]]}
  - id: a102
    name: A102
    attributes: {type: classroom, floor: 1, color: yellow, size: small, owner: Bello}
    shape: {box: [[8, 2], [12, 9]]}
  - id: chem_lab
    name: Chemistry Lab
    attributes: {type: science lab, floor: 1, color: white, size: large}
    shape: {box: [[12, 2], [16, 9]]}
  - id: health_office
    name: Health Office
    attributes: {type: infirmary, floor: 1, color: pink, size: small}
    shape: {box: [[16, 2], [20, 9]]}
  - id: main_office
    name: Main Office
    attributes: {type: office, floor: 1, color: grey, size: medium, owner: Hart}
    shape: {box: [[20, 2], [24, 9]]}
  - id: restrooms_1
    name: Restrooms 1
    attributes: {type: restroom, floor: 1, color: blue, size: small}
    shape: {box: [[24, 2], [28, 9]]}
  - id: gym
    name: Gymnasium
    attributes: {type: gym, floor: 1, color: red, size: large}
    shape: {box: [[28, 2], [32, 9]]}
  - id: commons
    name: Commons
    attributes: {type: cafeteria, floor: 1, color: green, size: large}
    shape: {box: [[32, 2], [36, 9]]}
  - id: a201
    name: A201
    attributes: {type: classroom, floor: 2, color: light green, size: small, owner: Novak}
    shape: {box: [[4, 11], [8, 18]]}
  - id: a202
    name: A202
    attributes: {type: classroom, floor: 2, color: light green, size: large, owner: Reyes}
    shape: {box: [[8, 11], [12, 18]]}
  - id: a203
    name: A203
    attributes: {type: classroom, floor: 2, color: crimson, size: medium, owner: Osei}
    shape: {box: [[12, 11], [16, 18]]}
  - id: bio_lab
    name: Biology Lab
    attributes: {type: science lab, floor: 2, color: teal, size: large}
    shape: {box: [[16, 11], [20, 18]]}
  - id: art_room
    name: Art Room
    attributes: {type: art room, floor: 2, color: purple, size: medium}
    shape: {box: [[20, 11], [24, 18]]}
  - id: music_room
    name: Music Room
    attributes: {type: music room, floor: 2, color: purple, size: medium}
    shape: {box: [[24, 11], [28, 18]]}
  - id: media_center
    name: Media Center
    attributes: {type: library, floor: 2, color: cream, size: large}
    shape: {box: [[28, 11], [32, 18]]}
  - id: restrooms_2
    name: Restrooms 2
    attributes: {type: restroom, floor: 2, color: blue, size: small}
    shape: {box: [[32, 11], [36, 18]]}
  - id: guidance
    name: Guidance Office
    attributes: {type: office, floor: 2, color: lilac, size: small, owner: Lopez}
    shape: {box: [[36, 11], [40, 18]]}
