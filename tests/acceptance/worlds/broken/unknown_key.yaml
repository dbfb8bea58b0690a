name: unknown_key
regions:
  - id: dock
    shape: {box: [[0, 0], [10, 10]]}
  - id: yard
    shape: {box: [[10, 0], [20, 10]]}
    colour: red
