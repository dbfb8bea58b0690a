# A two-floor public library written for the session-11 referring records of issue 14
# (data/referring/library_daycare.jsonl): two restrooms and two offices told apart by floor, two study rooms by colour
# (navy, sky blue) and size, a reading room and a reading corner, a "film and music room" whose name holds "and",
# a community room and a story-time room, Mr. Chen's office downstairs and Ms. Alvarez's upstairs.
name: maplewood library
description: A public library on two floors; a lobby and a main hallway downstairs, an upper hallway upstairs, joined by stairs.
bounds: [[0, 0], [44, 20]]
start: lobby
regions:
  - id: lobby
    name: lobby
    kind: free
    attributes: {floor: 1}
    shape: {box: [[0, 0], [4, 2]]}
  - id: main_hallway
    name: main hallway
    kind: free
    attributes: {floor: 1}
    shape: {box: [[4, 0], [44, 2]]}
  - id: stairs
    name: stairs
    kind: free
    shape: {box: [[0, 2], [4, 18]]}
  - id: upper_hallway
    name: upper hallway
    kind: free
    attributes: {floor: 2}
    shape: {box: [[0, 18], [44, 20]]}
  - id: circulation_desk
    name: circulation desk
    attributes: {type: service desk, floor: 1, color: tan, size: medium}
    shape: {box: [[4, 2], [8, 9]]}
  - id: childrens_library
    name: children's library
    attributes: {type: reading room, floor: 1, color: yellow, size: large}
    shape: {box: [[8, 2], [12, 9]]}
  - id: story_room
    name: story time room
    attributes: {type: activity room, floor: 1, color: orange, size: medium}
    shape: {box: [[12, 2], [16, 9]]}
  - id: computer_lab
    name: computer lab
    attributes: {type: computer lab, floor: 1, color: grey, size: medium}
    shape: {box: [[16, 2], [20, 9]]}
  - id: periodicals
    name: periodicals room
    attributes: {type: reading room, floor: 1, color: purple, size: medium}
    shape: {box: [[20, 2], [24, 9]]}
  - id: community_room
    name: community room
    attributes: {type: meeting room, floor: 1, color: red, size: large}
    shape: {box: [[24, 2], [28, 9]]}
  - id: restroom_1
    name: restroom
    attributes: {type: restroom, floor: 1, color: white, size: small}
    shape: {box: [[28, 2], [32, 9]]}
  - id: staff_lounge
    name: staff lounge
    attributes: {type: break room, floor: 1, color: beige, size: small}
    shape: {box: [[32, 2], [36, 9]]}
  - id: chen_office
    name: Mr. Chen's office
    attributes: {type: office, floor: 1, color: olive, size: small, owner: Chen}
    shape: {box: [[36, 2], [40, 9]]}
  - id: reading_room
    name: reading room
    attributes: {type: reading room, floor: 2, color: forest green, size: large}
    shape: {box: [[4, 11], [8, 18]]}
  - id: reading_corner
    name: reading corner
    attributes: {type: reading area, floor: 2, color: pink, size: small}
    shape: {box: [[8, 11], [12, 18]]}
  - id: study_a
    name: Study Room A
    attributes: {type: study room, floor: 2, color: navy, size: small}
    shape: {box: [[12, 11], [16, 18]]}
  - id: study_b
    name: Study Room B
    attributes: {type: study room, floor: 2, color: sky blue, size: large}
    shape: {box: [[16, 11], [20, 18]]}
  - id: local_history
    name: local history room
    attributes: {type: archive, floor: 2, color: brown, size: medium}
    shape: {box: [[20, 11], [24, 18]]}
  - id: film_music
    name: film and music room
    attributes: {type: media room, floor: 2, color: teal, size: medium}
    shape: {box: [[24, 11], [28, 18]]}
  - id: restroom_2
    name: restroom
    attributes: {type: restroom, floor: 2, color: lavender, size: small}
    shape: {box: [[28, 11], [32, 18]]}
  - id: director_office
    name: director's office
    attributes: {type: office, floor: 2, color: maroon, size: medium, owner: Alvarez}
    shape: {box: [[32, 11], [36, 18]]}
  - id: makerspace
    name: makerspace
    attributes: {type: workshop, floor: 2, color: lime, size: medium}
    shape: {box: [[36, 11], [40, 18]]}
