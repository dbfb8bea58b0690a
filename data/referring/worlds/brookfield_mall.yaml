# A two-level shopping mall: anchors, shops, a food court, restrooms and parking.
# Invented for the short-form names benchmark (benchmarks/short_names.py): long proper names, no
# aliases; people refer to them by short forms (data/referring/short_names.jsonl).
name: brookfield mall
description: "A two-level shopping mall: anchors, shops, a food court, restrooms and parking."
bounds: [[0, 0], [36, 24]]
start: macys
regions:
  - id: macys
    name: "Macy's - Brookfield Square"
    shape: {box: [[0, 0], [6, 6]]}
  - id: apple_store
    name: "Apple Store Brookfield"
    shape: {box: [[6, 0], [12, 6]]}
  - id: cinnabon
    name: "Cinnabon (Food Court)"
    shape: {box: [[12, 0], [18, 6]]}
  - id: cheesecake
    name: "The Cheesecake Factory"
    shape: {box: [[18, 0], [24, 6]]}
  - id: bath_body
    name: "Bath & Body Works"
    shape: {box: [[24, 0], [30, 6]]}
  - id: barnes_noble
    name: "Barnes & Noble Booksellers"
    shape: {box: [[30, 0], [36, 6]]}
  - id: dicks
    name: "Dick's Sporting Goods"
    shape: {box: [[0, 6], [6, 12]]}
  - id: food_court
    name: "Food Court - Lower Level"
    shape: {box: [[6, 6], [12, 12]]}
  - id: guest_services
    name: "Guest Services Desk, Level 1"
    shape: {box: [[12, 6], [18, 12]]}
  - id: nordstrom_rack
    name: "Nordstrom Rack"
    shape: {box: [[18, 6], [24, 12]]}
  - id: panda
    name: "Panda Express #1123"
    shape: {box: [[24, 6], [30, 12]]}
  - id: gamestop
    name: "GameStop"
    shape: {box: [[30, 6], [36, 12]]}
  - id: restrooms_north
    name: "Restrooms - North Wing"
    shape: {box: [[0, 12], [6, 18]]}
  - id: restrooms_south
    name: "Restrooms - South Wing"
    shape: {box: [[6, 12], [12, 18]]}
  - id: parking_b
    name: "Parking Deck B - Level 2"
    shape: {box: [[12, 12], [18, 18]]}
  - id: amc
    name: "AMC Brookfield 12"
    shape: {box: [[18, 12], [24, 18]]}
  - id: hm
    name: "H&M"
    shape: {box: [[24, 12], [30, 18]]}
  - id: auntie_annes
    name: "Auntie Anne's Pretzels"
    shape: {box: [[30, 12], [36, 18]]}
  - id: old_navy
    name: "Old Navy"
    shape: {box: [[0, 18], [6, 24]]}
  - id: victorias_secret
    name: "Victoria's Secret"
    shape: {box: [[6, 18], [12, 24]]}
  - id: sunglass_hut
    name: "Sunglass Hut Kiosk"
    shape: {box: [[12, 18], [18, 24]]}
  - id: verizon
    name: "Verizon Wireless - Authorized Retailer"
    shape: {box: [[18, 18], [24, 24]]}
