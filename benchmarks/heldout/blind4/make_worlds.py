"""Writes the three blind4 world files (hand-chosen names, grid geometry). Run: python make_worlds.py"""
import json
import pathlib

HERE = pathlib.Path(__file__).resolve().parent


def q(s):
    return json.dumps(s)  # a JSON string is a valid YAML double-quoted scalar


def strip(fname, name, desc, free_id, free_name, places):
    """16 places, 8 above and 8 below one free connecting region that touches all of them."""
    assert len(places) == 16
    lines = [f"# {desc}", "# blind4 held-out world: long real-world-style names, one free connecting region.",
             f"name: {name}", f"description: {q(desc)}", "bounds: [[0, 0], [64, 20]]", f"start: {free_id}", "regions:",
             f"  - id: {free_id}", f"    name: {free_name}", "    kind: free", "    shape: {box: [[0, 8], [64, 12]]}"]
    for i, (rid, rname) in enumerate(places):
        col, row = i % 8, i // 8
        x0, y0 = col * 8, (12 if row == 0 else 0)
        lines += [f"  - id: {rid}", f"    name: {q(rname)}",
                  f"    shape: {{box: [[{x0}, {y0}], [{x0 + 8}, {y0 + 8}]]}}"]
    lines.append("connections:")
    lines += [f"  - [{free_id}, {rid}]" for rid, _ in places]
    (HERE / "patterns" / fname).write_text("\n".join(lines) + "\n")


CAMPUS = [
    ("hcme", "Hartwell Center for Molecular Engineering (HCME)"),
    ("lot_14", "Lot 14 - Faculty/Staff"),
    ("lot_7", "Lot 7 - Visitor Pay Parking"),
    ("olin_120", "Olin Hall, Room 120"),
    ("kessler_library", "Kessler Memorial Library"),
    ("tate_union", "Tate Student Union"),
    ("beaumont_rec", "Beaumont Recreation & Aquatics Center"),
    ("health_services", "Student Health Services - Whitcomb Bldg."),
    ("founders_quad", "Founders' Quad"),
    ("ridley_stadium", "Ridley Stadium, Gate 4"),
    ("harmon_dining", "Harmon Dining Commons"),
    ("st_brendans", "St. Brendan's Chapel"),
    ("admissions", "Office of Undergraduate Admissions - Welcome Center"),
    ("observatory", "McAllister Observatory & Planetarium"),
    ("loop_stop_3", "Campus Loop Stop #3 (Elm St. & College Ave.)"),
    ("pemberton", "Pemberton Hall (Residence Hall)"),
]
HUB = [
    ("gate_b12", "Gate B12 - Departures"),
    ("gate_c4", "Gate C4 - Arrivals"),
    ("hudson_news", "Hudson News #231"),
    ("food_court", "Level 2 Food Court (East)"),
    ("p3", "P3 Short-Term Parking"),
    ("p7", "P7 Long-Term Economy Lot"),
    ("baggage_5", "Baggage Claim, Carousel 5"),
    ("starbucks", "Starbucks Reserve, Terminal A"),
    ("tsa_2", "TSA Checkpoint 2 (PreCheck)"),
    ("rental_cars", "Hertz / Avis Rental Car Center"),
    ("platform_4", "Platform 4 - Airport Express Rail"),
    ("duane_reade", "Duane Reade Pharmacy, Level 1"),
    ("lost_found", "Lost & Found Office (Room L1-08)"),
    ("sky_club", "Sky Club Lounge, Mezzanine"),
    ("taxi_rank", "Taxi Rank & Rideshare Pickup, Door 6"),
    ("guest_services", "Guest Services / Information Desk"),
]

