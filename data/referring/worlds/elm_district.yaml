# A city district with long real-world-style proper names and almost no aliases, written for the
# referring-expression benchmark (benchmarks/referring.py): places are named by a natural short form ("Rosa's",
# "the Hilton", "the pharmacy on Oak") and two pharmacies and two coffee shops share a word.
name: elm district
description: Shops and services along one main street.
bounds: [[0, 0], [40, 10]]
start: main_street
regions:
  - id: main_street
    name: Main Street
    kind: free
    shape: {box: [[0, 4], [40, 6]]}
  - id: rosas_tacos
    name: Rosa's Tacos & Tequila
    attributes: {type: restaurant}
    shape: {box: [[0, 0], [5, 4]]}
  - id: hampton
    name: Hampton Inn by Hilton, Riverside
    attributes: {type: hotel}
    shape: {box: [[5, 0], [10, 4]]}
  - id: walgreens_oak
    name: Walgreens Pharmacy - Oak Ave.
    attributes: {type: pharmacy}
    shape: {box: [[10, 0], [15, 4]]}
  - id: riteaid_3rd
    name: Rite Aid Pharmacy - 3rd St.
    attributes: {type: pharmacy}
    shape: {box: [[15, 0], [20, 4]]}
  - id: blue_bottle
    name: Blue Bottle Coffee, Elm Square
    attributes: {type: cafe}
    shape: {box: [[20, 0], [25, 4]]}
  - id: starbucks
    name: Starbucks Coffee #4471
    attributes: {type: cafe}
    shape: {box: [[25, 0], [30, 4]]}
  - id: library
    name: Elm District Public Library
    attributes: {type: library}
    shape: {box: [[30, 0], [35, 4]]}
  - id: st_marks
    name: St. Mark's Episcopal Church
    attributes: {type: church}
    shape: {box: [[35, 0], [40, 4]]}
  - id: lowes
    name: Lowe's Home Improvement
    attributes: {type: hardware store}
    shape: {box: [[0, 6], [6, 10]]}
  - id: mercy_clinic
    name: Mercy Urgent Care Clinic
    attributes: {type: clinic}
    shape: {box: [[6, 6], [12, 10]]}
  - id: ps_41
    name: P.S. 41 Greenwich Village School
    attributes: {type: school}
    shape: {box: [[12, 6], [18, 10]]}
  - id: trader_joes
    name: Trader Joe's
    attributes: {type: grocery store}
    shape: {box: [[18, 6], [24, 10]]}
  - id: kinkos
    name: FedEx Office Print & Ship Center
    attributes: {type: print shop}
    shape: {box: [[24, 6], [30, 10]]}
  - id: joes_pizza
    name: Joe's Pizza
    attributes: {type: restaurant}
    shape: {box: [[30, 6], [35, 10]]}
  - id: bank
    name: Chase Bank - Elm Plaza Branch
    attributes: {type: bank}
    shape: {box: [[35, 6], [40, 10]]}
