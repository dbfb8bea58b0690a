# A regional hospital's ground floor and wings, names as its signs give them.
# Written for the kind-noun benchmark (benchmarks/kinds.py, data/referring/kinds*.jsonl): long proper
# names, no aliases, no types; people name the places by their kind.
name: st agnes medical center
description: A regional hospital's ground floor and wings, names as its signs give them.
bounds:
- [0, 0]
- [36, 24]
start: er
regions:
- id: er
  name: Emergency Department - Ambulance Entrance
  shape:
    box:
    - [0, 0]
    - [6, 6]
- id: lobby
  name: Main Lobby & Patient Registration
  shape:
    box:
    - [6, 0]
    - [12, 6]
- id: cafeteria
  name: Garden Court Cafeteria
  shape:
    box:
    - [12, 0]
    - [18, 6]
- id: gift_shop
  name: Auxiliary Gift Shop
  shape:
    box:
    - [18, 0]
    - [24, 6]
- id: pharmacy
  name: Outpatient Pharmacy (Walgreens)
  shape:
    box:
    - [24, 0]
    - [30, 6]
- id: radiology
  name: Radiology & Imaging - MRI Suite
  shape:
    box:
    - [30, 0]
    - [36, 6]
- id: lab
  name: Outpatient Lab Draw Station
  shape:
    box:
    - [0, 6]
    - [6, 12]
- id: maternity
  name: Women's & Infants' Pavilion - Labor & Delivery
  shape:
    box:
    - [6, 6]
    - [12, 12]
- id: sicu
  name: Surgical Intensive Care Unit (SICU)
  shape:
    box:
    - [12, 6]
    - [18, 12]
- id: chapel
  name: Interfaith Chapel
  shape:
    box:
    - [18, 6]
    - [24, 12]
- id: garage
  name: Visitor Parking Garage P2
  shape:
    box:
    - [24, 6]
    - [30, 12]
- id: cancer
  name: Levine Cancer Institute
  shape:
    box:
    - [30, 6]
    - [36, 12]
- id: heart
  name: Heart & Vascular Clinic
  shape:
    box:
    - [0, 12]
    - [6, 18]
- id: family_waiting
  name: Surgical Family Waiting Lounge
  shape:
    box:
    - [6, 12]
    - [12, 18]
- id: info
  name: Volunteer Information Desk
  shape:
    box:
    - [12, 12]
    - [18, 18]
- id: rehab
  name: Rehab & Physical Therapy Gym
  shape:
    box:
    - [18, 12]
    - [24, 18]
- id: starbucks
  name: Starbucks - Main Lobby
  shape:
    box:
    - [24, 12]
    - [30, 18]
- id: restrooms
  name: Public Restrooms - 1st Floor
  shape:
    box:
    - [30, 12]
    - [36, 18]
- id: helipad
  name: Rooftop Helipad
  shape:
    box:
    - [0, 18]
    - [6, 24]
- id: billing
  name: Medical Records & Billing Office
  shape:
    box:
    - [6, 18]
    - [12, 24]
- id: child_care
  name: Employee Child Care Center
  shape:
    box:
    - [12, 18]
    - [18, 24]
