name: far_connection
regions:
  - id: dock
    shape: {box: [[0, 0], [10, 10]]}
  - id: yard
    shape: {box: [[10, 0], [20, 10]]}
  - id: shed
    shape: {box: [[30, 0], [40, 10]]}
connections:
  - [dock, yard]
  - [dock, shed]
