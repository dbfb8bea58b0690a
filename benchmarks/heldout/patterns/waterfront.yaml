# Held-out world for mission-pattern commands (written blind).
name: waterfront
description: 'A harbour waterfront: piers, a hotel, a market and the ferry terminal along the promenade.'
bounds:
- - 0
  - 0
- - 30
  - 20
start: promenade
regions:
- id: promenade
  name: Waterfront Promenade
  aliases:
  - the boardwalk
  kind: free
  shape:
    box:
    - - 0
      - 8
    - - 30
      - 12
- id: pier39_seafood
  name: Pier 39 Seafood Co.
  shape:
    box:
    - - 0
      - 12
    - - 6
      - 20
- id: harborview_marriott
  name: Harborview Marriott - Downtown
  shape:
    box:
    - - 6
      - 12
    - - 12
      - 20
- id: dunkin_fulton
  name: Dunkin' @ Fulton Ave
  shape:
    box:
    - - 12
      - 12
    - - 18
      - 20
- id: walgreens_4021
  name: 'Walgreens #4021'
  shape:
    box:
    - - 18
      - 12
    - - 24
      - 20
- id: lofts_88_water
  name: The Lofts at 88 Water St.
  shape:
    box:
    - - 24
      - 12
    - - 30
      - 20
- id: farmers_market
  name: Bayside Farmers' Market
  shape:
    box:
    - - 0
      - 0
    - - 6
      - 8
- id: post_office
  name: U.S. Post Office - Station B
  shape:
    box:
    - - 6
      - 0
    - - 12
      - 8
- id: cemetery
  name: Saints Peter & Paul Cemetery
  shape:
    box:
    - - 12
      - 0
    - - 18
      - 8
- id: ferry_terminal
  name: Ferry Terminal Gate 3/4
  shape:
    box:
    - - 18
      - 0
    - - 24
      - 8
- id: golden_dragon
  name: Golden Dragon Noodles
  shape:
    box:
    - - 24
      - 0
    - - 30
      - 8
connections:
- - promenade
  - pier39_seafood
- - promenade
  - harborview_marriott
- - promenade
  - dunkin_fulton
- - promenade
  - walgreens_4021
- - promenade
  - lofts_88_water
- - promenade
  - farmers_market
- - promenade
  - post_office
- - promenade
  - cemetery
- - promenade
  - ferry_terminal
- - promenade
  - golden_dragon
- - pier39_seafood
  - harborview_marriott
