# An office and industrial park: headquarters, plants, docks and services.
# Written for the kind-noun benchmark (benchmarks/kinds.py, data/referring/kinds*.jsonl): long proper
# names, no aliases, no types; people name the places by their kind.
name: northgate business park
description: 'An office and industrial park: headquarters, plants, docks and services.'
bounds:
- [0, 0]
- [36, 24]
start: hq
regions:
- id: hq
  name: Building A - Corporate Headquarters
  shape:
    box:
    - [0, 0]
    - [6, 6]
- id: plant_2
  name: Plant 2 - Injection Molding
  shape:
    box:
    - [6, 0]
    - [12, 6]
- id: assembly_3
  name: Assembly Line 3
  shape:
    box:
    - [12, 0]
    - [18, 6]
- id: dock_4
  name: Shipping & Receiving Dock 4
  shape:
    box:
    - [18, 0]
    - [24, 6]
- id: warehouse
  name: Finished Goods Warehouse
  shape:
    box:
    - [24, 0]
    - [30, 6]
- id: cafeteria
  name: Employee Cafeteria (Building C)
  shape:
    box:
    - [30, 0]
    - [36, 6]
- id: qc_lab
  name: Quality Control Lab
  shape:
    box:
    - [0, 6]
    - [6, 12]
- id: maintenance
  name: Maintenance Shop
  shape:
    box:
    - [6, 6]
    - [12, 12]
- id: gatehouse
  name: Security Gatehouse - North Entrance
  shape:
    box:
    - [12, 6]
    - [18, 12]
- id: visitor_lot
  name: Visitor Parking - Lot B
  shape:
    box:
    - [18, 6]
    - [24, 12]
- id: first_aid
  name: First Aid Station
  shape:
    box:
    - [24, 6]
    - [30, 12]
- id: fitness
  name: Fitness Center - Building D
  shape:
    box:
    - [30, 6]
    - [36, 12]
- id: conference
  name: Conference Center - Building B
  shape:
    box:
    - [0, 12]
    - [6, 18]
- id: data_center
  name: Data Center (Server Hall 1)
  shape:
    box:
    - [6, 12]
    - [12, 18]
- id: break_room
  name: Break Room - Plant 2
  shape:
    box:
    - [12, 12]
    - [18, 18]
- id: hazmat
  name: Hazmat Storage Shed
  shape:
    box:
    - [18, 12]
    - [24, 18]
- id: lockers
  name: Locker Rooms & Showers
  shape:
    box:
    - [24, 12]
    - [30, 18]
- id: credit_union
  name: Northgate Employees Credit Union
  shape:
    box:
    - [30, 12]
    - [36, 18]
- id: child_care
  name: Bright Horizons Childcare Center
  shape:
    box:
    - [0, 18]
    - [6, 24]
- id: fire
  name: Fire Station 9 (Northgate)
  shape:
    box:
    - [6, 18]
    - [12, 24]
