# A rail and ferry station with long proper names. Written by make_worlds.py.
name: harbor_central
description: A rail and ferry station with long proper names.
bounds:
- - 0
  - 0
- - 36
  - 16
start: hall
regions:
- id: hall
  name: hall
  kind: free
  shape:
    box:
    - - 0
      - 6
    - - 36
      - 10
- id: track_9_northbound
  name: Track 9 - Northbound
  shape:
    box:
    - - 0
      - 0
    - - 6
      - 6
- id: ferry_pier_3_ocean_line
  name: Ferry Pier 3 (Ocean Line)
  shape:
    box:
    - - 6
      - 0
    - - 12
      - 6
- id: ticket_office_customer_service
  name: Ticket Office / Customer Service
  shape:
    box:
    - - 12
      - 0
    - - 18
      - 6
- id: bike_share_dock_west_entrance
  name: Bike Share Dock, West Entrance
  shape:
    box:
    - - 18
      - 0
    - - 24
      - 6
- id: greenleaf_deli_bakery
  name: Greenleaf Deli & Bakery
  shape:
    box:
    - - 24
      - 0
    - - 30
      - 6
- id: bus_bay_d7
  name: Bus Bay D7
  shape:
    box:
    - - 30
      - 0
    - - 36
      - 6
- id: waiting_room_north
  name: Waiting Room (North)
  shape:
    box:
    - - 0
      - 10
    - - 6
      - 16
- id: left_luggage_lockers
  name: Left Luggage Lockers
  shape:
    box:
    - - 6
      - 10
    - - 12
      - 16
- id: transit_police_post_1
  name: 'Transit Police Post #1'
  shape:
    box:
    - - 12
      - 10
    - - 18
      - 16
- id: platform_2_coastal_express
  name: Platform 2 - Coastal Express
  shape:
    box:
    - - 18
      - 10
    - - 24
      - 16
- id: marlow_bookshop
  name: Marlow Bookshop
  shape:
    box:
    - - 24
      - 10
    - - 30
      - 16
- id: quayside_taxi_stand
  name: Quayside Taxi Stand
  shape:
    box:
    - - 30
      - 10
    - - 36
      - 16
connections:
- - hall
  - track_9_northbound
- - hall
  - ferry_pier_3_ocean_line
- - hall
  - ticket_office_customer_service
- - hall
  - bike_share_dock_west_entrance
- - hall
  - greenleaf_deli_bakery
- - hall
  - bus_bay_d7
- - hall
  - waiting_room_north
- - hall
  - left_luggage_lockers
- - hall
  - transit_police_post_1
- - hall
  - platform_2_coastal_express
- - hall
  - marlow_bookshop
- - hall
  - quayside_taxi_stand
