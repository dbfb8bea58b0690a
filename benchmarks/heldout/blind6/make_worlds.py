"""Writes the three blind6 world files (hand-chosen names, grid geometry as blind5). Run: python make_worlds.py"""
import json
import pathlib

HERE = pathlib.Path(__file__).resolve().parent


def q(s):
    return json.dumps(s)  # a JSON string is a valid YAML double-quoted scalar


def strip(fname, name, desc, free_id, free_name, places):
    """16 places, 8 above and 8 below one free connecting region that touches all of them. No attributes."""
    assert len(places) == 16
    lines = [f"# {desc}", "# blind6 held-out world: real-world-style names, no attributes, one free connecting region.",
             f"name: {name}", f"description: {q(desc)}", "bounds: [[0, 0], [64, 20]]", f"start: {free_id}", "regions:",
             f"  - id: {free_id}", f"    name: {q(free_name)}", "    kind: free", "    shape: {box: [[0, 8], [64, 12]]}"]
    for i, (rid, rname) in enumerate(places):
        col, row = i % 8, i // 8
        x0, y0 = col * 8, (12 if row == 0 else 0)
        lines += [f"  - id: {rid}", f"    name: {q(rname)}", f"    shape: {{box: [[{x0}, {y0}], [{x0 + 8}, {y0 + 8}]]}}"]
    lines.append("connections:")
    lines += [f"  - [{free_id}, {rid}]" for rid, _ in places]
    (HERE / "patterns" / fname).write_text("\n".join(lines) + "\n")


# a city neighbourhood, OpenStreetMap-style names (digits, &, @, apostrophes, /, -, periods, commas)
CITY = [
    ("kwik_fuel", "Kwik Fuel #22 - Alder Rd."),
    ("three_sisters", "Three Sisters Bakery & Café"),
    ("bus_stop", "Alder Rd @ Pine Hollow Blvd (Stop 4417)"),
    ("lucky_seven", "Lucky 7 Laundromat, Unit B"),
    ("rosas", "Rosa's Taqueria / Tortilleria"),
    ("ps_118", "Fenwick Heights Elementary School - P.S. 118"),
    ("two_rivers_vet", "Two Rivers Veterinary Clinic, P.C."),
    ("oakmont", "The Oakmont Apartments @ 2400 Cedar Ave."),
    ("greenleaf", "Greenleaf Drugs & Sundries - Fenwick"),
    ("st_brendans", "St. Brendan's Church of the Holy Cross"),
    ("harbor_fcu", "Harbor Federal Credit Union - Cedar Ave. Branch"),
    ("hundred_oaks", "Hundred Oaks Park & Dog Run"),
    ("station_9", "Fenwick Fire Dept. Station No. 9"),
    ("dollar_mart", "Dollar-Mart, 5th & Cedar"),
    ("kings_boxing", "King's Boxing & Fitness, 2nd Fl."),
    ("pine_hollow_lib", "Pine Hollow Public Library - Fenwick Branch"),
]
# an airport terminal, long institutional names
AIRPORT = [
    ("gate_c14", "Gate C14 (Regional Jets)"),
    ("tsa_checkpoint", "TSA Security Checkpoint - Lanes 1-8"),
    ("baggage_claim", "Baggage Claim Carousel 5 / Oversize Items"),
    ("customs", "U.S. Customs & Border Protection - Arrivals Hall"),
    ("skyline_lounge", "Skyline Club Lounge (Members & First Class)"),
    ("lost_found", "Lost & Found Office, Level 2"),
    ("ground_transport", "Ground Transportation Center - Taxi & Rideshare"),
    ("duty_free", "Duty-Free Emporium, Concourse C"),
    ("aocc", "Airfield Operations Control Center (AOCC)"),
    ("first_aid", "First Aid Station & Medical Services"),
    ("nursing_room", "Nursing Mothers' Room (Pod 3)"),
    ("fuel_farm", "Aviation Fuel Farm - Tank Area 2"),
    ("cargo_4", "Cargo Building 4 - Freight Forwarding"),
    ("info_desk", "Visitor Information Desk, Departures Level"),
    ("food_court", "Sky Harbor Food Court"),
    ("rental_return", "Rental Car Return - Garage P3"),
]

