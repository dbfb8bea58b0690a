name: bad_id
regions:
  - id: dock
    shape: {box: [[0, 0], [10, 10]]}
  - id: Loading-Dock
    shape: {box: [[10, 0], [20, 10]]}
