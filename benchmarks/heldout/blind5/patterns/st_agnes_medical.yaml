# St. Agnes Regional Medical Center: 16 mapped departments and rooms with long institutional names (wings, suites, room numbers, acronyms) along one main corridor.
# blind5 held-out world: real-world-style names, one free connecting region.
name: st_agnes_medical
description: "St. Agnes Regional Medical Center: 16 mapped departments and rooms with long institutional names (wings, suites, room numbers, acronyms) along one main corridor."
bounds: [[0, 0], [64, 20]]
start: main_corridor
regions:
  - id: main_corridor
    name: main corridor
    kind: free
    shape: {box: [[0, 8], [64, 12]]}
  - id: cath_lab
    name: "Cardiac Catheterization Lab (2 West)"
    shape: {box: [[0, 12], [8, 20]]}
  - id: emergency
    name: "Emergency Department - Ambulance Bay"
    shape: {box: [[8, 12], [16, 20]]}
  - id: pharmacy
    name: "Inpatient Pharmacy, Basement Level B1"
    shape: {box: [[16, 12], [24, 20]]}
  - id: mri_suite
    name: "Diagnostic Imaging - MRI Suite 3"
    shape: {box: [[24, 12], [32, 20]]}
  - id: nicu
    name: "Neonatal Intensive Care Unit (NICU), 4 East"
    shape: {box: [[32, 12], [40, 20]]}
  - id: pacu
    name: "Post-Anesthesia Care Unit (PACU)"
    shape: {box: [[40, 12], [48, 20]]}
  - id: cafeteria
    name: "Garden Terrace Cafeteria"
    shape: {box: [[48, 12], [56, 20]]}
  - id: loading_dock
    name: "Building 7 - Loading Dock C"
    shape: {box: [[56, 12], [64, 20]]}
  - id: chapel
    name: "Interfaith Chapel & Meditation Room"
    shape: {box: [[0, 0], [8, 8]]}
  - id: blood_bank
    name: "Blood Bank / Transfusion Services"
    shape: {box: [[8, 0], [16, 8]]}
  - id: specimen_lab
    name: "Clinical Laboratory - Specimen Receiving (Rm 1180)"
    shape: {box: [[16, 0], [24, 8]]}
  - id: sterile_processing
    name: "Central Sterile Processing (SPD)"
    shape: {box: [[24, 0], [32, 8]]}
  - id: magnolia
    name: "Conference Room Magnolia (Admin Wing 3F)"
    shape: {box: [[32, 0], [40, 8]]}
  - id: gift_shop
    name: "Auxiliary Gift Shop"
    shape: {box: [[40, 0], [48, 8]]}
  - id: helipad
    name: "Rooftop Helipad - Tower B"
    shape: {box: [[48, 0], [56, 8]]}
  - id: dialysis
    name: "Outpatient Dialysis Center, Suite 210"
    shape: {box: [[56, 0], [64, 8]]}
connections:
  - [main_corridor, cath_lab]
  - [main_corridor, emergency]
  - [main_corridor, pharmacy]
  - [main_corridor, mri_suite]
  - [main_corridor, nicu]
  - [main_corridor, pacu]
  - [main_corridor, cafeteria]
  - [main_corridor, loading_dock]
  - [main_corridor, chapel]
  - [main_corridor, blood_bank]
  - [main_corridor, specimen_lab]
  - [main_corridor, sterile_processing]
  - [main_corridor, magnolia]
  - [main_corridor, gift_shop]
  - [main_corridor, helipad]
  - [main_corridor, dialysis]
