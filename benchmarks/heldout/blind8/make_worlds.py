"""Writes the three blind8 world files (hand-chosen names, grid geometry as blind7). Run: python make_worlds.py"""
import json
import pathlib

HERE = pathlib.Path(__file__).resolve().parent


def q(s):
    return json.dumps(s)  # a JSON string is a valid YAML double-quoted scalar


def strip(fname, name, desc, free_id, free_name, places):
    """15 places, 8 above and 7 below one free connecting region that touches all of them. No attributes."""
    assert len(places) == 15
    lines = [f"# {desc}", "# blind8 held-out world: long real-world-style names, no attributes, one free connecting region.",
             f"name: {name}", f"description: {q(desc)}", "bounds: [[0, 0], [64, 20]]", f"start: {free_id}", "regions:",
             f"  - id: {free_id}", f"    name: {q(free_name)}", "    kind: free", "    shape: {box: [[0, 8], [64, 12]]}"]
    for i, (rid, rname) in enumerate(places):
        col, row = i % 8, i // 8
        x0, y0 = col * 8, (12 if row == 0 else 0)
        lines += [f"  - id: {rid}", f"    name: {q(rname)}", f"    shape: {{box: [[{x0}, {y0}], [{x0 + 8}, {y0 + 8}]]}}"]
    lines.append("connections:")
    lines += [f"  - [{free_id}, {rid}]" for rid, _ in places]
    (HERE / "patterns" / fname).write_text("\n".join(lines) + "\n")


# a mountain resort inside a national park: trails, lodges, lifts, overlooks (apostrophes, #, -, parentheses, digits, commas)
RESORT = [
    ("lodge", "Eagle's Nest Lodge (Elev. 2,450 m)"),
    ("gondola", "Gondola Base Station #1"),
    ("chairlift", "Chairlift 4 - Blue Ridge Express"),
    ("falls_trail", "Bridal Veil Falls Trailhead (Trail #12)"),
    ("overlook", "Hawk's Point Overlook"),
    ("ranger_station", "Ranger Station & Visitor Center"),
    ("campground", "Loop C Campground (Sites 30-58)"),
    ("hot_springs", "Moose Creek Hot Springs"),
    ("ski_school", "Snowflake Ski School & Rentals"),
    ("patrol_hut", "Ski Patrol First-Aid Hut"),
    ("boat_launch", "Lake Wapiti Boat Launch"),
    ("fire_tower", "Old Fire Lookout Tower (1934)"),
    ("bakery", "Timberline Café & Bakery"),
    ("ridge_trail", "Summit Ridge Trail - Mile 3 Marker"),
    ("parking", "Day-Use Parking (Lot P2)"),
]
# a two-level shopping mall (&, apostrophes, digits, Level 1/2 qualifiers)
MALL = [
    ("barnes", "Barnes & Noble, Level 2"),
    ("food_court", "Food Court - Level 2"),
    ("claires", "Claire's Accessories (Level 1)"),
    ("apple_store", "Apple Store - Level 1"),
    ("forever_21", "Forever 21, Level 1"),
    ("bath_body", "Bath & Body Works (Level 2)"),
    ("dicks", "Dick's Sporting Goods - Level 1"),
    ("gamestop", "GameStop #4417 (Level 2)"),
    ("cinema", "AMC Galleria 12 Cinemas, Level 2"),
    ("restrooms", "Family Restrooms (Level 1, near Entrance B)"),
    ("auntie_annes", "Auntie Anne's Pretzels - Level 1"),
    ("guest_services", "Guest Services & Lost and Found"),
    ("sephora", "Sephora (Level 2)"),
    ("ben_jerrys", "Ben & Jerry's Scoop Shop, Level 1"),
    ("play_area", "Kids' Play Area - Level 1"),
]

