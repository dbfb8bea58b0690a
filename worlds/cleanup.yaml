# The CleanUp world of Gopalan et al. (RSS 2018) as a map, so the public CleanUp commands ground like any
# other instruction. The dataset's six atoms are the six regions: B blue_room, C green_room, R red_room,
# Y yellow_room, X chair_alcove_east (the blue room once the chair has been pushed into it), Z chair_alcove_north
# (likewise for the green room). The chair rooms are modelled as alcoves, named without colour words so
# that "blue" alone means the blue room; "push the chair into the blue room" reaches them through the
# attribute `with: chair` and their one door, which opens into their room (see docs/translation.md). The aliases cover
# the colour words the crowd workers used (pink for red, purple and violet for blue) and the
# sizes and shapes they gave rooms ("the large blue room", "the green square"): CleanUp generates many
# layouts, so size is a way of speaking there, not a property of one room.
name: cleanup
description: CleanUp World - red, yellow, blue and green rooms; the chair can be pushed into the blue or green room.
bounds: [[0, 0], [12, 9]]
start: red_room
regions:
  - id: red_room
    name: red room
    aliases: [red, pink, pink room, red area, red box, red square, red rectangle, red region, red space, large red room, small red room, big red room, pink area, pink box, pink square, pink rectangle, pink region, pink space, large pink room, small pink room, big pink room]
    shape: {box: [[0, 0], [4, 4]]}
    attributes: {color: red}
  - id: yellow_room
    name: yellow room
    aliases: [yellow, yellow area, yellow box, yellow square, yellow rectangle, yellow region, yellow space, large yellow room, small yellow room, big yellow room]
    shape: {box: [[4, 0], [8, 4]]}
    attributes: {color: yellow}
  - id: blue_room
    name: blue room
    aliases: [blue, purple, violet, purple room, violet room, blue area, blue box, blue square, blue rectangle, blue region, blue space, large blue room, small blue room, big blue room, purple area, purple box, purple square, purple rectangle, purple region, purple space, large purple room, small purple room, big purple room]
    shape: {box: [[8, 0], [11, 4]]}
    attributes: {color: blue}
  - id: chair_alcove_east
    name: east chair alcove
    shape: {box: [[11, 0], [12, 4]]}
    attributes: {with: chair}
  - id: green_room
    name: green room
    aliases: [green, green area, green box, green square, green rectangle, green region, green space, large green room, small green room, big green room]
    shape: {box: [[0, 4], [7, 8]]}
    attributes: {color: green}
  - id: chair_alcove_north
    name: north chair alcove
    shape: {box: [[0, 8], [7, 9]]}
    attributes: {with: chair}
