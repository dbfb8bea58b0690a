# A cottage written for the colour-calibration records of issue 14 (data/referring/hues.jsonl): one room of
# each near colour only (a green kitchen and nothing else green-ish, a red and a pink bedroom, a lavender
# bathroom, a brown den, a grey study, a cream sunroom), so near colour words have one clearly nearest place.
name: fern cottage
description: A one-storey cottage with a sunroom at the back.
bounds: [[0, 0], [30, 12]]
start: hall
regions:
  - id: hall
    name: hallway
    kind: free
    shape: {box: [[0, 0], [30, 2]]}
  - id: kitchen
    name: kitchen
    attributes: {type: kitchen, color: green, size: large}
    shape: {box: [[0, 2], [6, 7]]}
  - id: bed_red
    name: bedroom
    aliases: [main bedroom]
    attributes: {type: bedroom, color: red, size: large, owner: [Ines, Paul]}
    shape: {box: [[6, 2], [12, 7]]}
  - id: bed_pink
    name: bedroom
    aliases: [Lily's bedroom]
    attributes: {type: bedroom, color: pink, size: small, owner: Lily}
    shape: {box: [[12, 2], [16, 7]]}
  - id: bathroom
    name: bathroom
    attributes: {type: bathroom, color: lavender, size: small}
    shape: {box: [[16, 2], [20, 7]]}
  - id: den
    name: den
    attributes: {type: living room, color: brown, size: large}
    shape: {box: [[20, 2], [26, 7]]}
  - id: study
    name: study
    attributes: {type: study, color: grey, size: small, owner: Paul}
    shape: {box: [[26, 2], [30, 7]]}
  - id: sunroom
    name: sunroom
    attributes: {type: sunroom, color: cream, size: large}
    shape: {box: [[0, 7], [12, 12]]}
  - id: utility
    name: utility room
    attributes: {type: laundry room, color: blue, size: small}
    shape: {box: [[12, 7], [18, 12]]}
