# A TV studio lot: two sound stages, wardrobe, make-up, post-production, a backlot, control and offices.
# Written for the short-form records (data/referring/short_names_sites.jsonl): long proper names, no aliases.
name: marlow studio lot
description: "A TV studio lot: two sound stages, wardrobe, make-up, post-production, a backlot, control and offices."
bounds: [[0, 0], [24, 24]]
start: tram_stop
regions:
  - id: stage_7
    name: "Sound Stage 7 (Late Night Set)"
    shape: {box: [[0, 0], [6, 6]]}
  - id: stage_9
    name: "Sound Stage 9 (Newsroom Set)"
    shape: {box: [[6, 0], [12, 6]]}
  - id: wardrobe
    name: "Wardrobe & Costume Department"
    shape: {box: [[12, 0], [18, 6]]}
  - id: makeup_trailer
    name: "Hair and Makeup Trailer 2"
    shape: {box: [[18, 0], [24, 6]]}
  - id: edit_suite_b
    name: "Post-Production Editing Suite B"
    shape: {box: [[0, 6], [6, 12]]}
  - id: props_warehouse
    name: "Props Warehouse - Backlot East"
    shape: {box: [[6, 6], [12, 12]]}
  - id: western_street
    name: "Backlot Western Street Set"
    shape: {box: [[12, 6], [18, 12]]}
  - id: mcr
    name: "Master Control Room (MCR)"
    shape: {box: [[18, 6], [24, 12]]}
  - id: exec_offices
    name: "Executive Producers' Offices"
    shape: {box: [[0, 12], [6, 18]]}
  - id: writers_room
    name: "Writers' Room - Building 12"
    shape: {box: [[6, 12], [12, 18]]}
  - id: green_room
    name: "Green Room & Talent Lounge"
    shape: {box: [[12, 12], [18, 18]]}
  - id: commissary
    name: "Studio Commissary Cafe"
    shape: {box: [[18, 12], [24, 18]]}
  - id: equipment_cage
    name: "Camera & Lighting Equipment Cage"
    shape: {box: [[0, 18], [6, 24]]}
  - id: audience_pen
    name: "Audience Holding Pen - Gate 4"
    shape: {box: [[6, 18], [12, 24]]}
  - id: tram_stop
    name: "Visitor Tram Stop (Main Gate)"
    shape: {box: [[12, 18], [18, 24]]}
  - id: carpentry_shop
    name: "Scenic Carpentry Shop"
    shape: {box: [[18, 18], [24, 24]]}
