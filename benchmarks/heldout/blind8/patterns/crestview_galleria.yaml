# Crestview Galleria, a two-level shopping mall: 15 stores and facilities on Levels 1 and 2 along the Grand Concourse, a free concourse with escalators touching all of them.
# blind8 held-out world: long real-world-style names, no attributes, one free connecting region.
name: crestview_galleria
description: "Crestview Galleria, a two-level shopping mall: 15 stores and facilities on Levels 1 and 2 along the Grand Concourse, a free concourse with escalators touching all of them."
bounds: [[0, 0], [64, 20]]
start: concourse
regions:
  - id: concourse
    name: "Grand Concourse & Escalators"
    kind: free
    shape: {box: [[0, 8], [64, 12]]}
  - id: barnes
    name: "Barnes & Noble, Level 2"
    shape: {box: [[0, 12], [8, 20]]}
  - id: food_court
    name: "Food Court - Level 2"
    shape: {box: [[8, 12], [16, 20]]}
  - id: claires
    name: "Claire's Accessories (Level 1)"
    shape: {box: [[16, 12], [24, 20]]}
  - id: apple_store
    name: "Apple Store - Level 1"
    shape: {box: [[24, 12], [32, 20]]}
  - id: forever_21
    name: "Forever 21, Level 1"
    shape: {box: [[32, 12], [40, 20]]}
  - id: bath_body
    name: "Bath & Body Works (Level 2)"
    shape: {box: [[40, 12], [48, 20]]}
  - id: dicks
    name: "Dick's Sporting Goods - Level 1"
    shape: {box: [[48, 12], [56, 20]]}
  - id: gamestop
    name: "GameStop #4417 (Level 2)"
    shape: {box: [[56, 12], [64, 20]]}
  - id: cinema
    name: "AMC Galleria 12 Cinemas, Level 2"
    shape: {box: [[0, 0], [8, 8]]}
  - id: restrooms
    name: "Family Restrooms (Level 1, near Entrance B)"
    shape: {box: [[8, 0], [16, 8]]}
  - id: auntie_annes
    name: "Auntie Anne's Pretzels - Level 1"
    shape: {box: [[16, 0], [24, 8]]}
  - id: guest_services
    name: "Guest Services & Lost and Found"
    shape: {box: [[24, 0], [32, 8]]}
  - id: sephora
    name: "Sephora (Level 2)"
    shape: {box: [[32, 0], [40, 8]]}
  - id: ben_jerrys
    name: "Ben & Jerry's Scoop Shop, Level 1"
    shape: {box: [[40, 0], [48, 8]]}
  - id: play_area
    name: "Kids' Play Area - Level 1"
    shape: {box: [[48, 0], [56, 8]]}
connections:
  - [concourse, barnes]
  - [concourse, food_court]
  - [concourse, claires]
  - [concourse, apple_store]
  - [concourse, forever_21]
  - [concourse, bath_body]
  - [concourse, dicks]
  - [concourse, gamestop]
  - [concourse, cinema]
  - [concourse, restrooms]
  - [concourse, auntie_annes]
  - [concourse, guest_services]
  - [concourse, sephora]
  - [concourse, ben_jerrys]
  - [concourse, play_area]
