# The Whitcombe Museum of Natural History and Art: 15 galleries and visitor facilities with long names around the central rotunda.
# blind7 held-out world: long real-world-style names, no attributes, one free connecting region.
name: whitcombe_museum
description: "The Whitcombe Museum of Natural History and Art: 15 galleries and visitor facilities with long names around the central rotunda."
bounds: [[0, 0], [64, 20]]
start: rotunda
regions:
  - id: rotunda
    name: "Central Rotunda"
    kind: free
    shape: {box: [[0, 8], [64, 12]]}
  - id: mammals_hall
    name: "The Hall of North American Mammals"
    shape: {box: [[0, 12], [8, 20]]}
  - id: gallery_7
    name: "Gallery 7: Dutch Golden Age"
    shape: {box: [[8, 12], [16, 20]]}
  - id: cafe_vermeer
    name: "Caf\u00e9 Vermeer (Ground Floor)"
    shape: {box: [[16, 12], [24, 20]]}
  - id: dinosaur_wing
    name: "The Dinosaur Wing: Late Cretaceous"
    shape: {box: [[24, 12], [32, 20]]}
  - id: gem_vault
    name: "Gem & Mineral Vault (Hope Room)"
    shape: {box: [[32, 12], [40, 20]]}
  - id: egypt_gallery
    name: "Ancient Egypt Gallery - Tomb of Nebamun"
    shape: {box: [[40, 12], [48, 20]]}
  - id: gallery_12
    name: "Gallery 12: French Impressionists"
    shape: {box: [[48, 12], [56, 20]]}
  - id: sculpture_court
    name: "The Rodin Sculpture Court"
    shape: {box: [[56, 12], [64, 20]]}
  - id: museum_shop
    name: "Museum Shop & Bookstore"
    shape: {box: [[0, 0], [8, 8]]}
  - id: planetarium
    name: "Hayward Planetarium, Level B1"
    shape: {box: [[8, 0], [16, 8]]}
  - id: cloakroom
    name: "Coat Check / Cloakroom (Main Entrance)"
    shape: {box: [[16, 0], [24, 8]]}
  - id: ocean_life
    name: "Hall of Ocean Life & Blue Whale"
    shape: {box: [[24, 0], [32, 8]]}
  - id: conservation
    name: "Paintings Conservation Studio, Rm. 3.14"
    shape: {box: [[32, 0], [40, 8]]}
  - id: discovery_room
    name: "Discovery Room for Kids (Ages 3-8)"
    shape: {box: [[40, 0], [48, 8]]}
  - id: auditorium
    name: "Lecture Auditorium - The Hartley Theatre"
    shape: {box: [[48, 0], [56, 8]]}
connections:
  - [rotunda, mammals_hall]
  - [rotunda, gallery_7]
  - [rotunda, cafe_vermeer]
  - [rotunda, dinosaur_wing]
  - [rotunda, gem_vault]
  - [rotunda, egypt_gallery]
  - [rotunda, gallery_12]
  - [rotunda, sculpture_court]
  - [rotunda, museum_shop]
  - [rotunda, planetarium]
  - [rotunda, cloakroom]
  - [rotunda, ocean_life]
  - [rotunda, conservation]
  - [rotunda, discovery_room]
  - [rotunda, auditorium]
