# Northgate Distribution Center: a warehouse and light-assembly floor of 15 mapped work areas with long industrial names along the central transfer lane.
# blind7 held-out world: long real-world-style names, no attributes, one free connecting region.
name: northgate_dc
description: "Northgate Distribution Center: a warehouse and light-assembly floor of 15 mapped work areas with long industrial names along the central transfer lane."
bounds: [[0, 0], [64, 20]]
start: transfer_lane
regions:
  - id: transfer_lane
    name: "Central Transfer Lane"
    kind: free
    shape: {box: [[0, 8], [64, 12]]}
  - id: dock_3
    name: "Loading Dock 3 (North Apron)"
    shape: {box: [[0, 12], [8, 20]]}
  - id: aisle_12b
    name: "Pallet Racking Aisle 12-B"
    shape: {box: [[8, 12], [16, 20]]}
  - id: forklift_bay_c
    name: "Forklift Charging Bay - Zone C"
    shape: {box: [[16, 12], [24, 20]]}
  - id: qc_lab
    name: "Quality Control Lab Rm. 104"
    shape: {box: [[24, 12], [32, 20]]}
  - id: shipping_office
    name: "Outbound Shipping Office & Dispatch"
    shape: {box: [[32, 12], [40, 20]]}
  - id: hazmat_cage
    name: "Hazmat Storage Cage #2 (Flammables)"
    shape: {box: [[40, 12], [48, 20]]}
  - id: cold_store
    name: "Cold Storage Room -18\u00b0C / Freezer 1"
    shape: {box: [[48, 12], [56, 20]]}
  - id: breakroom
    name: "Employee Break Room & Lockers"
    shape: {box: [[56, 12], [64, 20]]}
  - id: maintenance
    name: "Maintenance Workshop - Bldg. 2"
    shape: {box: [[0, 0], [8, 8]]}
  - id: packing_line
    name: "Packing Line 4 (Conveyor Section)"
    shape: {box: [[8, 0], [16, 8]]}
  - id: returns
    name: "Returns Processing & Inspection Area"
    shape: {box: [[16, 0], [24, 8]]}
  - id: mezzanine
    name: "Mezzanine Pick Module, Level 2"
    shape: {box: [[24, 0], [32, 8]]}
  - id: baler
    name: "Cardboard Baler & Recycling Station"
    shape: {box: [[32, 0], [40, 8]]}
  - id: gatehouse
    name: "Security Gatehouse @ Truck Entrance"
    shape: {box: [[40, 0], [48, 8]]}
  - id: weighbridge
    name: "Truck Scale / Weighbridge No. 1"
    shape: {box: [[48, 0], [56, 8]]}
connections:
  - [transfer_lane, dock_3]
  - [transfer_lane, aisle_12b]
  - [transfer_lane, forklift_bay_c]
  - [transfer_lane, qc_lab]
  - [transfer_lane, shipping_office]
  - [transfer_lane, hazmat_cage]
  - [transfer_lane, cold_store]
  - [transfer_lane, breakroom]
  - [transfer_lane, maintenance]
  - [transfer_lane, packing_line]
  - [transfer_lane, returns]
  - [transfer_lane, mezzanine]
  - [transfer_lane, baler]
  - [transfer_lane, gatehouse]
  - [transfer_lane, weighbridge]
