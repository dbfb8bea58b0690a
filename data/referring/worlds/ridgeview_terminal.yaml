# Terminal B of an airport: screening, gates, lounges, shops and ground transport.
# Written for the kind-noun benchmark (benchmarks/kinds.py, data/referring/kinds*.jsonl): long proper
# names, no aliases, no types; people name the places by their kind.
name: ridgeview terminal b
description: 'Terminal B of an airport: screening, gates, lounges, shops and ground transport.'
bounds:
- [0, 0]
- [36, 24]
start: screening
regions:
- id: screening
  name: Passenger Screening - Concourse B Entrance
  shape:
    box:
    - [0, 0]
    - [6, 6]
- id: gate_b4
  name: Gate B4
  shape:
    box:
    - [6, 0]
    - [12, 6]
- id: gate_b12
  name: Gate B12
  shape:
    box:
    - [12, 0]
    - [18, 6]
- id: centurion
  name: American Express Centurion Lounge
  shape:
    box:
    - [18, 0]
    - [24, 6]
- id: united_club
  name: United Club - Concourse B
  shape:
    box:
    - [24, 0]
    - [30, 6]
- id: news
  name: CNBC News & Travel Store
  shape:
    box:
    - [30, 0]
    - [36, 6]
- id: info
  name: Airport Information Counter - Level 2
  shape:
    box:
    - [0, 6]
    - [6, 12]
- id: baggage
  name: Baggage Claim Carousel 5
  shape:
    box:
    - [6, 6]
    - [12, 12]
- id: rental
  name: Enterprise & National Car Rental Center
  shape:
    box:
    - [12, 6]
    - [18, 12]
- id: taxi
  name: Ground Transportation - Taxi & Rideshare Pickup
  shape:
    box:
    - [18, 6]
    - [24, 12]
- id: restrooms
  name: Restrooms (near Gate B8)
  shape:
    box:
    - [24, 6]
    - [30, 12]
- id: chilis
  name: Chili's Too - Concourse B
  shape:
    box:
    - [30, 6]
    - [36, 12]
- id: jamba
  name: Jamba Juice B9
  shape:
    box:
    - [0, 12]
    - [6, 18]
- id: starbucks
  name: Starbucks - Gate B10
  shape:
    box:
    - [6, 12]
    - [12, 18]
- id: burger_king
  name: 'Burger King #20811'
  shape:
    box:
    - [12, 12]
    - [18, 18]
- id: chapel
  name: Interfaith Chapel & Meditation Room
  shape:
    box:
    - [18, 12]
    - [24, 18]
- id: mamava
  name: Mamava Lactation Suite
  shape:
    box:
    - [24, 12]
    - [30, 18]
- id: inmotion
  name: InMotion Entertainment Electronics
  shape:
    box:
    - [30, 12]
    - [36, 18]
- id: brewhouse
  name: Sam Adams Brewhouse
  shape:
    box:
    - [0, 18]
    - [6, 24]
- id: ticketing
  name: Southwest Airlines Ticket Counter
  shape:
    box:
    - [6, 18]
    - [12, 24]
- id: shuttle
  name: Economy Parking Shuttle Stop
  shape:
    box:
    - [12, 18]
    - [18, 24]
- id: boa_atm
  name: Bank of America ATM - Baggage Level
  shape:
    box:
    - [18, 18]
    - [24, 24]
- id: currency
  name: Currency Exchange International
  shape:
    box:
    - [24, 18]
    - [30, 24]
- id: skylink
  name: SkyLink Train to Terminal A
  shape:
    box:
    - [30, 18]
    - [36, 24]
