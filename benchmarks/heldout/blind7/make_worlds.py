"""Writes the three blind7 world files (hand-chosen names, grid geometry as blind6). Run: python make_worlds.py"""
import json
import pathlib

HERE = pathlib.Path(__file__).resolve().parent


def q(s):
    return json.dumps(s)  # a JSON string is a valid YAML double-quoted scalar


def strip(fname, name, desc, free_id, free_name, places):
    """15 places, 8 above and 7 below one free connecting region that touches all of them. No attributes."""
    assert len(places) == 15
    lines = [f"# {desc}", "# blind7 held-out world: long real-world-style names, no attributes, one free connecting region.",
             f"name: {name}", f"description: {q(desc)}", "bounds: [[0, 0], [64, 20]]", f"start: {free_id}", "regions:",
             f"  - id: {free_id}", f"    name: {q(free_name)}", "    kind: free", "    shape: {box: [[0, 8], [64, 12]]}"]
    for i, (rid, rname) in enumerate(places):
        col, row = i % 8, i // 8
        x0, y0 = col * 8, (12 if row == 0 else 0)
        lines += [f"  - id: {rid}", f"    name: {q(rname)}", f"    shape: {{box: [[{x0}, {y0}], [{x0 + 8}, {y0 + 8}]]}}"]
    lines.append("connections:")
    lines += [f"  - [{free_id}, {rid}]" for rid, _ in places]
    (HERE / "patterns" / fname).write_text("\n".join(lines) + "\n")


# a distribution warehouse / factory floor, long industrial names (digits, parentheses, -, #, /, &, @, periods, commas, °)
WAREHOUSE = [
    ("dock_3", "Loading Dock 3 (North Apron)"),
    ("aisle_12b", "Pallet Racking Aisle 12-B"),
    ("forklift_bay_c", "Forklift Charging Bay - Zone C"),
    ("qc_lab", "Quality Control Lab Rm. 104"),
    ("shipping_office", "Outbound Shipping Office & Dispatch"),
    ("hazmat_cage", "Hazmat Storage Cage #2 (Flammables)"),
    ("cold_store", "Cold Storage Room -18°C / Freezer 1"),
    ("breakroom", "Employee Break Room & Lockers"),
    ("maintenance", "Maintenance Workshop - Bldg. 2"),
    ("packing_line", "Packing Line 4 (Conveyor Section)"),
    ("returns", "Returns Processing & Inspection Area"),
    ("mezzanine", "Mezzanine Pick Module, Level 2"),
    ("baler", "Cardboard Baler & Recycling Station"),
    ("gatehouse", "Security Gatehouse @ Truck Entrance"),
    ("weighbridge", "Truck Scale / Weighbridge No. 1"),
]
# a museum of natural history and art, long gallery names
MUSEUM = [
    ("mammals_hall", "The Hall of North American Mammals"),
    ("gallery_7", "Gallery 7: Dutch Golden Age"),
    ("cafe_vermeer", "Café Vermeer (Ground Floor)"),
    ("dinosaur_wing", "The Dinosaur Wing: Late Cretaceous"),
    ("gem_vault", "Gem & Mineral Vault (Hope Room)"),
    ("egypt_gallery", "Ancient Egypt Gallery - Tomb of Nebamun"),
    ("gallery_12", "Gallery 12: French Impressionists"),
    ("sculpture_court", "The Rodin Sculpture Court"),
    ("museum_shop", "Museum Shop & Bookstore"),
    ("planetarium", "Hayward Planetarium, Level B1"),
    ("cloakroom", "Coat Check / Cloakroom (Main Entrance)"),
    ("ocean_life", "Hall of Ocean Life & Blue Whale"),
    ("conservation", "Paintings Conservation Studio, Rm. 3.14"),
    ("discovery_room", "Discovery Room for Kids (Ages 3-8)"),
    ("auditorium", "Lecture Auditorium - The Hartley Theatre"),
]