# school floor: (id, name, colour, size, type, wing, owner)
ROOMS = [
    ("room_201", "Room 201", "teal", "large", "classroom", "east", "Ms. Patel"),
    ("room_202", "Room 202", "teal", "small", "classroom", "east", "Mr. Okoro"),
    ("room_203", "Room 203", "maroon", "medium", "classroom", "west", None),
    ("lab_a", "Lab A", "lime", "large", "science lab", "east", None),
    ("lab_b", "Lab B", "crimson", "large", "science lab", "west", None),
    ("art_studio", "art studio", "orange", "large", "art room", "west", None),
    ("hawthorne", "Hawthorne Reading Room", "beige", "large", "library", "west", None),
    ("the_nook", "The Nook", "mustard", "medium", "staff lounge", "east", None),
    ("studio_9", "Studio 9", "purple", "medium", "music room", "west", None),
    ("restroom_east", "restroom", "white", "small", "restroom", "east", None),
    ("restroom_west", "restroom", "white", "small", "restroom", "west", None),
    ("office_alvarez", "office", "navy", "small", "office", "west", "Dr. Alvarez"),
    ("office_chen", "office", "navy", "small", "office", "east", "Mr. Chen"),
    ("supply_closet", "supply closet", "grey", "small", "storage room", "east", None),
]


def school():
    desc = ("Birchwood Middle School, second floor: 14 rooms on an east and a west corridor joined by a central "
            "atrium; two teal classrooms (large 201 / small 202), two large science labs (lime A / crimson B), two "
            "small white restrooms (east / west), two small navy offices (Dr. Alvarez west / Mr. Chen east).")
    lines = [f"# {desc}", "# blind6 held-out world for referring expressions.", "name: birchwood_floor2",
             f"description: {q(desc)}", "bounds: [[0, 0], [72, 20]]", "start: atrium", "regions:",
             "  - id: west_corridor", "    name: west corridor", "    kind: free",
             "    shape: {box: [[0, 8], [32, 12]]}", "    attributes: {wing: west}",
             "  - id: atrium", "    name: atrium", "    kind: free", "    shape: {box: [[32, 8], [40, 12]]}",
             "  - id: east_corridor", "    name: east corridor", "    kind: free",
             "    shape: {box: [[40, 8], [72, 12]]}", "    attributes: {wing: east}"]
    conns = [("west_corridor", "atrium"), ("atrium", "east_corridor")]
    west = [r for r in ROOMS if r[5] == "west"]
    east = [r for r in ROOMS if r[5] == "east"]
    assert len(west) == 7 and len(east) == 7
    for x_off, corridor, rooms in ((0, "west_corridor", west), (40, "east_corridor", east)):
        for i, (rid, name, colour, size, typ, wing, owner) in enumerate(rooms):
            col, row = i % 4, i // 4
            x0, y0 = x_off + col * 8, (12 if row == 0 else 0)
            attrs = {"color": colour, "size": size, "type": typ, "wing": wing}
            if owner:
                attrs["owner"] = owner
            a = ", ".join(f"{k}: {q(v)}" for k, v in attrs.items())
            lines += [f"  - id: {rid}", f"    name: {q(name)}",
                      f"    shape: {{box: [[{x0}, {y0}], [{x0 + 8}, {y0 + 8}]]}}", f"    attributes: {{{a}}}"]
            conns.append((corridor, rid))
    lines.append("connections:")
    lines += [f"  - [{a}, {b}]" for a, b in conns]
    (HERE / "referring" / "birchwood_floor2.yaml").write_text("\n".join(lines) + "\n")


if __name__ == "__main__":
    strip("fenwick_heights.yaml", "fenwick_heights",
          "Fenwick Heights: a city neighbourhood of 16 mapped landmarks with OpenStreetMap-style names along Cedar "
          "Avenue.", "cedar_avenue", "Cedar Avenue", CITY)
    strip("lindqvist_terminal_c.yaml", "lindqvist_terminal_c",
          "Lindqvist International Airport, Terminal C: 16 mapped facilities with long institutional names along "
          "the concourse walkway.", "concourse_walkway", "concourse walkway", AIRPORT)
    school()
