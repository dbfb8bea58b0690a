# A sports stadium: plaza gates, seating sections, locker rooms, concourse shops and stands, media and service rooms.
# Written for the short-form records (data/referring/short_names_sites.jsonl): long proper names, no aliases.
name: halvorsen stadium
description: "A sports stadium: plaza gates, seating sections, locker rooms, concourse shops and stands, media and service rooms."
bounds: [[0, 0], [24, 24]]
start: gate_a
regions:
  - id: gate_a
    name: "Gate A - North Plaza Entrance"
    shape: {box: [[0, 0], [6, 6]]}
  - id: gate_d
    name: "Gate D - South Plaza Entrance"
    shape: {box: [[6, 0], [12, 6]]}
  - id: section_112
    name: "Section 112 Lower Bowl Seating"
    shape: {box: [[12, 0], [18, 6]]}
  - id: section_214
    name: "Section 214 Club Level Seating"
    shape: {box: [[18, 0], [24, 6]]}
  - id: home_locker
    name: "Home Team Locker Room"
    shape: {box: [[0, 6], [6, 12]]}
  - id: visiting_locker
    name: "Visiting Team Locker Room"
    shape: {box: [[6, 6], [12, 12]]}
  - id: press_box
    name: "Press Box & Media Workroom"
    shape: {box: [[12, 6], [18, 12]]}
  - id: players_tunnel
    name: "Players' Tunnel (West Concourse)"
    shape: {box: [[18, 6], [24, 12]]}
  - id: team_store
    name: "Team Store - West Concourse"
    shape: {box: [[0, 12], [6, 18]]}
  - id: first_aid
    name: "First Aid Station - East Concourse"
    shape: {box: [[6, 12], [12, 18]]}
  - id: grounds_garage
    name: "Grounds Crew Equipment Garage"
    shape: {box: [[12, 12], [18, 18]]}
  - id: scoreboard_control
    name: "Scoreboard Control Room"
    shape: {box: [[18, 12], [24, 18]]}
  - id: vip_suite
    name: "VIP Hospitality Suite 3"
    shape: {box: [[0, 18], [6, 24]]}
  - id: stand_14
    name: "Concession Stand 14 (Burgers & Brews)"
    shape: {box: [[6, 18], [12, 24]]}
  - id: stand_22
    name: "Concession Stand 22 (Taco Cart)"
    shape: {box: [[12, 18], [18, 24]]}
  - id: ticket_office
    name: "Ticket Office & Will Call"
    shape: {box: [[18, 18], [24, 24]]}
