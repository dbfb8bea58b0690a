name: nonconvex
regions:
  - id: dock
    shape: {box: [[0, 0], [10, 10]]}
  - id: l_shaped_hall
    shape: {polygon: [[10, 0], [20, 10], [20, 0], [10, 10]]}