# coworking office, two floors: (id, name, colour, size, type, floor, owner)
ROOMS = [
    ("kitchenette", "kitchenette", "yellow", "small", "kitchen", "1", None),
    ("phone_booth_1", "phone booth 1", "orange", "small", "phone booth", "1", None),
    ("huddle_fern", "Huddle Room Fern", "green", "small", "meeting room", "1", "Design team"),
    ("boardroom", "Boardroom", "navy", "large", "meeting room", "1", "Leadership team"),
    ("studio_a", "Open Studio A", "white", "large", "open workspace", "1", "Design team"),
    ("office_104", "Office 104", "teal", "small", "private office", "1", "Priya Nair"),
    ("quiet_room", "quiet room", "lavender", "medium", "focus room", "1", None),
    ("cafe_bar", "café bar", "red", "medium", "kitchen", "2", None),
    ("phone_booth_2", "phone booth 2", "lime", "small", "phone booth", "2", None),
    ("huddle_birch", "Huddle Room Birch", "beige", "small", "meeting room", "2", "Sales team"),
    ("summit_room", "Conference Room Summit", "maroon", "large", "meeting room", "2", None),
    ("studio_b", "Open Studio B", "grey", "large", "open workspace", "2", "Engineering team"),
    ("office_201", "Office 201", "teal", "small", "private office", "2", "Marcus Bell"),
    ("lounge", "members' lounge", "pink", "large", "lounge", "2", None),
]


def cowork():
    desc = ("Hatchery Cowork, floors 1 and 2: 14 rooms on a floor-1 and a floor-2 "
            "corridor joined by the stair and lift lobby; two kitchens (small yellow kitchenette on floor 1, "
            "medium red café bar on floor 2), two phone booths (orange 1 / lime 2), four meeting rooms (small green "
            "Huddle Room Fern and large navy Boardroom on floor 1, small beige Huddle Room Birch and large maroon "
            "Conference Room Summit on floor 2), two large open studios (white A / grey B), two small teal private "
            "offices (104 Priya Nair / 201 Marcus Bell), a lavender quiet room, a large pink members' lounge; the "
            "Design team has two rooms (Fern, Studio A).")
    lines = [f"# {desc}", "# blind8 held-out world for referring expressions.", "name: hatchery_cowork",
             f"description: {q(desc)}", "bounds: [[0, 0], [72, 20]]", "start: stair_lobby", "regions:",
             "  - id: corridor_1", "    name: floor 1 corridor", "    kind: free",
             "    shape: {box: [[0, 8], [32, 12]]}", "    attributes: {floor: \"1\"}",
             "  - id: stair_lobby", "    name: stair and lift lobby", "    kind: free", "    shape: {box: [[32, 8], [40, 12]]}",
             "  - id: corridor_2", "    name: floor 2 corridor", "    kind: free",
             "    shape: {box: [[40, 8], [72, 12]]}", "    attributes: {floor: \"2\"}"]
    conns = [("corridor_1", "stair_lobby"), ("stair_lobby", "corridor_2")]
    f1 = [r for r in ROOMS if r[5] == "1"]
    f2 = [r for r in ROOMS if r[5] == "2"]
    assert len(f1) == 7 and len(f2) == 7
    for x_off, corridor, rooms in ((0, "corridor_1", f1), (40, "corridor_2", f2)):
        for i, (rid, name, colour, size, typ, floor, owner) in enumerate(rooms):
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
    (HERE / "referring" / "hatchery_cowork.yaml").write_text("\n".join(lines) + "\n")


if __name__ == "__main__":
    strip("tamarack_peaks.yaml", "tamarack_peaks",
          "Tamarack Peaks Mountain Resort, inside a national park: 15 mapped trailheads, lodges, lifts, overlooks "
          "and facilities with long names around the Village Commons, a free central plaza and path.",
          "village_commons", "Village Commons", RESORT)
    strip("crestview_galleria.yaml", "crestview_galleria",
          "Crestview Galleria, a two-level shopping mall: 15 stores and facilities on Levels 1 and 2 along the "
          "Grand Concourse, a free concourse with escalators touching all of them.",
          "concourse", "Grand Concourse & Escalators", MALL)
    cowork()
