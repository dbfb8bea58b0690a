# A distribution warehouse with long, punctuated names. Used by data/patterns_clauses*.jsonl (mission commands written for tests only, never learned).
name: northgate_warehouse
description: A distribution warehouse with docks, cages and offices under long names.
bounds:
- - 0
  - 0
- - 48
  - 8
start: floor
regions:
- id: floor
  name: warehouse floor
  kind: free
  shape:
    box:
    - - 0
      - 0
    - - 48
      - 4
- id: loading_dock_3_north_annex
  name: Loading Dock 3 - North Annex
  shape:
    box:
    - - 0
      - 4
    - - 4
      - 8
- id: cold_storage_room_b_dairy
  name: Cold Storage Room B (Dairy)
  shape:
    box:
    - - 4
      - 4
    - - 8
      - 8
- id: forklift_charging_bay
  name: Forklift Charging Bay
  shape:
    box:
    - - 8
      - 4
    - - 12
      - 8
- id: hazmat_cage_2
  name: 'Hazmat Cage #2'
  shape:
    box:
    - - 12
      - 4
    - - 16
      - 8
- id: shipping_receiving_office
  name: Shipping & Receiving Office
  shape:
    box:
    - - 16
      - 4
    - - 20
      - 8
- id: aisle_14_bulk_fasteners
  name: Aisle 14 - Bulk Fasteners
  shape:
    box:
    - - 20
      - 4
    - - 24
      - 8
- id: returns_processing_area
  name: Returns Processing Area
  shape:
    box:
    - - 24
      - 4
    - - 28
      - 8
- id: mezzanine_parts_crib
  name: Mezzanine Parts Crib
  shape:
    box:
    - - 28
      - 4
    - - 32
      - 8
- id: pallet_wrapping_station
  name: Pallet Wrapping Station
  shape:
    box:
    - - 32
      - 4
    - - 36
      - 8
- id: quality_control_lab
  name: Quality Control Lab
  shape:
    box:
    - - 36
      - 4
    - - 40
      - 8
- id: break_room_staff_only
  name: Break Room (Staff Only)
  shape:
    box:
    - - 40
      - 4
    - - 44
      - 8
- id: battery_swap_room
  name: Battery Swap Room
  shape:
    box:
    - - 44
      - 4
    - - 48
      - 8
connections:
- - floor
  - loading_dock_3_north_annex
- - floor
  - cold_storage_room_b_dairy
- - floor
  - forklift_charging_bay
- - floor
  - hazmat_cage_2
- - floor
  - shipping_receiving_office
- - floor
  - aisle_14_bulk_fasteners
- - floor
  - returns_processing_area
- - floor
  - mezzanine_parts_crib
- - floor
  - pallet_wrapping_station
- - floor
  - quality_control_lab
- - floor
  - break_room_staff_only
- - floor
  - battery_swap_room
