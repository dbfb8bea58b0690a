name: bad_kind
regions:
  - id: dock
    shape: {box: [[0, 0], [10, 10]]}
  - id: yard
    kind: outdoor
    shape: {box: [[10, 0], [20, 10]]}
