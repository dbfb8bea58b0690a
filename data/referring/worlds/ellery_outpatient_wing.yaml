# A university hospital's outpatient wing: registration, labs, clinics in numbered suites, imaging, therapy, waiting rooms and a gift shop.
# Written with short_names_sites_check.jsonl, before it was first scored: long proper names, no aliases.
name: ellery outpatient wing
description: "A university hospital's outpatient wing: registration, labs, clinics in numbered suites, imaging, therapy, waiting rooms and a gift shop."
bounds: [[0, 0], [24, 24]]
start: main_lobby
regions:
  - id: registration
    name: "Outpatient Registration & Check-In Desk"
    shape: {box: [[0, 0], [6, 6]]}
  - id: phlebotomy
    name: "Phlebotomy Lab (Blood Draw)"
    shape: {box: [[6, 0], [12, 6]]}
  - id: pft_lab
    name: "Pulmonary Function Testing Lab"
    shape: {box: [[12, 0], [18, 6]]}
  - id: ortho
    name: "Orthopaedic & Sports Medicine Clinic"
    shape: {box: [[18, 0], [24, 6]]}
  - id: derm
    name: "Dermatology Clinic - Suite 240"
    shape: {box: [[0, 6], [6, 12]]}
  - id: cardio
    name: "Cardiology Clinic - Suite 310"
    shape: {box: [[6, 6], [12, 12]]}
  - id: pharmacy
    name: "Outpatient Pharmacy (Level 1)"
    shape: {box: [[12, 6], [18, 12]]}
  - id: imaging
    name: "Imaging Center - MRI & CT"
    shape: {box: [[18, 6], [24, 12]]}
  - id: infusion
    name: "Infusion Therapy Suite"
    shape: {box: [[0, 12], [6, 18]]}
  - id: pt_gym
    name: "Physical Therapy Gym - East Wing"
    shape: {box: [[6, 12], [12, 18]]}
  - id: peds_waiting
    name: "Pediatric Waiting Room - West Wing"
    shape: {box: [[12, 12], [18, 18]]}
  - id: main_lobby
    name: "Main Lobby Waiting Area"
    shape: {box: [[18, 12], [24, 18]]}
  - id: elevator_c
    name: "Patient Transport Elevator Bank C"
    shape: {box: [[0, 18], [6, 24]]}
  - id: gift_shop
    name: "Gift Shop & Flower Cart"
    shape: {box: [[6, 18], [12, 24]]}
  - id: valet
    name: "Valet Parking Drop-Off (North Entrance)"
    shape: {box: [[12, 18], [18, 24]]}
  - id: sleep_center
    name: "Sleep Disorders Center"
    shape: {box: [[18, 18], [24, 24]]}
