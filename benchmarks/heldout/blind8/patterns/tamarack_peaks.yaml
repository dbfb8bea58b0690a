# Tamarack Peaks Mountain Resort, inside a national park: 15 mapped trailheads, lodges, lifts, overlooks and facilities with long names around the Village Commons, a free central plaza and path.
# blind8 held-out world: long real-world-style names, no attributes, one free connecting region.
name: tamarack_peaks
description: "Tamarack Peaks Mountain Resort, inside a national park: 15 mapped trailheads, lodges, lifts, overlooks and facilities with long names around the Village Commons, a free central plaza and path."
bounds: [[0, 0], [64, 20]]
start: village_commons
regions:
  - id: village_commons
    name: "Village Commons"
    kind: free
    shape: {box: [[0, 8], [64, 12]]}
  - id: lodge
    name: "Eagle's Nest Lodge (Elev. 2,450 m)"
    shape: {box: [[0, 12], [8, 20]]}
  - id: gondola
    name: "Gondola Base Station #1"
    shape: {box: [[8, 12], [16, 20]]}
  - id: chairlift
    name: "Chairlift 4 - Blue Ridge Express"
    shape: {box: [[16, 12], [24, 20]]}
  - id: falls_trail
    name: "Bridal Veil Falls Trailhead (Trail #12)"
    shape: {box: [[24, 12], [32, 20]]}
  - id: overlook
    name: "Hawk's Point Overlook"
    shape: {box: [[32, 12], [40, 20]]}
  - id: ranger_station
    name: "Ranger Station & Visitor Center"
    shape: {box: [[40, 12], [48, 20]]}
  - id: campground
    name: "Loop C Campground (Sites 30-58)"
    shape: {box: [[48, 12], [56, 20]]}
  - id: hot_springs
    name: "Moose Creek Hot Springs"
    shape: {box: [[56, 12], [64, 20]]}
  - id: ski_school
    name: "Snowflake Ski School & Rentals"
    shape: {box: [[0, 0], [8, 8]]}
  - id: patrol_hut
    name: "Ski Patrol First-Aid Hut"
    shape: {box: [[8, 0], [16, 8]]}
  - id: boat_launch
    name: "Lake Wapiti Boat Launch"
    shape: {box: [[16, 0], [24, 8]]}
  - id: fire_tower
    name: "Old Fire Lookout Tower (1934)"
    shape: {box: [[24, 0], [32, 8]]}
  - id: bakery
    name: "Timberline Caf\u00e9 & Bakery"
    shape: {box: [[32, 0], [40, 8]]}
  - id: ridge_trail
    name: "Summit Ridge Trail - Mile 3 Marker"
    shape: {box: [[40, 0], [48, 8]]}
  - id: parking
    name: "Day-Use Parking (Lot P2)"
    shape: {box: [[48, 0], [56, 8]]}
connections:
  - [village_commons, lodge]
  - [village_commons, gondola]
  - [village_commons, chairlift]
  - [village_commons, falls_trail]
  - [village_commons, overlook]
  - [village_commons, ranger_station]
  - [village_commons, campground]
  - [village_commons, hot_springs]
  - [village_commons, ski_school]
  - [village_commons, patrol_hut]
  - [village_commons, boat_launch]
  - [village_commons, fire_tower]
  - [village_commons, bakery]
  - [village_commons, ridge_trail]
  - [village_commons, parking]
