# A regional hospital whose units have long institutional names.
# Written by data/referring/make_brand_worlds.py.
name: st brendan regional
description: A regional hospital whose units have long institutional names.
bounds:
- - 0
  - 0
- - 36
  - 24
start: ed
regions:
- id: ed
  name: Emergency Department
  shape:
    box:
    - - 0
      - 0
    - - 6
      - 6
- id: icu
  name: Surgical Intensive Care Unit
  shape:
    box:
    - - 6
      - 0
    - - 12
      - 6
- id: ccu
  name: Coronary Care Unit
  shape:
    box:
    - - 12
      - 0
    - - 18
      - 6
- id: pacu
  name: Post-Anesthesia Care Unit
  shape:
    box:
    - - 18
      - 0
    - - 24
      - 6
- id: ortho
  name: Orthopedic Surgery Clinic
  shape:
    box:
    - - 24
      - 0
    - - 30
      - 6
- id: neuro
  name: Neurology & Neurosurgery
  shape:
    box:
    - - 30
      - 0
    - - 36
      - 6
- id: derm
  name: Dermatology Associates
  shape:
    box:
    - - 0
      - 6
    - - 6
      - 12
- id: peds
  name: Pediatrics Unit - 3 North
  shape:
    box:
    - - 6
      - 6
    - - 12
      - 12
- id: ob
  name: Obstetrics & Gynecology Clinic
  shape:
    box:
    - - 12
      - 6
    - - 18
      - 12
- id: ent
  name: Otolaryngology (Ear, Nose & Throat)
  shape:
    box:
    - - 18
      - 6
    - - 24
      - 12
- id: ir
  name: Interventional Radiology Suite
  shape:
    box:
    - - 24
      - 6
    - - 30
      - 12
- id: mri
  name: MRI Center
  shape:
    box:
    - - 30
      - 6
    - - 36
      - 12
- id: lab
  name: Clinical Laboratory - Specimen Drop-off
  shape:
    box:
    - - 0
      - 12
    - - 6
      - 18
- id: rx
  name: Inpatient Pharmacy
  shape:
    box:
    - - 6
      - 12
    - - 12
      - 18
- id: ot
  name: Occupational Therapy
  shape:
    box:
    - - 12
      - 12
    - - 18
      - 18
- id: wound
  name: Wound Care Center
  shape:
    box:
    - - 18
      - 12
    - - 24
      - 18
- id: cafe
  name: Courtyard Cafe
  shape:
    box:
    - - 24
      - 12
    - - 30
      - 18
- id: gift
  name: Volunteer Gift Shop
  shape:
    box:
    - - 30
      - 12
    - - 36
      - 18
- id: registration
  name: Patient Registration - Main Building
  shape:
    box:
    - - 0
      - 18
    - - 6
      - 24
- id: records
  name: Medical Records Department
  shape:
    box:
    - - 6
      - 18
    - - 12
      - 24
- id: volunteer
  name: Volunteer Services Office
  shape:
    box:
    - - 12
      - 18
    - - 18
      - 24
- id: chapel
  name: Pastoral Care & Chapel
  shape:
    box:
    - - 18
      - 18
    - - 24
      - 24
