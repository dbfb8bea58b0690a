# Places on the TurtleBot3 sandbox (nav2_bringup/maps/tb3_sandbox.yaml): a hexagonal arena with nine pillars.
#   clarinav world import ../shared/maps/tb3_sandbox.yaml --labels worlds/nav2/tb3_sandbox.labels.yaml \
#     --out tb3_sandbox.yaml --robot-radius 0.1
name: tb3_sandbox
description: The TurtleBot3 hexagonal arena, nine pillars in a grid in its middle.
start: west_end
robot_radius: 0.1
places:
  - id: west_end
    name: west end
    aliases: [left end]
    polygon: [[-3.0, -1.5], [-1.5, -1.5], [-1.5, 1.5], [-3.0, 1.5]]
  - id: east_end
    name: east end
    aliases: [right end]
    polygon: [[1.5, -1.5], [3.0, -1.5], [3.0, 1.5], [1.5, 1.5]]
  - id: north_side
    name: north side
    polygon: [[-1.5, 1.5], [1.5, 1.5], [1.5, 2.7], [-1.5, 2.7]]
  - id: south_side
    name: south side
    polygon: [[-1.5, -2.7], [1.5, -2.7], [1.5, -1.5], [-1.5, -1.5]]
  - id: pillar_field
    name: pillar field
    aliases: [middle, centre]
    point: [0.5, 0.5]
