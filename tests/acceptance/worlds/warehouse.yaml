# A distribution warehouse: a long main aisle, three colour-coded storage aisles, two loading docks,
# a forbidden cold store, and a blast freezer that can only be reached through the cold store.
name: warehouse
description: Warehouse with a main aisle, storage aisles 1-3, loading docks A and B and a forbidden cold store.
bounds: [[0, 0], [60, 30]]
start: charging_bay
regions:
  - id: main_aisle
    name: main aisle
    aliases: [central aisle, main walkway]
    kind: free
    shape: {box: [[0, 10], [60, 14]]}
  - id: loading_dock_a
    name: loading dock A
    aliases: [dock A, north dock]
    shape: {box: [[0, 14], [15, 30]]}
    attributes: {type: loading dock, size: large, color: green}
  - id: aisle_1
    name: aisle 1
    aliases: [first aisle, aisle one]
    shape: {box: [[15, 14], [25, 30]]}
    attributes: {type: aisle, color: red}
  - id: aisle_2
    name: aisle 2
    aliases: [second aisle, aisle two]
    shape: {box: [[25, 14], [35, 30]]}
    attributes: {type: aisle, color: yellow}
  - id: aisle_3
    name: aisle 3
    aliases: [third aisle, aisle three]
    shape: {box: [[35, 14], [45, 30]]}
    attributes: {type: aisle, color: blue}
  - id: cold_store
    name: cold store
    aliases: [cold room, chiller]
    shape: {box: [[45, 14], [60, 24]]}
    attributes: {type: storage, temperature: cold}
  - id: blast_freezer
    name: blast freezer
    aliases: [deep freezer]
    shape: {box: [[45, 24], [60, 30]]}
    attributes: {type: storage, temperature: frozen}
  - id: loading_dock_b
    name: loading dock B
    aliases: [dock B, south dock]
    shape: {box: [[0, 0], [15, 10]]}
    attributes: {type: loading dock, size: small, color: orange}
  - id: packing_station
    name: packing station
    aliases: [packing area, packing bench]
    shape: {box: [[15, 0], [28, 10]]}
    attributes: {type: workstation}
  - id: charging_bay
    name: charging bay
    aliases: [charger, battery room]
    shape: {box: [[28, 0], [36, 10]]}
    attributes: {type: charging}
  - id: break_room
    name: break room
    aliases: [staff room, canteen]
    shape: {box: [[36, 0], [46, 10]]}
    attributes: {type: break room}
  - id: manager_office
    name: Maria's office
    aliases: [shift manager's office, office of Maria]
    shape: {box: [[46, 0], [60, 10]]}
    attributes: {type: office, owner: Maria}
connections:
  - [main_aisle, loading_dock_a]
  - [main_aisle, aisle_1]
  - [main_aisle, aisle_2]
  - [main_aisle, aisle_3]
  - [main_aisle, cold_store]
  - [main_aisle, loading_dock_b]
  - [main_aisle, packing_station]
  - [main_aisle, charging_bay]
  - [main_aisle, break_room]
  - [main_aisle, manager_office]
  - [aisle_3, cold_store]
  - [cold_store, blast_freezer]
forbidden: [cold_store]
