# An airport terminal of concessions, lounges and counters with brand names.
# Written by data/referring/make_brand_worlds.py.
name: pinecrest airport
description: An airport terminal of concessions, lounges and counters with brand names.
bounds:
- - 0
  - 0
- - 36
  - 24
start: hudson
regions:
- id: hudson
  name: Hudson - Concourse A
  shape:
    box:
    - - 0
      - 0
    - - 6
      - 6
- id: starbucks
  name: Starbucks - Gate A12
  shape:
    box:
    - - 6
      - 0
    - - 12
      - 6
- id: sky_club
  name: Delta Sky Club - Concourse A
  shape:
    box:
    - - 12
      - 0
    - - 18
      - 6
- id: centurion
  name: The Centurion Lounge
  shape:
    box:
    - - 18
      - 0
    - - 24
      - 6
- id: tsa_a
  name: TSA Checkpoint A
  shape:
    box:
    - - 24
      - 0
    - - 30
      - 6
- id: hertz
  name: Hertz - Rental Car Center
  shape:
    box:
    - - 30
      - 0
    - - 36
      - 6
- id: enterprise
  name: Enterprise - Rental Car Center
  shape:
    box:
    - - 0
      - 6
    - - 6
      - 12
- id: auntie_annes
  name: Auntie Anne's - Concourse B
  shape:
    box:
    - - 6
      - 6
    - - 12
      - 12
- id: chilis
  name: Chili's Too - Gate B4
  shape:
    box:
    - - 12
      - 6
    - - 18
      - 12
- id: popeyes
  name: Popeyes Louisiana Kitchen - Concourse B
  shape:
    box:
    - - 18
      - 6
    - - 24
      - 12
- id: brookstone
  name: Brookstone
  shape:
    box:
    - - 24
      - 6
    - - 30
      - 12
- id: inmotion
  name: InMotion Entertainment
  shape:
    box:
    - - 30
      - 6
    - - 36
      - 12
- id: marriott
  name: Pinecrest Airport Marriott
  shape:
    box:
    - - 0
      - 12
    - - 6
      - 18
- id: spirit_counter
  name: Spirit Airlines Ticket Counter
  shape:
    box:
    - - 6
      - 12
    - - 12
      - 18
- id: baggage_1
  name: Baggage Claim 1
  shape:
    box:
    - - 12
      - 12
    - - 18
      - 18
- id: uber_zone
  name: Rideshare Pickup - Level 1
  shape:
    box:
    - - 18
      - 12
    - - 24
      - 18
- id: economy_lot
  name: Economy Lot C
  shape:
    box:
    - - 24
      - 12
    - - 30
      - 18
- id: mother
  name: Mamava Lactation Pod
  shape:
    box:
    - - 30
      - 12
    - - 36
      - 18
- id: xpresspa
  name: XpresSpa - Concourse A
  shape:
    box:
    - - 0
      - 18
    - - 6
      - 24
- id: chase_atm
  name: Chase ATM - Ticketing Level
  shape:
    box:
    - - 6
      - 18
    - - 12
      - 24
- id: usb
  name: Travelex Currency Exchange
  shape:
    box:
    - - 12
      - 18
    - - 18
      - 24
- id: shake_shack
  name: Shake Shack - Concourse B
  shape:
    box:
    - - 18
      - 18
    - - 24
      - 24
