# Union Gateway: a transit hub and mall of 16 mapped places (gates, numbered parking, shops with store numbers, a rail platform) along one central concourse.
# blind4 held-out world: long real-world-style names, one free connecting region.
name: union_gateway
description: "Union Gateway: a transit hub and mall of 16 mapped places (gates, numbered parking, shops with store numbers, a rail platform) along one central concourse."
bounds: [[0, 0], [64, 20]]
start: concourse
regions:
  - id: concourse
    name: central concourse
    kind: free
    shape: {box: [[0, 8], [64, 12]]}
  - id: gate_b12
    name: "Gate B12 - Departures"
    shape: {box: [[0, 12], [8, 20]]}
  - id: gate_c4
    name: "Gate C4 - Arrivals"
    shape: {box: [[8, 12], [16, 20]]}
  - id: hudson_news
    name: "Hudson News #231"
    shape: {box: [[16, 12], [24, 20]]}
  - id: food_court
    name: "Level 2 Food Court (East)"
    shape: {box: [[24, 12], [32, 20]]}
  - id: p3
    name: "P3 Short-Term Parking"
    shape: {box: [[32, 12], [40, 20]]}
  - id: p7
    name: "P7 Long-Term Economy Lot"
    shape: {box: [[40, 12], [48, 20]]}
  - id: baggage_5
    name: "Baggage Claim, Carousel 5"
    shape: {box: [[48, 12], [56, 20]]}
  - id: starbucks
    name: "Starbucks Reserve, Terminal A"
    shape: {box: [[56, 12], [64, 20]]}
  - id: tsa_2
    name: "TSA Checkpoint 2 (PreCheck)"
    shape: {box: [[0, 0], [8, 8]]}
  - id: rental_cars
    name: "Hertz / Avis Rental Car Center"
    shape: {box: [[8, 0], [16, 8]]}
  - id: platform_4
    name: "Platform 4 - Airport Express Rail"
    shape: {box: [[16, 0], [24, 8]]}
  - id: duane_reade
    name: "Duane Reade Pharmacy, Level 1"
    shape: {box: [[24, 0], [32, 8]]}
  - id: lost_found
    name: "Lost & Found Office (Room L1-08)"
    shape: {box: [[32, 0], [40, 8]]}
  - id: sky_club
    name: "Sky Club Lounge, Mezzanine"
    shape: {box: [[40, 0], [48, 8]]}
  - id: taxi_rank
    name: "Taxi Rank & Rideshare Pickup, Door 6"
    shape: {box: [[48, 0], [56, 8]]}
  - id: guest_services
    name: "Guest Services / Information Desk"
    shape: {box: [[56, 0], [64, 8]]}
connections:
  - [concourse, gate_b12]
  - [concourse, gate_c4]
  - [concourse, hudson_news]
  - [concourse, food_court]
  - [concourse, p3]
  - [concourse, p7]
  - [concourse, baggage_5]
  - [concourse, starbucks]
  - [concourse, tsa_2]
  - [concourse, rental_cars]
  - [concourse, platform_4]
  - [concourse, duane_reade]
  - [concourse, lost_found]
  - [concourse, sky_club]
  - [concourse, taxi_rank]
  - [concourse, guest_services]
