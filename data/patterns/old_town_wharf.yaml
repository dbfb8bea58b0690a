# The old town wharf: a ferry pier, pubs, a museum and shops, named as on OpenStreetMap. Used by data/patterns_unseen.jsonl (mission commands written for tests only, never learned).
name: old_town_wharf
description: 'The old town wharf: a ferry pier, pubs, a museum and shops, named as
  on OpenStreetMap.'
bounds:
- - 0
  - 0
- - 40
  - 8
start: street
regions:
- id: street
  name: quay
  kind: free
  shape:
    box:
    - - 0
      - 0
    - - 40
      - 4
- id: pier_17_ferry_terminal
  name: Pier 17 Ferry Terminal
  shape:
    box:
    - - 0
      - 4
    - - 4
      - 8
- id: maison_dupre_patisserie
  name: Maison Dupré Patisserie
  shape:
    box:
    - - 4
      - 4
    - - 8
      - 8
- id: harbor_st_wharf_rd
  name: Harbor St @ Wharf Rd
  shape:
    box:
    - - 8
      - 4
    - - 12
      - 8
- id: o_malley_s_irish_pub
  name: O'Malley's Irish Pub
  shape:
    box:
    - - 12
      - 4
    - - 16
      - 8
- id: museum_of_maritime_history
  name: Museum of Maritime History
  shape:
    box:
    - - 16
      - 4
    - - 20
      - 8
- id: bay_credit_union_old_town_branch
  name: Bay Credit Union, Old Town Branch
  shape:
    box:
    - - 20
      - 4
    - - 24
      - 8
- id: lot_42_visitor_parking
  name: Lot 42 - Visitor Parking
  shape:
    box:
    - - 24
      - 4
    - - 28
      - 8
- id: gallagher_finch_tailors
  name: Gallagher & Finch Tailors
  shape:
    box:
    - - 28
      - 4
    - - 32
      - 8
- id: ben_s_24_hour_laundromat
  name: Ben's 24-Hour Laundromat
  shape:
    box:
    - - 32
      - 4
    - - 36
      - 8
- id: the_lighthouse_inn_suites
  name: The Lighthouse Inn & Suites
  shape:
    box:
    - - 36
      - 4
    - - 40
      - 8
connections:
- - street
  - pier_17_ferry_terminal
- - street
  - maison_dupre_patisserie
- - street
  - harbor_st_wharf_rd
- - street
  - o_malley_s_irish_pub
- - street
  - museum_of_maritime_history
- - street
  - bay_credit_union_old_town_branch
- - street
  - lot_42_visitor_parking
- - street
  - gallagher_finch_tailors
- - street
  - ben_s_24_hour_laundromat
- - street
  - the_lighthouse_inn_suites
