# The drone world of Oh et al. (RSS 2019) as a map, so the public Drone commands ground like any other
# instruction. Its twelve atoms are twelve regions: six coloured rooms, three floors and three landmarks
# (the dataset's abstraction treats a floor as a place the drone can be in, exclusive of the rooms).
# The augmented set writes "onest", "twond" and "threerd" for first, second and third; they are aliases here.
name: drone
description: Six coloured rooms, three floors and three landmarks of the drone planning domain.
bounds: [[0, 0], [16, 12]]
start: first_floor
regions:
  - id: first_floor
    name: first floor
    aliases: [1st floor, onest floor, floor one, floor 1, ground floor, bottom floor, floor number one]
    shape: {box: [[0, 0], [4, 4]]}
    attributes: {type: floor, level: 1}
  - id: second_floor
    name: second floor
    aliases: [2nd floor, twond floor, floor two, floor 2, middle floor, floor number two]
    shape: {box: [[0, 4], [4, 8]]}
    attributes: {type: floor, level: 2}
  - id: third_floor
    name: third floor
    aliases: [3rd floor, threerd floor, floor three, floor 3, top floor, floor number three]
    shape: {box: [[0, 8], [4, 12]]}
    attributes: {type: floor, level: 3}
  - id: landmark_1
    name: landmark one
    aliases: [landmark 1, first landmark, landmark number one]
    shape: {box: [[4, 0], [8, 4]]}
    attributes: {type: landmark}
  - id: landmark_2
    name: landmark two
    aliases: [landmark 2, second landmark, landmark number two]
    shape: {box: [[4, 4], [8, 8]]}
    attributes: {type: landmark}
  - id: landmark_3
    name: landmark three
    aliases: [landmark 3, third landmark, landmark number three]
    shape: {box: [[4, 8], [8, 12]]}
    attributes: {type: landmark}
  - id: red_room
    name: red room
    aliases: [red area]
    shape: {box: [[8, 0], [12, 4]]}
    attributes: {color: red}
  - id: green_room
    name: green room
    aliases: [green area]
    shape: {box: [[8, 4], [12, 8]]}
    attributes: {color: green}
  - id: blue_room
    name: blue room
    aliases: [blue area]
    shape: {box: [[8, 8], [12, 12]]}
    attributes: {color: blue}
  - id: yellow_room
    name: yellow room
    aliases: [yellow area]
    shape: {box: [[12, 0], [16, 4]]}
    attributes: {color: yellow}
  - id: orange_room
    name: orange room
    aliases: [orange area]
    shape: {box: [[12, 4], [16, 8]]}
    attributes: {color: orange}
  - id: purple_room
    name: purple room
    aliases: [purple area]
    shape: {box: [[12, 8], [16, 12]]}
    attributes: {color: purple}
