name: degenerate
regions:
  - id: dock
    shape: {box: [[0, 0], [10, 10]]}
  - id: sliver
    shape: {polygon: [[10, 0], [20, 0], [30, 0]]}
