# A teaching hospital whose units have long institutional names.
# Written by data/referring/make_brand_worlds.py.
name: mercy general
description: A teaching hospital whose units have long institutional names.
bounds:
- - 0
  - 0
- - 36
  - 24
start: adult_ed
regions:
- id: adult_ed
  name: Emergency Department - Adult (Level I Trauma)
  shape:
    box:
    - - 0
      - 0
    - - 6
      - 6
- id: peds_ed
  name: Pediatric Emergency Department
  shape:
    box:
    - - 6
      - 0
    - - 12
      - 6
- id: cath_lab
  name: Cardiac Catheterization Laboratory
  shape:
    box:
    - - 12
      - 0
    - - 18
      - 6
- id: micu
  name: Medical Intensive Care Unit
  shape:
    box:
    - - 18
      - 0
    - - 24
      - 6
- id: nicu
  name: Neonatal Intensive Care Unit - Level III
  shape:
    box:
    - - 24
      - 0
    - - 30
      - 6
- id: pt_rehab
  name: Department of Physical Therapy & Rehabilitation Services
  shape:
    box:
    - - 30
      - 0
    - - 36
      - 6
- id: main_or
  name: Main Operating Rooms - Perioperative Services
  shape:
    box:
    - - 0
      - 6
    - - 6
      - 12
- id: admitting
  name: Patient Admitting & Registration
  shape:
    box:
    - - 6
      - 6
    - - 12
      - 12
- id: imaging
  name: Department of Diagnostic Imaging
  shape:
    box:
    - - 12
      - 6
    - - 18
      - 12
- id: outpatient_rx
  name: Outpatient Pharmacy - Tower B
  shape:
    box:
    - - 18
      - 6
    - - 24
      - 12
- id: gift_shop
  name: Auxiliary Gift Shop
  shape:
    box:
    - - 24
      - 6
    - - 30
      - 12
- id: cafeteria
  name: Mercy Bistro Cafeteria
  shape:
    box:
    - - 30
      - 6
    - - 36
      - 12
- id: l_and_d
  name: Labor & Delivery Unit - 4 West
  shape:
    box:
    - - 0
      - 12
    - - 6
      - 18
- id: sleep_center
  name: Sleep Disorders Center
  shape:
    box:
    - - 6
      - 12
    - - 12
      - 18
- id: infusion
  name: Outpatient Infusion Center
  shape:
    box:
    - - 12
      - 12
    - - 18
      - 18
- id: admin
  name: Hospital Administration Offices
  shape:
    box:
    - - 18
      - 12
    - - 24
      - 18
- id: chapel
  name: Interfaith Chapel
  shape:
    box:
    - - 24
      - 12
    - - 30
      - 18
- id: garage_b
  name: Visitor Parking Garage B
  shape:
    box:
    - - 30
      - 12
    - - 36
      - 18
- id: lobby
  name: Main Lobby - Pavilion Entrance
  shape:
    box:
    - - 0
      - 18
    - - 6
      - 24
- id: blood_bank
  name: Blood Bank & Transfusion Services
  shape:
    box:
    - - 6
      - 18
    - - 12
      - 24
- id: endoscopy
  name: Gastroenterology & Endoscopy Suite
  shape:
    box:
    - - 12
      - 18
    - - 18
      - 24
- id: dialysis
  name: Outpatient Hemodialysis Unit
  shape:
    box:
    - - 18
      - 18
    - - 24
      - 24
- id: medical_records
  name: Health Information Management
  shape:
    box:
    - - 24
      - 18
    - - 30
      - 24
- id: security
  name: Department of Public Safety - Dispatch
  shape:
    box:
    - - 30
      - 18
    - - 36
      - 24
