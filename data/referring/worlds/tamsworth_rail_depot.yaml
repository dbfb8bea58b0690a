# A train maintenance depot: wash plant, lathe and pits on numbered roads, charging bays, stores, a QC lab, control and staff rooms.
# Written with short_names_sites_check.jsonl, before it was first scored: long proper names, no aliases.
name: tamsworth rail depot
description: "A train maintenance depot: wash plant, lathe and pits on numbered roads, charging bays, stores, a QC lab, control and staff rooms."
bounds: [[0, 0], [24, 24]]
start: gatehouse
regions:
  - id: wash_plant
    name: "Carriage Wash Plant - Road 3"
    shape: {box: [[0, 0], [6, 6]]}
  - id: wheel_lathe
    name: "Wheel Lathe Shed (Underfloor)"
    shape: {box: [[6, 0], [12, 6]]}
  - id: bogie_pit
    name: "Bogie Drop Pit - Road 5"
    shape: {box: [[12, 0], [18, 6]]}
  - id: signing_on
    name: "Train Crew Signing-On Point"
    shape: {box: [[18, 0], [24, 6]]}
  - id: control_tower
    name: "Depot Control Tower & Shunting Office"
    shape: {box: [[0, 6], [6, 12]]}
  - id: stores
    name: "Stores & Spares Warehouse"
    shape: {box: [[6, 6], [12, 12]]}
  - id: charging_1
    name: "Battery Charging Bay 1"
    shape: {box: [[12, 6], [18, 12]]}
  - id: charging_2
    name: "Battery Charging Bay 2"
    shape: {box: [[18, 6], [24, 12]]}
  - id: fuel_point
    name: "Fuelling Point - Road 8"
    shape: {box: [[0, 12], [6, 18]]}
  - id: sand_gantry
    name: "Sand Replenishment Gantry"
    shape: {box: [[6, 12], [12, 18]]}
  - id: heavy_shed
    name: "Heavy Maintenance Shed (Roads 10-12)"
    shape: {box: [[12, 12], [18, 18]]}
  - id: qc_lab
    name: "Quality Control Lab & Test Rig"
    shape: {box: [[18, 12], [24, 18]]}
  - id: mess_room
    name: "Staff Mess Room & Lockers"
    shape: {box: [[0, 18], [6, 24]]}
  - id: gatehouse
    name: "Security Gatehouse (Depot Entrance)"
    shape: {box: [[6, 18], [12, 24]]}
  - id: dispatch
    name: "Fleet Dispatch Office"
    shape: {box: [[12, 18], [18, 24]]}
  - id: scrap_compound
    name: "Scrap & Recycling Compound"
    shape: {box: [[18, 18], [24, 24]]}
