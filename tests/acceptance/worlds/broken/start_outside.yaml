name: start_outside
start: [100, 100]
regions:
  - id: dock
    shape: {box: [[0, 0], [10, 10]]}
  - id: yard
    shape: {box: [[10, 0], [20, 10]]}
