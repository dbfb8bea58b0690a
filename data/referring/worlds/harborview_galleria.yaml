# A shopping mall with a transit stop, written after the kind lexicon was set, to check it.
# Written for the kind-noun benchmark (benchmarks/kinds.py, data/referring/kinds*.jsonl): long proper
# names, no aliases, no types; people name the places by their kind.
name: harborview galleria
description: A shopping mall with a transit stop, written after the kind lexicon was set, to check it.
bounds:
- [0, 0]
- [36, 24]
start: nordstrom
regions:
- id: nordstrom
  name: Nordstrom - Harborview Galleria
  shape:
    box:
    - [0, 0]
    - [6, 6]
- id: jcpenney
  name: JCPenney (Lower Level)
  shape:
    box:
    - [6, 0]
    - [12, 6]
- id: sephora
  name: 'Sephora #0412'
  shape:
    box:
    - [12, 0]
    - [18, 6]
- id: foot_locker
  name: Foot Locker - Upper Level
  shape:
    box:
    - [18, 0]
    - [24, 6]
- id: best_buy
  name: Best Buy Mobile Kiosk
  shape:
    box:
    - [24, 0]
    - [30, 6]
- id: apple
  name: Apple Harborview
  shape:
    box:
    - [30, 0]
    - [36, 6]
- id: cheesecake
  name: The Cheesecake Factory - Harborview
  shape:
    box:
    - [0, 6]
    - [6, 12]
- id: food_court
  name: Galleria Food Court (Level 3)
  shape:
    box:
    - [6, 6]
    - [12, 12]
- id: auntie_annes
  name: 'Auntie Anne''s Pretzels #118'
  shape:
    box:
    - [12, 6]
    - [18, 12]
- id: starbucks
  name: Starbucks Coffee Company - Entrance B
  shape:
    box:
    - [18, 6]
    - [24, 12]
- id: pf_changs
  name: P.F. Chang's China Bistro
  shape:
    box:
    - [24, 6]
    - [30, 12]
- id: amc
  name: AMC Harborview 16
  shape:
    box:
    - [30, 6]
    - [36, 12]
- id: guest_services
  name: Guest Services & Gift Cards
  shape:
    box:
    - [0, 12]
    - [6, 18]
- id: family_restroom
  name: Family Restroom & Nursing Room - Level 2
  shape:
    box:
    - [6, 12]
    - [12, 18]
- id: restrooms
  name: Men's & Women's Restrooms - Level 1
  shape:
    box:
    - [12, 12]
    - [18, 18]
- id: parking
  name: Parking Structure North (P1-P4)
  shape:
    box:
    - [18, 12]
    - [24, 18]
- id: bus_bay
  name: Metro Transit Bus Bay 2
  shape:
    box:
    - [24, 12]
    - [30, 18]
- id: lids
  name: Lids Hat Store
  shape:
    box:
    - [30, 12]
    - [36, 18]
- id: gamestop
  name: GameStop Harborview
  shape:
    box:
    - [0, 18]
    - [6, 24]
- id: kay
  name: Kay Jewelers
  shape:
    box:
    - [6, 18]
    - [12, 24]
- id: lenscrafters
  name: LensCrafters - Eye Exams
  shape:
    box:
    - [12, 18]
    - [18, 24]
- id: play_area
  name: Kids Play Area (Near Macy's Court)
  shape:
    box:
    - [18, 18]
    - [24, 24]
- id: us_bank
  name: U.S. Bank ATM - Center Court
  shape:
    box:
    - [24, 18]
    - [30, 24]
- id: barnes
  name: Barnes & Noble Booksellers
  shape:
    box:
    - [30, 18]
    - [36, 24]
