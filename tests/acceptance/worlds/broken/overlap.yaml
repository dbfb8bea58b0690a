name: overlap
regions:
  - id: dock
    shape: {box: [[0, 0], [10, 10]]}
  - id: yard
    shape: {box: [[5, 5], [15, 15]]}
