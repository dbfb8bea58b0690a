# A university campus: halls, housing, dining, sports and services.
# Written for the kind-noun benchmark (benchmarks/kinds.py, data/referring/kinds*.jsonl): long proper
# names, no aliases, no types; people name the places by their kind.
name: whitfield state university
description: 'A university campus: halls, housing, dining, sports and services.'
bounds:
- [0, 0]
- [36, 24]
start: hadley
regions:
- id: hadley
  name: Hadley House - First-Year Housing
  shape:
    box:
    - [0, 0]
    - [6, 6]
- id: marsh
  name: Marsh Tower Apartments (Graduate Housing)
  shape:
    box:
    - [6, 0]
    - [12, 6]
- id: kessler
  name: Kessler Fieldhouse & Recreation Complex
  shape:
    box:
    - [12, 0]
    - [18, 6]
- id: natatorium
  name: Vance Natatorium
  shape:
    box:
    - [18, 0]
    - [24, 6]
- id: brody_dining
  name: The Marketplace at Brody Hall (Dining)
  shape:
    box:
    - [24, 0]
    - [30, 6]
- id: ebling
  name: Ebling Memorial Library
  shape:
    box:
    - [30, 0]
    - [36, 6]
- id: admissions
  name: Undergraduate Admissions & Visitor Center
  shape:
    box:
    - [0, 6]
    - [6, 12]
- id: observatory
  name: Fenwick Observatory
  shape:
    box:
    - [6, 6]
    - [12, 12]
- id: union
  name: Davidson Student Union
  shape:
    box:
    - [12, 6]
    - [18, 12]
- id: campus_store
  name: Whitfield Campus Store (Barnes & Noble College)
  shape:
    box:
    - [18, 6]
    - [24, 12]
- id: health
  name: Student Health & Counseling Services
  shape:
    box:
    - [24, 6]
    - [30, 12]
- id: police
  name: University Police - Public Safety Building
  shape:
    box:
    - [30, 6]
    - [36, 12]
- id: stadium
  name: Kinnick-Reyes Stadium
  shape:
    box:
    - [0, 12]
    - [6, 18]
- id: harlan
  name: Harlan Performing Arts Center
  shape:
    box:
    - [6, 12]
    - [12, 18]
- id: engineering
  name: Marlowe Engineering Quad
  shape:
    box:
    - [12, 12]
    - [18, 18]
- id: chapel
  name: Alumni Memorial Chapel
  shape:
    box:
    - [18, 12]
    - [24, 18]
- id: shuttle
  name: Campus Connector Shuttle - Stop 4
  shape:
    box:
    - [24, 12]
    - [30, 18]
- id: lot_12
  name: Lot 12 - Commuter Parking
  shape:
    box:
    - [30, 12]
    - [36, 18]
- id: coffeehouse
  name: Grounds for Thought Coffeehouse
  shape:
    box:
    - [0, 18]
    - [6, 24]
- id: museum
  name: Whitfield Museum of Natural History
  shape:
    box:
    - [6, 18]
    - [12, 24]
- id: registrar
  name: Office of the Registrar - Hanley Hall
  shape:
    box:
    - [12, 18]
    - [18, 24]
