# A downtown of hotels, banks, shops and stops, names as a mapping service gives them.
# Written for the kind-noun benchmark (benchmarks/kinds.py, data/referring/kinds*.jsonl): long proper
# names, no aliases, no types; people name the places by their kind.
name: lakeshore downtown
description: A downtown of hotels, banks, shops and stops, names as a mapping service gives them.
bounds:
- [0, 0]
- [36, 30]
start: hampton
regions:
- id: hampton
  name: Hampton Inn & Suites Lakeshore - Convention Ctr.
  shape:
    box:
    - [0, 0]
    - [6, 6]
- id: marriott
  name: Lakeshore Marriott Downtown
  shape:
    box:
    - [6, 0]
    - [12, 6]
- id: chase
  name: Chase Bank - Wacker Dr. Branch
  shape:
    box:
    - [12, 0]
    - [18, 6]
- id: bmo_atm
  name: BMO Harris ATM, 4th St.
  shape:
    box:
    - [18, 0]
    - [24, 6]
- id: shake_shack
  name: Shake Shack - Lakeshore Plaza
  shape:
    box:
    - [24, 0]
    - [30, 6]
- id: malnatis
  name: 'Lou Malnati''s Pizzeria #14'
  shape:
    box:
    - [30, 0]
    - [36, 6]
- id: chick_fil_a
  name: Chick-fil-A Lakeshore
  shape:
    box:
    - [0, 6]
    - [6, 12]
- id: starbucks
  name: Starbucks Reserve Roastery
  shape:
    box:
    - [6, 6]
    - [12, 12]
- id: cvs
  name: 'CVS Pharmacy #8812'
  shape:
    box:
    - [12, 6]
    - [18, 12]
- id: walgreens
  name: Walgreens - State & Randolph
  shape:
    box:
    - [18, 6]
    - [24, 12]
- id: trader_joes
  name: 'Trader Joe''s #715'
  shape:
    box:
    - [24, 6]
    - [30, 12]
- id: ymca
  name: Lakeshore YMCA
  shape:
    box:
    - [30, 6]
    - [36, 12]
- id: library
  name: Harold Lindgren Memorial Library - Lakeshore Branch
  shape:
    box:
    - [0, 12]
    - [6, 18]
- id: usps
  name: USPS - Lakeshore Station
  shape:
    box:
    - [6, 12]
    - [12, 18]
- id: police
  name: Lakeshore Police Department - 2nd District
  shape:
    box:
    - [12, 12]
    - [18, 18]
- id: cathedral
  name: Holy Name Cathedral
  shape:
    box:
    - [18, 12]
    - [24, 18]
- id: mca
  name: Lakeshore Museum of Contemporary Art
  shape:
    box:
    - [24, 12]
    - [30, 18]
- id: regal
  name: Regal Lakeshore Stadium 14 & IMAX
  shape:
    box:
    - [30, 12]
    - [36, 18]
- id: grant_park
  name: Grant Park - Buckingham Fountain
  shape:
    box:
    - [0, 18]
    - [6, 24]
- id: garage
  name: SpotHero Garage - 300 E Randolph
  shape:
    box:
    - [6, 18]
    - [12, 24]
- id: bus_stop
  name: 'CTA Bus Stop #1532 (Michigan & Randolph)'
  shape:
    box:
    - [12, 18]
    - [18, 24]
- id: l_station
  name: Randolph/Wabash 'L' Station
  shape:
    box:
    - [18, 18]
    - [24, 24]
- id: kellys
  name: Kelly's Irish Pub & Grill
  shape:
    box:
    - [24, 18]
    - [30, 24]
- id: immediate_care
  name: Northwestern Immediate Care - Lakeshore
  shape:
    box:
    - [30, 18]
    - [36, 24]
- id: ace
  name: Ace Hardware - Lakeshore
  shape:
    box:
    - [0, 24]
    - [6, 30]
- id: palace
  name: Cadillac Palace Theatre
  shape:
    box:
    - [6, 24]
    - [12, 30]
