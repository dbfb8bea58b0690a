"""Writes the three blind5 world files (hand-chosen names, grid geometry). Run: python make_worlds.py"""
import json
import pathlib

HERE = pathlib.Path(__file__).resolve().parent
# The coordinator turned the downtown types off so that "the hotel" must be understood from the names alone, as on
# maps of real landmarks; set True to give the map its categories (the gold does not change).
WITH_TYPES = False


def q(s):
    return json.dumps(s)  # a JSON string is a valid YAML double-quoted scalar


def strip(fname, name, desc, free_id, free_name, places):
    """16 places, 8 above and 8 below one free connecting region that touches all of them.
    places: (id, name) or (id, name, type); a type becomes `attributes: {type: ...}` (a map category, as a
    mapping service would give it)."""
    assert len(places) == 16
    lines = [f"# {desc}", "# blind5 held-out world: real-world-style names, one free connecting region.",
             f"name: {name}", f"description: {q(desc)}", "bounds: [[0, 0], [64, 20]]", f"start: {free_id}", "regions:",
             f"  - id: {free_id}", f"    name: {free_name}", "    kind: free", "    shape: {box: [[0, 8], [64, 12]]}"]
    for i, (rid, rname, *typ) in enumerate(places):
        col, row = i % 8, i // 8
        x0, y0 = col * 8, (12 if row == 0 else 0)
        lines += [f"  - id: {rid}", f"    name: {q(rname)}",
                  f"    shape: {{box: [[{x0}, {y0}], [{x0 + 8}, {y0 + 8}]]}}"]
        if typ and WITH_TYPES:
            lines.append(f"    attributes: {{type: {q(typ[0])}}}")
    lines.append("connections:")
    lines += [f"  - [{free_id}, {rid}]" for rid, *_ in places]
    (HERE / "patterns" / fname).write_text("\n".join(lines) + "\n")


# downtown: brand / proper names that do not contain the kind; the kind is the map category (type attribute)
DOWNTOWN = [
    ("holiday_inn", "Holiday Inn Express & Suites Downtown", "hotel"),
    ("wells_fargo", "Wells Fargo ATM - 5th & Mission", "bank"),
    ("walgreens", "Walgreens #4410", "pharmacy"),
    ("blue_bottle", "Blue Bottle (Mint Plaza)", "cafe"),
    ("chipotle", "Chipotle #1187", "restaurant"),
    ("amc_metreon", "AMC Metreon 16", "cinema"),
    ("home_depot", "The Home Depot, Store 6218", "hardware store"),
    ("trader_joes", "Trader Joe's #236", "grocery store"),
    ("fedex_office", "FedEx Office #0172", "print shop"),
    ("st_marys", "St. Mary's Medical Center", "hospital"),
    ("usps_rincon", "USPS - Rincon Finance Station", "post office"),
    ("engine_13", "SFFD Engine Co. 13", "fire station"),
    ("okafor_branch", "Lillian Okafor Branch", "library"),
    ("equinox", "Equinox Sports Club Downtown", "gym"),
    ("impark_118", "Impark #118 (Mission & 4th)", "parking"),
    ("barnes_noble", "Barnes & Noble - Yerba Buena", "bookstore"),
]
# hospital: long institutional names (no attributes, like blind4)
HOSPITAL = [
    ("cath_lab", "Cardiac Catheterization Lab (2 West)"),
    ("emergency", "Emergency Department - Ambulance Bay"),
    ("pharmacy", "Inpatient Pharmacy, Basement Level B1"),
    ("mri_suite", "Diagnostic Imaging - MRI Suite 3"),
    ("nicu", "Neonatal Intensive Care Unit (NICU), 4 East"),
    ("pacu", "Post-Anesthesia Care Unit (PACU)"),
    ("cafeteria", "Garden Terrace Cafeteria"),
    ("loading_dock", "Building 7 - Loading Dock C"),
    ("chapel", "Interfaith Chapel & Meditation Room"),
    ("blood_bank", "Blood Bank / Transfusion Services"),
    ("specimen_lab", "Clinical Laboratory - Specimen Receiving (Rm 1180)"),
    ("sterile_processing", "Central Sterile Processing (SPD)"),
    ("magnolia", "Conference Room Magnolia (Admin Wing 3F)"),
    ("gift_shop", "Auxiliary Gift Shop"),
    ("helipad", "Rooftop Helipad - Tower B"),
    ("dialysis", "Outpatient Dialysis Center, Suite 210"),
]

# home: (id, name, colour, size, type, owner); ground floor west of the stairs, second floor east of them.
GROUND = [
    ("kitchen", "kitchen", "yellow", "large", "kitchen", None),
    ("living_room", "living room", "red", "large", "living room", None),
    ("dining_room", "dining room", "brown", "medium", "dining room", None),
    ("bathroom_ground", "bathroom", "white", "small", "bathroom", None),
    ("office_ana", "office", "blue", "small", "office", "Ana"),
    ("office_ben", "office", "blue", "small", "office", "Ben"),
    ("laundry_room", "laundry room", "grey", "small", "laundry room", None),
]
SECOND = [
    ("master_bedroom", "master bedroom", "green", "large", "bedroom", None),
    ("guest_bedroom", "guest bedroom", "green", "medium", "bedroom", None),
    ("mia_bedroom", "bedroom", "pink", "small", "bedroom", "Mia"),
    ("bathroom_upper", "bathroom", "white", "small", "bathroom", None),
    ("study", "study", "purple", "medium", "study", "Leo"),
    ("playroom", "playroom", "orange", "medium", "playroom", None),
    ("storage_room", "storage room", "grey", "small", "storage room", None),
]


def home():
    desc = ("A two-floor family home: 14 rooms along a ground-floor hallway and an upstairs landing joined by the "
            "stairs; two small white bathrooms (ground / upstairs), two small blue offices (Ana's / Ben's), two green "
            "bedrooms (large master / medium guest), two small grey rooms (laundry downstairs / storage upstairs).")
    lines = [f"# {desc}", "# blind5 held-out world for referring expressions.", "name: maple_row_house",
             f"description: {q(desc)}", "bounds: [[0, 0], [72, 20]]", "start: hallway", "regions:",
             "  - id: hallway", "    name: hallway", "    kind: free",
             "    shape: {box: [[0, 8], [32, 12]]}", "    attributes: {floor: ground}",
             "  - id: stairs", "    name: stairs", "    kind: free",
             "    shape: {box: [[32, 8], [40, 12]]}",
             "  - id: landing", "    name: landing", "    kind: free",
             "    shape: {box: [[40, 8], [72, 12]]}", "    attributes: {floor: second}"]
    conns = [("hallway", "stairs"), ("stairs", "landing")]
    for floor, x_off, corridor, rooms in (("ground", 0, "hallway", GROUND), ("second", 40, "landing", SECOND)):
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
    (HERE / "referring" / "maple_row_house.yaml").write_text("\n".join(lines) + "\n")


if __name__ == "__main__":
    strip("yerba_buena_block.yaml", "yerba_buena_block",
          "Yerba Buena block: a downtown city block of 16 mapped places with brand and proper names (hotel, ATM, "
          "pharmacy, cafe, cinema, shops, hospital, post office, fire station, library, gym, parking) along Market "
          "Street.", "market_street", "Market Street", DOWNTOWN)
    strip("st_agnes_medical.yaml", "st_agnes_medical",
          "St. Agnes Regional Medical Center: 16 mapped departments and rooms with long institutional names "
          "(wings, suites, room numbers, acronyms) along one main corridor.", "main_corridor", "main corridor",
          HOSPITAL)
    home()
