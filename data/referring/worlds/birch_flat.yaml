# A maisonette flat written after the referring-expression changes, to check them on a map they were not
# written with (benchmarks/referring.py --data data/referring/wild_check.jsonl): two bathrooms of two names,
# a bedroom and a nursery of two people, rooms told apart by colour, size, owner and floor.
name: birch flat
description: A maisonette on two floors with a balcony upstairs.
bounds: [[0, 0], [24, 20]]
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
  - id: kitchen
    name: kitchen
    attributes: {type: kitchen, floor: 1, color: olive green, size: small}
    shape: {box: [[4, 0], [10, 5]]}
  - id: lounge
    name: lounge
    attributes: {type: living room, floor: 1, color: plum, size: large}
    shape: {box: [[10, 0], [18, 5]]}
  - id: shower_room
    name: shower room
    attributes: {type: bathroom, floor: 1, color: beige, size: small}
    shape: {box: [[4, 5], [8, 10]]}
  - id: office_sam
    name: Sam's office
    attributes: {type: office, floor: 1, color: charcoal, size: small, owner: Sam}
    shape: {box: [[8, 5], [14, 10]]}
  - id: utility
    name: utility room
    attributes: {type: laundry room, floor: 1, color: white, size: small}
    shape: {box: [[14, 5], [18, 10]]}
  - id: bathroom
    name: bathroom
    attributes: {type: bathroom, floor: 2, color: cobalt blue, size: large}
    shape: {box: [[4, 10], [9, 20]]}
  - id: bedroom_mia
    name: Mia's bedroom
    attributes: {type: bedroom, floor: 2, color: coral, size: large, owner: Mia}
    shape: {box: [[9, 10], [15, 20]]}
  - id: nursery
    name: nursery
    attributes: {type: bedroom, floor: 2, color: mint green, size: small, owner: Leo}
    shape: {box: [[15, 10], [19, 20]]}
  - id: box_room
    name: box room
    attributes: {type: storage room, floor: 2, color: grey, size: small}
    shape: {box: [[19, 10], [24, 15]]}
  - id: balcony
    name: balcony
    attributes: {type: balcony, floor: 2, color: terracotta, size: small}
    shape: {box: [[19, 15], [24, 20]]}
