# Lindqvist International Airport, Terminal C: 16 mapped facilities with long institutional names along the concourse walkway.
# blind6 held-out world: real-world-style names, no attributes, one free connecting region.
name: lindqvist_terminal_c
description: "Lindqvist International Airport, Terminal C: 16 mapped facilities with long institutional names along the concourse walkway."
bounds: [[0, 0], [64, 20]]
start: concourse_walkway
regions:
  - id: concourse_walkway
    name: "concourse walkway"
    kind: free
    shape: {box: [[0, 8], [64, 12]]}
  - id: gate_c14
    name: "Gate C14 (Regional Jets)"
    shape: {box: [[0, 12], [8, 20]]}
  - id: tsa_checkpoint
    name: "TSA Security Checkpoint - Lanes 1-8"
    shape: {box: [[8, 12], [16, 20]]}
  - id: baggage_claim
    name: "Baggage Claim Carousel 5 / Oversize Items"
    shape: {box: [[16, 12], [24, 20]]}
  - id: customs
    name: "U.S. Customs & Border Protection - Arrivals Hall"
    shape: {box: [[24, 12], [32, 20]]}
  - id: skyline_lounge
    name: "Skyline Club Lounge (Members & First Class)"
    shape: {box: [[32, 12], [40, 20]]}
  - id: lost_found
    name: "Lost & Found Office, Level 2"
    shape: {box: [[40, 12], [48, 20]]}
  - id: ground_transport
    name: "Ground Transportation Center - Taxi & Rideshare"
    shape: {box: [[48, 12], [56, 20]]}
  - id: duty_free
    name: "Duty-Free Emporium, Concourse C"
    shape: {box: [[56, 12], [64, 20]]}
  - id: aocc
    name: "Airfield Operations Control Center (AOCC)"
    shape: {box: [[0, 0], [8, 8]]}
  - id: first_aid
    name: "First Aid Station & Medical Services"
    shape: {box: [[8, 0], [16, 8]]}
  - id: nursing_room
    name: "Nursing Mothers' Room (Pod 3)"
    shape: {box: [[16, 0], [24, 8]]}
  - id: fuel_farm
    name: "Aviation Fuel Farm - Tank Area 2"
    shape: {box: [[24, 0], [32, 8]]}
  - id: cargo_4
    name: "Cargo Building 4 - Freight Forwarding"
    shape: {box: [[32, 0], [40, 8]]}
  - id: info_desk
    name: "Visitor Information Desk, Departures Level"
    shape: {box: [[40, 0], [48, 8]]}
  - id: food_court
    name: "Sky Harbor Food Court"
    shape: {box: [[48, 0], [56, 8]]}
  - id: rental_return
    name: "Rental Car Return - Garage P3"
    shape: {box: [[56, 0], [64, 8]]}
connections:
  - [concourse_walkway, gate_c14]
  - [concourse_walkway, tsa_checkpoint]
  - [concourse_walkway, baggage_claim]
  - [concourse_walkway, customs]
  - [concourse_walkway, skyline_lounge]
  - [concourse_walkway, lost_found]
  - [concourse_walkway, ground_transport]
  - [concourse_walkway, duty_free]
  - [concourse_walkway, aocc]
  - [concourse_walkway, first_aid]
  - [concourse_walkway, nursing_room]
  - [concourse_walkway, fuel_farm]
  - [concourse_walkway, cargo_4]
  - [concourse_walkway, info_desk]
  - [concourse_walkway, food_court]
  - [concourse_walkway, rental_return]
