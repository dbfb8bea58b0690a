# A house written for the colour-calibration records of issue 14 (data/referring/hues.jsonl): rooms of one
# kind in near colours (three bathrooms in blue, teal and scarlet; bedrooms in green, olive and pink; a
# yellow kitchen and a mustard pantry; an orange and a crimson room), so that a colour word has an exact
# match, a clearly nearest one, two about as near, or none.
name: aspen house
description: A house on two floors whose rooms are told apart mostly by colour.
bounds: [[0, 0], [36, 20]]
start: hall
regions:
  - id: hall
    name: hall
    kind: free
    attributes: {floor: 1}
    shape: {box: [[0, 0], [4, 10]]}
  - id: landing
    name: landing
    kind: free
    attributes: {floor: 2}
    shape: {box: [[0, 10], [4, 20]]}
  - id: bath_blue
    name: bathroom
    attributes: {type: bathroom, floor: 1, color: blue, size: small}
    shape: {box: [[4, 0], [8, 5]]}
  - id: bath_teal
    name: bathroom
    attributes: {type: bathroom, floor: 2, color: teal, size: large}
    shape: {box: [[4, 10], [8, 15]]}
  - id: bath_scarlet
    name: bathroom
    attributes: {type: bathroom, floor: 2, color: scarlet, size: small}
    shape: {box: [[8, 10], [12, 15]]}
  - id: bed_green
    name: bedroom
    attributes: {type: bedroom, floor: 2, color: green, size: large, owner: Nora}
    shape: {box: [[12, 10], [18, 20]]}
  - id: bed_olive
    name: bedroom
    attributes: {type: bedroom, floor: 2, color: olive, size: small, owner: Sid}
    shape: {box: [[18, 10], [22, 20]]}
  - id: bed_pink
    name: bedroom
    attributes: {type: bedroom, floor: 2, color: pink, size: small}
    shape: {box: [[22, 10], [26, 20]]}
  - id: kitchen
    name: kitchen
    attributes: {type: kitchen, floor: 1, color: yellow, size: large}
    shape: {box: [[8, 0], [14, 5]]}
  - id: pantry
    name: pantry
    attributes: {type: pantry, floor: 1, color: mustard, size: small}
    shape: {box: [[14, 0], [17, 5]]}
  - id: playroom
    name: playroom
    attributes: {type: playroom, floor: 1, color: orange, size: large}
    shape: {box: [[17, 0], [24, 5]]}
  - id: library
    name: library
    attributes: {type: library, floor: 1, color: crimson, size: large}
    shape: {box: [[24, 0], [30, 5]]}
  - id: office
    name: office
    attributes: {type: office, floor: 1, color: navy blue, size: small, owner: Nora}
    shape: {box: [[30, 0], [36, 5]]}
  - id: attic
    name: attic
    attributes: {type: storage room, floor: 2, color: white, size: large}
    shape: {box: [[26, 10], [36, 20]]}
