# A few blocks of an invented harbour town whose places carry long proper names with digits, plural words,
# '&', '@', apostrophes, slashes, hyphens, full stops and abbreviations (data/referring/README.md).
name: harbour town
description: Six blocks around the old harbour, with shops, stops and a hotel.
bounds: [[0, 0], [30, 20]]
start: ferry_terminal
regions:
  - id: ferry_terminal
    name: Ferry Terminal
    shape: {box: [[0, 0], [6, 5]]}
  - id: inn_harbour
    name: Seabreeze Suites - Harbourside - Conv. Ctr.
    shape: {box: [[6, 0], [12, 5]]}
  - id: quay_at_mill
    name: Quay Rd @ Mill Ln
    shape: {box: [[12, 0], [18, 5]]}
  - id: ruthies_diner
    name: Ruthie's Diner
    shape: {box: [[18, 0], [24, 5]]}
  - id: exchange_1887
    name: 1887 Exchange
    shape: {box: [[24, 0], [30, 5]]}
  - id: noodles_360
    name: 360 Noodles
    shape: {box: [[0, 5], [6, 10]]}
  - id: three_sisters
    name: Three Sisters Bakery
    shape: {box: [[6, 5], [12, 10]]}
  - id: salt_and_pine
    name: Salt & Pine
    shape: {box: [[12, 5], [18, 10]]}
  - id: north_south_depot
    name: North/South Depot
    shape: {box: [[18, 5], [24, 10]]}
  - id: st_olafs_church
    name: St. Olaf's Church
    shape: {box: [[24, 5], [30, 10]]}
  - id: harbor_lights
    name: Harbor Lights Cinemas
    shape: {box: [[0, 10], [6, 15]]}
  - id: o_tooles
    name: O'Toole's Tavern
    shape: {box: [[6, 10], [12, 15]]}
  - id: quick_stop
    name: 24-7 Quick Stop
    shape: {box: [[12, 10], [18, 15]]}
  - id: pier_9
    name: Pier 9
    shape: {box: [[18, 10], [24, 15]]}
  - id: gulls
    name: Gulls
    shape: {box: [[24, 10], [30, 15]]}
  - id: marina_park
    name: Marina Park
    shape: {box: [[0, 15], [15, 20]]}
  - id: lighthouse_museum
    name: Lighthouse Museum
    shape: {box: [[15, 15], [30, 20]]}
