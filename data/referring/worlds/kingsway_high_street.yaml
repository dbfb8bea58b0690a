# A British high street of chain shops, names as a mapping service gives them.
# Written by data/referring/make_brand_worlds.py.
name: kingsway high street
description: A British high street of chain shops, names as a mapping service gives
  them.
bounds:
- - 0
  - 0
- - 36
  - 24
start: premier_inn
regions:
- id: premier_inn
  name: Premier Inn London Kingsway
  shape:
    box:
    - - 0
      - 0
    - - 6
      - 6
- id: travelodge
  name: Travelodge Kingsway Central
  shape:
    box:
    - - 6
      - 0
    - - 12
      - 6
- id: natwest
  name: NatWest - Kingsway
  shape:
    box:
    - - 12
      - 0
    - - 18
      - 6
- id: hsbc
  name: HSBC UK Kingsway
  shape:
    box:
    - - 18
      - 0
    - - 24
      - 6
- id: boots
  name: Boots - 45 Kingsway
  shape:
    box:
    - - 24
      - 0
    - - 30
      - 6
- id: pret
  name: Pret A Manger - Kingsway
  shape:
    box:
    - - 30
      - 0
    - - 36
      - 6
- id: greggs
  name: Greggs
  shape:
    box:
    - - 0
      - 6
    - - 6
      - 12
- id: costa
  name: Costa - Holborn
  shape:
    box:
    - - 6
      - 6
    - - 12
      - 12
- id: tesco_express
  name: Tesco Express - Kingsway
  shape:
    box:
    - - 12
      - 6
    - - 18
      - 12
- id: sainsburys
  name: Sainsbury's Local
  shape:
    box:
    - - 18
      - 6
    - - 24
      - 12
- id: screwfix
  name: Screwfix Holborn
  shape:
    box:
    - - 24
      - 6
    - - 30
      - 12
- id: waterstones
  name: Waterstones Kingsway
  shape:
    box:
    - - 30
      - 6
    - - 36
      - 12
- id: vue
  name: Vue West End
  shape:
    box:
    - - 0
      - 12
    - - 6
      - 18
- id: puregym
  name: PureGym London Holborn
  shape:
    box:
    - - 6
      - 12
    - - 12
      - 18
- id: specsavers
  name: Specsavers - Kingsway
  shape:
    box:
    - - 12
      - 12
    - - 18
      - 18
- id: nandos
  name: Nando's Holborn
  shape:
    box:
    - - 18
      - 12
    - - 24
      - 18
- id: wagamama
  name: wagamama kingsway
  shape:
    box:
    - - 24
      - 12
    - - 30
      - 18
- id: ncp
  name: NCP Car Park London Kingsway
  shape:
    box:
    - - 30
      - 12
    - - 36
      - 18
- id: post_office
  name: Kingsway Post Office
  shape:
    box:
    - - 0
      - 18
    - - 6
      - 24
- id: ee
  name: EE - Kingsway
  shape:
    box:
    - - 6
      - 18
    - - 12
      - 24
- id: superdrug
  name: Superdrug
  shape:
    box:
    - - 12
      - 18
    - - 18
      - 24
- id: timpson
  name: Timpson
  shape:
    box:
    - - 18
      - 18
    - - 24
      - 24
- id: wetherspoon
  name: The Shakespeare's Head - JD Wetherspoon
  shape:
    box:
    - - 24
      - 18
    - - 30
      - 24
- id: mands
  name: M&S Simply Food - Holborn
  shape:
    box:
    - - 30
      - 18
    - - 36
      - 24