# school: (id, name, colour, size, type, owner); ground floor west of the stairs, second floor east of them.
# Each floor: 4 rooms above and 4 below its corridor, 8 m columns.
GROUND = [
    ("lab_ground", "science lab", "green", "large", "science lab", None),
    ("class_blue", "classroom", "blue", "small", "classroom", None),
    ("class_yellow", "classroom", "yellow", "small", "classroom", None),
    ("music_room", "music room", "red", "large", "music room", None),
    ("gym", "gym", "grey", "large", "gym", None),
    ("cafeteria", "cafeteria", "yellow", "large", "cafeteria", None),
    ("health_room", "health room", "white", "small", "health room", "Nurse Patel"),
    ("restroom_ground", "restroom", "pink", "small", "restroom", None),
]
SECOND = [
    ("lab_upper", "science lab", "green", "large", "science lab", None),
    ("art_room", "art room", "orange", "large", "art room", "Ms. Reyes"),
    ("library", "library", "blue", "large", "library", None),
    ("counselor_office", "counselor's office", "purple", "small", "office", "Mr. Haddad"),
    ("principal_office", "principal's office", "purple", "small", "office", "Dr. Brooks"),
    ("restroom_upper", "restroom", "pink", "small", "restroom", None),
    ("teachers_lounge", "teachers' lounge", "red", "medium", "staff room", "staff"),
    ("computer_lab", "computer lab", "grey", "medium", "computer lab", None),
]


def school():
    desc = ("A two-floor school: 16 rooms along a ground-floor and a second-floor corridor joined by the stairs; "
            "two science labs (ground / second floor), two classrooms (blue / yellow), two restrooms (ground / "
            "second floor), two small purple offices (Mr. Haddad's / Dr. Brooks's); two rooms each in red, grey, "
            "yellow, blue.")
    lines = [f"# {desc}", "# blind4 held-out world for referring expressions.", "name: alder_creek_school",
             f"description: {q(desc)}", "bounds: [[0, 0], [72, 20]]", "start: ground_corridor", "regions:",
             "  - id: ground_corridor", "    name: ground-floor corridor", "    kind: free",
             "    shape: {box: [[0, 8], [32, 12]]}", "    attributes: {floor: ground}",
             "  - id: stairs", "    name: stairs", "    kind: free",
             "    shape: {box: [[32, 8], [40, 12]]}",
             "  - id: upper_corridor", "    name: second-floor corridor", "    kind: free",
             "    shape: {box: [[40, 8], [72, 12]]}", "    attributes: {floor: second}"]
    conns = [("ground_corridor", "stairs"), ("stairs", "upper_corridor")]
    for floor, x_off, corridor, rooms in (("ground", 0, "ground_corridor", GROUND),
                                          ("second", 40, "upper_corridor", SECOND)):
        for i, (rid, name, colour, size, typ, owner) in enumerate(rooms):
            col, row = i % 4, i // 4
            x0, y0 = x_off + col * 8, (12 if row == 0 else 0)
            attrs = {"color": colour, "size": size, "type": typ, "floor": floor}
            if owner:
                attrs["owner"] = owner
            a = ", ".join(f"{k}: {q(v)}" for k, v in attrs.items())
            lines += [f"  - id: {rid}", f"    name: {q(name)}",
                      f"    shape: {{box: [[{x0}, {y0}], [{x0 + 8}, {y0 + 8}]]}}", f"    attributes: {{{a}}}"]
            conns.append((corridor, rid))
    lines.append("connections:")
    lines += [f"  - [{a}, {b}]" for a, b in conns]
    (HERE / "referring" / "alder_creek_school.yaml").write_text("\n".join(lines) + "\n")


if __name__ == "__main__":
    strip("northfield_campus.yaml", "northfield_campus",
          "Northfield University: a campus of 16 mapped places (buildings with long names and acronyms, numbered "
          "lots and rooms, a bus stop) along one central promenade.", "promenade", "central promenade", CAMPUS)
    strip("union_gateway.yaml", "union_gateway",
          "Union Gateway: a transit hub and mall of 16 mapped places (gates, numbered parking, shops with store "
          "numbers, a rail platform) along one central concourse.", "concourse", "central concourse", HUB)
    school()
