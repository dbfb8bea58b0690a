name: bad_yaml
regions:
  - id: dock
    shape: {box: [[0, 0], [10, 10]]
  - id: yard
