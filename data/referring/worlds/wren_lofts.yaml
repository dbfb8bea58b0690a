# A small office floor written for the colour-calibration records of issue 14 (data/referring/hues.jsonl):
# meeting rooms in lime, forest green and red, offices in yellow, orange and gold, a teal and a purple
# phone booth, so that green/lime/olive, yellow/mustard/orange and purple/violet/blue words are tested where
# two places are about as near.
name: wren lofts
description: An open-plan office floor with meeting rooms along one wall.
bounds: [[0, 0], [32, 12]]
start: lobby
regions:
  - id: lobby
    name: lobby
    kind: free
    shape: {box: [[0, 0], [32, 2]]}
  - id: meet_lime
    name: meeting room
    attributes: {type: meeting room, color: lime, size: small}
    shape: {box: [[0, 2], [5, 7]]}
  - id: meet_forest
    name: meeting room
    attributes: {type: meeting room, color: forest green, size: large}
    shape: {box: [[5, 2], [11, 7]]}
  - id: meet_red
    name: meeting room
    attributes: {type: meeting room, color: red, size: large}
    shape: {box: [[11, 2], [17, 7]]}
  - id: office_kai
    name: Kai's office
    attributes: {type: office, color: yellow, size: small, owner: Kai}
    shape: {box: [[17, 2], [21, 7]]}
  - id: office_eva
    name: Eva's office
    attributes: {type: office, color: orange, size: small, owner: Eva}
    shape: {box: [[21, 2], [25, 7]]}
  - id: office_max
    name: Max's office
    attributes: {type: office, color: gold, size: large, owner: Max}
    shape: {box: [[25, 2], [32, 7]]}
  - id: booth_teal
    name: phone booth
    attributes: {type: phone booth, color: teal, size: small}
    shape: {box: [[0, 7], [3, 12]]}
  - id: booth_purple
    name: phone booth
    attributes: {type: phone booth, color: purple, size: small}
    shape: {box: [[3, 7], [6, 12]]}
  - id: kitchenette
    name: kitchenette
    attributes: {type: kitchen, color: white, size: small}
    shape: {box: [[6, 7], [12, 12]]}
  - id: server_room
    name: server room
    attributes: {type: server room, color: black, size: small}
    shape: {box: [[12, 7], [16, 12]]}
