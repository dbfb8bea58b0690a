# A container port terminal: two crane berths, truck gates, rail sidings, yards, a customs shed and staff buildings.
# Written for the short-form records (data/referring/short_names_sites.jsonl): long proper names, no aliases.
name: kessler container terminal
description: "A container port terminal: two crane berths, truck gates, rail sidings, yards, a customs shed and staff buildings."
bounds: [[0, 0], [24, 24]]
start: truck_gate_2
regions:
  - id: berth_4
    name: "Berth 4 - Gantry Crane Apron"
    shape: {box: [[0, 0], [6, 6]]}
  - id: berth_5
    name: "Berth 5 - Gantry Crane Apron"
    shape: {box: [[6, 0], [12, 6]]}
  - id: reefer_yard
    name: "Reefer Stack Yard (Block R2)"
    shape: {box: [[12, 0], [18, 6]]}
  - id: empty_depot
    name: "Empty Container Depot"
    shape: {box: [[18, 0], [24, 6]]}
  - id: customs_shed
    name: "Customs & Border Inspection Shed"
    shape: {box: [[0, 6], [6, 12]]}
  - id: truck_gate_2
    name: "Truck Gate 2 (Inbound)"
    shape: {box: [[6, 6], [12, 12]]}
  - id: truck_gate_3
    name: "Truck Gate 3 (Outbound)"
    shape: {box: [[12, 6], [18, 12]]}
  - id: straddle_workshop
    name: "Straddle Carrier Maintenance Workshop"
    shape: {box: [[18, 6], [24, 12]]}
  - id: harbour_master
    name: "Harbour Master's Office"
    shape: {box: [[0, 12], [6, 18]]}
  - id: vpoc
    name: "Vessel Planning & Operations Centre"
    shape: {box: [[6, 12], [12, 18]]}
  - id: hazardous_cargo
    name: "Hazardous Cargo Quarantine Area"
    shape: {box: [[12, 12], [18, 18]]}
  - id: rail_north
    name: "Rail Transfer Siding - North"
    shape: {box: [[18, 12], [24, 18]]}
  - id: rail_south
    name: "Rail Transfer Siding - South"
    shape: {box: [[0, 18], [6, 24]]}
  - id: lashing_store
    name: "Lashing Gear Store"
    shape: {box: [[6, 18], [12, 24]]}
  - id: canteen
    name: "Stevedores' Canteen & Locker Rooms"
    shape: {box: [[12, 18], [18, 24]]}
  - id: fuel_station
    name: "Terminal Fuel Station"
    shape: {box: [[18, 18], [24, 24]]}