# hotel, two floors: (id, name, colour, size, type, floor, owner, view)
ROOMS = [
    ("room_201", "Room 201", "teal", "small", "double room", "2", "Mr. Haddad", "courtyard"),
    ("room_202", "Room 202", "turquoise", "large", "double room", "2", "Ms. Ito", "street"),
    ("room_203", "Room 203", "ivory", "small", "single room", "2", None, "courtyard"),
    ("garden_suite", "Garden Suite", "maroon", "large", "suite", "2", "Dr. Kowalski", "garden"),
    ("linen_2", "linen room", "grey", "small", "linen room", "2", None, None),
    ("reading_lounge", "reading lounge", "green", "medium", "lounge", "2", None, "garden"),
    ("room_205", "Room 205", "cream", "medium", "double room", "2", "Mrs. Alvarez", "street"),
    ("room_301", "Room 301", "crimson", "small", "double room", "3", "Professor Lin", "courtyard"),
    ("room_302", "Room 302", "teal", "large", "double room", "3", "Mr. Haddad", "sea"),
    ("harbour_suite", "Harbour Suite", "navy", "large", "suite", "3", "Sir Edward Blake", "sea"),
    ("rooftop_suite", "Rooftop Suite", "gold", "large", "suite", "3", None, "sea"),
    ("linen_3", "linen room", "grey", "small", "linen room", "3", None, None),
    ("fitness_room", "fitness room", "black", "medium", "gym", "3", None, "street"),
    ("room_305", "Room 305", "lavender", "small", "single room", "3", "Ms. Ito", "courtyard"),
]


def hotel():
    desc = ("The Marlowe, a boutique hotel, floors 2 and 3: 14 rooms on a second-floor and a third-floor corridor "
            "joined by the lift lobby; two teal double rooms (small 201 on floor 2 / large 302 on floor 3, both Mr. "
            "Haddad's), a turquoise double (202), ivory single 203 vs cream double 205, maroon Garden Suite vs crimson "
            "Room 301, three large suites (maroon, navy, gold), two grey linen rooms (one per floor), two single rooms "
            "(ivory 203, lavender 305), two rooms of Ms. Ito (202, 305).")
    lines = [f"# {desc}", "# blind7 held-out world for referring expressions.", "name: marlowe_hotel",
             f"description: {q(desc)}", "bounds: [[0, 0], [72, 20]]", "start: lift_lobby", "regions:",
             "  - id: corridor_2", "    name: second-floor corridor", "    kind: free",
             "    shape: {box: [[0, 8], [32, 12]]}", "    attributes: {floor: \"2\"}",
             "  - id: lift_lobby", "    name: lift lobby", "    kind: free", "    shape: {box: [[32, 8], [40, 12]]}",
             "  - id: corridor_3", "    name: third-floor corridor", "    kind: free",
             "    shape: {box: [[40, 8], [72, 12]]}", "    attributes: {floor: \"3\"}"]
    conns = [("corridor_2", "lift_lobby"), ("lift_lobby", "corridor_3")]
    f2 = [r for r in ROOMS if r[5] == "2"]
    f3 = [r for r in ROOMS if r[5] == "3"]
    assert len(f2) == 7 and len(f3) == 7
    for x_off, corridor, rooms in ((0, "corridor_2", f2), (40, "corridor_3", f3)):
        for i, (rid, name, colour, size, typ, floor, owner, view) in enumerate(rooms):
            col, row = i % 4, i // 4
            x0, y0 = x_off + col * 8, (12 if row == 0 else 0)
            attrs = {"color": colour, "size": size, "type": typ, "floor": floor}
            if owner:
                attrs["owner"] = owner
            if view:
                attrs["view"] = view
            a = ", ".join(f"{k}: {q(v)}" for k, v in attrs.items())
            lines += [f"  - id: {rid}", f"    name: {q(name)}",
                      f"    shape: {{box: [[{x0}, {y0}], [{x0 + 8}, {y0 + 8}]]}}", f"    attributes: {{{a}}}"]
            conns.append((corridor, rid))
    lines.append("connections:")
    lines += [f"  - [{a}, {b}]" for a, b in conns]
    (HERE / "referring" / "marlowe_hotel.yaml").write_text("\n".join(lines) + "\n")


if __name__ == "__main__":
    strip("northgate_dc.yaml", "northgate_dc",
          "Northgate Distribution Center: a warehouse and light-assembly floor of 15 mapped work areas with long "
          "industrial names along the central transfer lane.", "transfer_lane", "Central Transfer Lane", WAREHOUSE)
    strip("whitcombe_museum.yaml", "whitcombe_museum",
          "The Whitcombe Museum of Natural History and Art: 15 galleries and visitor facilities with long names "
          "around the central rotunda.", "rotunda", "Central Rotunda", MUSEUM)
    hotel()
