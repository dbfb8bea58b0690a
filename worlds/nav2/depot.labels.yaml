# Places on Nav2's depot map (nav2_bringup/maps/depot.yaml, 30 x 15 m). Import with
#   clarinav world import ../shared/maps/depot.yaml --labels worlds/nav2/depot.labels.yaml \
#     --keepout ../shared/maps/depot_keepout.yaml --out depot.yaml
name: depot
description: An open depot hall with a loading bay, a packing area, shelf storage and a charging corner.
start: [5.0, 4.0]
places:
  - id: loading_bay
    name: loading bay
    aliases: [dock, loading dock]
    polygon: [[0.5, 8.0], [10.0, 8.0], [10.0, 14.8], [0.5, 14.8]]
  - id: packing_area
    name: packing area
    aliases: [packing station]
    polygon: [[0.5, 0.5], [10.0, 0.5], [10.0, 7.5], [0.5, 7.5]]
  - id: shelf_storage
    name: shelf storage
    aliases: [shelves, racks]
    polygon: [[17.0, 2.0], [28.0, 2.0], [28.0, 7.0], [17.0, 7.0]]
  - id: picking_aisles
    name: picking aisles
    aliases: [aisles]
    polygon: [[15.5, 7.5], [27.5, 7.5], [27.5, 14.8], [15.5, 14.8]]
  - id: charging_corner
    name: charging corner
    aliases: [charger, charging station]
    polygon: [[28.0, 0.3], [29.9, 0.3], [29.9, 2.5], [28.0, 2.5]]
forbidden: [shelf_storage]
