# A university campus: buildings around one long quad. Used by data/patterns.jsonl (mission-pattern sentences).
name: campus
description: 'A university campus: buildings around one long quad.'
bounds:
- [0, 0]
- [28, 8]
start: avenue
regions:
- id: avenue
  name: avenue
  kind: free
  shape:
    box:
    - [0, 0]
    - [28, 4]
- id: engineering_hall
  name: Engineering Hall
  shape:
    box:
    - [0, 4]
    - [4, 8]
- id: student_union
  name: Student Union
  shape:
    box:
    - [4, 4]
    - [8, 8]
- id: alumni_stadium
  name: Alumni Stadium
  shape:
    box:
    - [8, 4]
    - [12, 8]
- id: botanical_garden
  name: Botanical Garden
  shape:
    box:
    - [12, 4]
    - [16, 8]
- id: science_museum
  name: Science Museum
  shape:
    box:
    - [16, 4]
    - [20, 8]
- id: main_gate
  name: Main Gate
  shape:
    box:
    - [20, 4]
    - [24, 8]
- id: chapel_of_saint_mary
  name: Chapel of Saint Mary
  shape:
    box:
    - [24, 4]
    - [28, 8]
connections:
- [avenue, engineering_hall]
- [avenue, student_union]
- [avenue, alumni_stadium]
- [avenue, botanical_garden]
- [avenue, science_museum]
- [avenue, main_gate]
- [avenue, chapel_of_saint_mary]
