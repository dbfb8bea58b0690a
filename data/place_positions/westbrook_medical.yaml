# A hospital campus with long proper names. Written by make_worlds.py.
name: westbrook_medical
description: A hospital campus with long proper names.
bounds:
- - 0
  - 0
- - 36
  - 16
start: walkway
regions:
- id: walkway
  name: walkway
  kind: free
  shape:
    box:
    - - 0
      - 6
    - - 36
      - 10
- id: alvarez_pavilion_cardiology
  name: Alvarez Pavilion (Cardiology)
  shape:
    box:
    - - 0
      - 0
    - - 6
      - 6
- id: parking_garage_p2_visitors
  name: Parking Garage P2 - Visitors
  shape:
    box:
    - - 6
      - 0
    - - 12
      - 6
- id: building_9_suite_300
  name: Building 9, Suite 300
  shape:
    box:
    - - 12
      - 0
    - - 18
      - 6
- id: chen_family_cancer_institute
  name: Chen Family Cancer Institute
  shape:
    box:
    - - 18
      - 0
    - - 24
      - 6
- id: ronald_mary_fisk_atrium
  name: Ronald & Mary Fisk Atrium
  shape:
    box:
    - - 24
      - 0
    - - 30
      - 6
- id: emergency_department_ambulance_bay
  name: Emergency Department - Ambulance Bay
  shape:
    box:
    - - 30
      - 0
    - - 36
      - 6
- id: gift_shop_florist
  name: Gift Shop / Florist
  shape:
    box:
    - - 0
      - 10
    - - 6
      - 16
- id: lab_a14
  name: Lab A14
  shape:
    box:
    - - 6
      - 10
    - - 12
      - 16
- id: kirkland_rehabilitation_center
  name: Kirkland Rehabilitation Center
  shape:
    box:
    - - 12
      - 10
    - - 18
      - 16
- id: main_cafeteria_level_1
  name: Main Cafeteria (Level 1)
  shape:
    box:
    - - 18
      - 10
    - - 24
      - 16
- id: blood_donation_center_2
  name: 'Blood Donation Center #2'
  shape:
    box:
    - - 24
      - 10
    - - 30
      - 16
- id: okafor_children_s_wing
  name: Okafor Children's Wing
  shape:
    box:
    - - 30
      - 10
    - - 36
      - 16
connections:
- - walkway
  - alvarez_pavilion_cardiology
- - walkway
  - parking_garage_p2_visitors
- - walkway
  - building_9_suite_300
- - walkway
  - chen_family_cancer_institute
- - walkway
  - ronald_mary_fisk_atrium
- - walkway
  - emergency_department_ambulance_bay
- - walkway
  - gift_shop_florist
- - walkway
  - lab_a14
- - walkway
  - kirkland_rehabilitation_center
- - walkway
  - main_cafeteria_level_1
- - walkway
  - blood_donation_center_2
- - walkway
  - okafor_children_s_wing
