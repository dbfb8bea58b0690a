"""Writes the three blind3 world files (hand-chosen names, grid geometry). Run: python make_worlds.py"""
import json
import pathlib

HERE = pathlib.Path(__file__).resolve().parent


def q(s):
    return json.dumps(s)  # a JSON string is a valid YAML double-quoted scalar


def city(fname, name, desc, places):
    """16 places, 8 above and 8 below one free street that touches all of them."""
    assert len(places) == 16
    lines = [f"# {desc}", "# blind3 held-out world: long real-world-style names, one free street.",
             f"name: {name}", f"description: {q(desc)}", "bounds: [[0, 0], [64, 20]]", "start: street", "regions:",
             "  - id: street", "    name: street", "    kind: free", "    shape: {box: [[0, 8], [64, 12]]}"]
    for i, (rid, rname) in enumerate(places):
        col, row = i % 8, i // 8
        x0, y0 = col * 8, (12 if row == 0 else 0)
        lines += [f"  - id: {rid}", f"    name: {q(rname)}",
                  f"    shape: {{box: [[{x0}, {y0}], [{x0 + 8}, {y0 + 8}]]}}"]
    lines.append("connections:")
    lines += [f"  - [street, {rid}]" for rid, _ in places]
    (HERE / "patterns" / fname).write_text("\n".join(lines) + "\n")


RIVERSIDE = [
    ("ext_stay", "Extended Stay America - Riverside - Univ. Blvd."),
    ("pier_39", "Pier 39"),
    ("joes_crab", "Joe's Crab Shack, Harbor Point"),
    ("five_guys", "Five Guys"),
    ("sisters_bakery", "Sisters Bakery"),
    ("main_3rd", "Main St @ 3rd Ave"),
    ("commons_1920", "1920 Commons"),
    ("bed_bath", "Bed Bath & Beyond - Riverside Plaza"),
    ("ups_store", "The UPS Store #4471"),
    ("st_marys", "St. Mary's Medical Center - East Campus"),
    ("trader_joes", "Trader Joe's"),
    ("ac_hotel", "AC Hotel by Marriott Riverside/Downtown"),
    ("walgreens", "Walgreens Pharmacy - Harbor Rd."),
    ("library", "Riverside Public Library, Eastgate Branch"),
    ("dicks", "Dick's Sporting Goods"),
    ("harbor_pine", "Harbor Blvd. @ Pine St."),
]
EASTLAKE = [
    ("chick_fil_a", "Chick-fil-A - Eastlake Mall"),
    ("cvs", "CVS Pharmacy #2280, Lakeview Rd."),
    ("pho_24", "Pho 24"),
    ("sams_club", "Sam's Club - Eastlake"),
    ("ben_jerrys", "Ben & Jerry's"),
    ("lake_oak", "Lake Ave @ Oak St"),
    ("holiday_inn", "Holiday Inn Express & Suites - Eastlake - Airport Rd."),
    ("barnes_noble", "Barnes & Noble, Eastlake Mall"),
    ("five_points", "Five Points Station"),
    ("ymca", "YMCA - Eastlake Family Branch"),
    ("degrees_800", "800 Degrees Woodfired Kitchen"),
    ("st_johns", "St. John's Lutheran Church"),
    ("ace_hardware", "Ace Hardware / Eastlake Garden Center"),
    ("dr_patel", "Dr. Patel's Family Dentistry"),
    ("two_brothers", "Two Brothers Deli & Grill"),
    ("kroger", "Kroger Marketplace, 1150 Lake Ave."),
]

# clinic: (id, name, colour, size, type, owner, wing); top row then bottom row, 7 columns of 8 m
CLINIC_TOP = [
    ("office_kim", "Dr. Kim's office", "purple", "small", "office", "Dr. Kim", "west"),
    ("office_ruiz", "Dr. Ruiz's office", "purple", "small", "office", "Dr. Ruiz", "west"),
    ("consult_large", "consultation room", "orange", "large", "consultation room", None, "west"),
    ("reception", "reception", "beige", "large", "reception", None, "central"),
    ("exam_blue", "exam room", "blue", "small", "exam room", None, "east"),
    ("exam_yellow", "exam room", "yellow", "small", "exam room", None, "east"),
    ("xray", "X-ray room", "grey", "large", "imaging room", None, "east"),
]
CLINIC_BOTTOM = [
    ("staff_lounge", "staff lounge", "red", "medium", "break room", "staff", "west"),
    ("consult_small", "consultation room", "orange", "small", "consultation room", None, "west"),
    ("restroom_west", "restroom", "pink", "small", "restroom", None, "west"),
    ("waiting_room", "waiting room", "green", "large", "waiting room", None, "central"),
    ("restroom_east", "restroom", "pink", "small", "restroom", None, "east"),
    ("lab", "lab", "white", "medium", "laboratory", None, "east"),
    ("dispensary", "dispensary", "green", "small", "pharmacy", None, "east"),
]


def clinic():
    desc = ("A one-floor clinic: 14 rooms along a west and an east corridor; two exam rooms (blue / yellow), "
            "two consultation rooms (large / small), two restrooms (west / east wing), two purple offices "
            "(Dr. Kim's / Dr. Ruiz's), two green rooms.")
    lines = [f"# {desc}", "# blind3 held-out world for referring expressions.", "name: maplewood_clinic",
             f"description: {q(desc)}", "bounds: [[0, 0], [56, 20]]", "start: west_corridor", "regions:",
             "  - id: west_corridor", "    name: west corridor", "    kind: free",
             "    shape: {box: [[0, 8], [28, 12]]}", "    attributes: {wing: west}",
             "  - id: east_corridor", "    name: east corridor", "    kind: free",
             "    shape: {box: [[28, 8], [56, 12]]}", "    attributes: {wing: east}"]
    conns = [("west_corridor", "east_corridor")]
    for row, rooms in ((12, CLINIC_TOP), (0, CLINIC_BOTTOM)):
        for col, (rid, name, colour, size, typ, owner, wing) in enumerate(rooms):
            x0 = col * 8
            attrs = {"color": colour, "size": size, "type": typ, "wing": wing}
            if owner:
                attrs["owner"] = owner
            a = ", ".join(f"{k}: {q(v)}" for k, v in attrs.items())
            lines += [f"  - id: {rid}", f"    name: {q(name)}", f"    shape: {{box: [[{x0}, {row}], [{x0 + 8}, {row + 8}]]}}",
                      f"    attributes: {{{a}}}"]
            if x0 < 28:
                conns.append(("west_corridor", rid))
            if x0 + 8 > 28:
                conns.append(("east_corridor", rid))
    lines.append("connections:")
    lines += [f"  - [{a}, {b}]" for a, b in conns]
    (HERE / "referring" / "maplewood_clinic.yaml").write_text("\n".join(lines) + "\n")


if __name__ == "__main__":
    city("riverside_east.yaml", "riverside_east",
         "Riverside East: a city district of 16 mapped places (chains with branch suffixes, corners, digits) along one street.", RIVERSIDE)
    city("eastlake_village.yaml", "eastlake_village",
         "Eastlake Village: a city district of 16 mapped places (chains with branch suffixes, corners, digits) along one street.", EASTLAKE)
    clinic()
