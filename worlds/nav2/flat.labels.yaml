# Places on a small drawn flat (worlds/nav2/flat.yaml + flat.pgm, 16 x 10 m, 0.05 m cells): rooms labelled by a
# point grow up to their doors; the study is given as a polygon (L-shaped, split into convex parts).
name: flat
start: [1.0, 5.0]
places:
  - id: corridor
    name: corridor
    kind: free
    point: [7.0, 5.0]
  - id: living_room
    name: living room
    aliases: [lounge]
    point: [3.0, 2.0]
  - id: kitchen
    point: [8.5, 2.0]
    attributes: {floor: 0}
  - id: bathroom
    point: [13.5, 2.0]
  - id: bedroom
    point: [4.0, 8.0]
  - id: study
    name: study
    polygon: [[8.1, 6.0], [12.0, 6.0], [12.0, 8.0], [16.0, 8.0], [16.0, 10.0], [8.1, 10.0]]
  - id: storeroom
    point: [14.0, 7.0]
forbidden: [storeroom]
