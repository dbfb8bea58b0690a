# Places on Nav2's warehouse map (nav2_bringup/maps/warehouse.yaml, 30 x 50 m). Import with
#   clarinav world import ../shared/maps/warehouse.yaml --labels worlds/nav2/warehouse.labels.yaml \
#     --keepout ../shared/maps/warehouse_keepout.yaml --out warehouse.yaml
name: warehouse
description: A warehouse with shelf rows and aisles, a shipping area at the top and an office between the racks.
start: [0.0, -10.0]
places:
  - id: shipping_area
    name: shipping area
    aliases: [shipping, dispatch]
    point: [-12.0, 20.0]
  - id: office
    name: office
    polygon: [[-9.5, 10.5], [12.0, 10.5], [12.0, 13.0], [-9.5, 13.0]]
  - id: aisle_1
    name: aisle 1
    aliases: [first aisle, west aisle]
    point: [-5.0, -15.0]
  - id: aisle_2
    name: aisle 2
    aliases: [second aisle, middle aisle]
    point: [4.0, -15.0]
  - id: charging_area
    name: charging area
    aliases: [chargers, charging station]
    point: [12.0, -20.0]
forbidden: [office]
