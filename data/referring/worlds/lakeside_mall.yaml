# A shopping mall of national chains and a food court.
# Written by data/referring/make_brand_worlds.py.
name: lakeside mall
description: A shopping mall of national chains and a food court.
bounds:
- - 0
  - 0
- - 36
  - 30
start: macys
regions:
- id: macys
  name: Macy's
  shape:
    box:
    - - 0
      - 0
    - - 6
      - 6
- id: jcpenney
  name: JCPenney
  shape:
    box:
    - - 6
      - 0
    - - 12
      - 6
- id: apple
  name: Apple Lakeside
  shape:
    box:
    - - 12
      - 0
    - - 18
      - 6
- id: best_buy
  name: Best Buy Mobile
  shape:
    box:
    - - 18
      - 0
    - - 24
      - 6
- id: gamestop
  name: GameStop
  shape:
    box:
    - - 24
      - 0
    - - 30
      - 6
- id: foot_locker
  name: Foot Locker
  shape:
    box:
    - - 30
      - 0
    - - 36
      - 6
- id: hm
  name: H&M
  shape:
    box:
    - - 0
      - 6
    - - 6
      - 12
- id: sephora
  name: Sephora
  shape:
    box:
    - - 6
      - 6
    - - 12
      - 12
- id: bath_body
  name: Bath & Body Works
  shape:
    box:
    - - 12
      - 6
    - - 18
      - 12
- id: pandora
  name: Pandora
  shape:
    box:
    - - 18
      - 6
    - - 24
      - 12
- id: claires
  name: Claire's
  shape:
    box:
    - - 24
      - 6
    - - 30
      - 12
- id: build_a_bear
  name: Build-A-Bear Workshop
  shape:
    box:
    - - 30
      - 6
    - - 36
      - 12
- id: lenscrafters
  name: LensCrafters
  shape:
    box:
    - - 0
      - 12
    - - 6
      - 18
- id: auntie_annes
  name: Auntie Anne's
  shape:
    box:
    - - 6
      - 12
    - - 12
      - 18
- id: panda
  name: Panda Express
  shape:
    box:
    - - 12
      - 12
    - - 18
      - 18
- id: sbarro
  name: Sbarro
  shape:
    box:
    - - 18
      - 12
    - - 24
      - 18
- id: chick_fil_a
  name: Chick-fil-A
  shape:
    box:
    - - 24
      - 12
    - - 30
      - 18
- id: cinnabon
  name: Cinnabon
  shape:
    box:
    - - 30
      - 12
    - - 36
      - 18
- id: regal
  name: Regal Lakeside
  shape:
    box:
    - - 0
      - 18
    - - 6
      - 24
- id: dicks
  name: DICK'S Sporting Goods
  shape:
    box:
    - - 6
      - 18
    - - 12
      - 24
- id: tmobile
  name: T-Mobile
  shape:
    box:
    - - 12
      - 18
    - - 18
      - 24
- id: att
  name: AT&T
  shape:
    box:
    - - 18
      - 18
    - - 24
      - 24
- id: barnes
  name: Barnes & Noble
  shape:
    box:
    - - 24
      - 18
    - - 30
      - 24
- id: kay
  name: Kay Jewelers
  shape:
    box:
    - - 30
      - 18
    - - 36
      - 24
- id: bjs
  name: BJ's Restaurant & Brewhouse
  shape:
    box:
    - - 0
      - 24
    - - 6
      - 30
- id: food_court
  name: Lakeside Dining Pavilion
  shape:
    box:
    - - 6
      - 24
    - - 12
      - 30
