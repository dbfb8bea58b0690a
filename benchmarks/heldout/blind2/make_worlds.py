"""Write the three blind worlds (hand-chosen names; boxes laid out along a street / hall)."""
import yaml, pathlib
HERE = pathlib.Path(__file__).resolve().parent

def district(name, desc, street, places, width_each=6):
    top, bottom = places[: (len(places) + 1) // 2], places[(len(places) + 1) // 2:]
    W = width_each * len(top)
    regs = [{"id": street[0], "name": street[1], "aliases": street[2], "kind": "free",
             "shape": {"box": [[0, 8], [W, 12]]}}]
    conns = []
    for row, (y0, y1) in ((top, (12, 20)), (bottom, (0, 8))):
        w = W / len(row)
        for i, (rid, nm, al) in enumerate(row):
            r = {"id": rid, "name": nm}
            if al:
                r["aliases"] = al
            r["shape"] = {"box": [[round(i * w, 3), y0], [round((i + 1) * w, 3), y1]]}
            regs.append(r)
            conns.append([street[0], rid])
    return {"name": name, "description": desc, "bounds": [[0, 0], [W, 20]], "start": street[0],
            "regions": regs, "connections": conns}

harbor = district(
    "harbor_heights", "A dense midtown block along Broadway: shops, a clinic, a church, a school and a station.",
    ("broadway", "Broadway", ["the street"]),
    [("stop_and_shop", "Stop & Shop", []),
     ("seventh_ave_w42", "7th Ave @ W 42nd St", ["7th and 42nd"]),
     ("dr_lee_dental", "Dr. Lee's Dental Clinic", []),
     ("omalleys_pub", "O'Malley's Pub & Grill", []),
     ("st_marys_church", "St. Mary's Church", []),
     ("cvs_fifth_st", "CVS Pharmacy - 5th St.", []),
     ("ps_118", "P.S. 118 Elementary School", []),
     ("hudson_station", "Hudson Yards Station - Platform 2", []),
     ("fitness_24h", "24-Hour Fitness", []),
     ("home_depot_canal", "The Home Depot @ Canal St.", []),
     ("marriott_downtown", "Courtyard by Marriott, Downtown", []),
     ("bens_bagels", "Ben's Bagels & Co.", [])])

maple = district(
    "maple_grove", "A suburban main street along Maple Avenue: a bank, groceries, a post office, fast food and city offices.",
    ("maple_avenue", "Maple Avenue", ["Maple Ave."]),
    [("trader_joes", "Trader Joe's", []),
     ("main_at_3rd", "Main St @ 3rd Ave", []),
     ("wells_fargo_maple", "Wells Fargo Bank - Maple Branch", []),
     ("kaiser_urgent_care", "Kaiser Permanente Urgent Care", []),
     ("att_store", "AT&T Store", []),
     ("lowes", "Lowe's Home Improvement", []),
     ("elm_post_office", "Elm St. Post Office", []),
     ("mcdonalds_1022", "McDonald's #1022", []),
     ("whole_foods_elm", "Whole Foods Market, Elm Plaza", []),
     ("dunkin", "Dunkin' Donuts", []),
     ("dr_patel_eye", "Dr. Patel's Eye Care", []),
     ("city_hall_annex", "Building 7 - City Hall Annex", []),
     ("h_and_m", "H&M", [])])

for w, d in ((harbor, "patterns"), (maple, "patterns")):
    p = HERE / d / f"{w['name']}.yaml"
    p.write_text("# Blind held-out world (blind2), mission-pattern commands.\n" + yaml.safe_dump(w, sort_keys=False, allow_unicode=True))

# --- referring: a two-floor home --------------------------------------------------------------
def room(rid, name, box, aliases=None, kind=None, **attrs):
    r = {"id": rid, "name": name}
    if aliases:
        r["aliases"] = aliases
    if kind:
        r["kind"] = kind
    r["shape"] = {"box": box}
    if attrs:
        r["attributes"] = attrs
    return r

home = {"name": "willow_cottage",
        "description": "A two-floor family home: the ground floor around a hall, the upper floor around a landing reached by the stairs.",
        "bounds": [[0, 0], [40, 12]], "start": "hall",
        "regions": [
            room("hall", "hall", [[0, 5], [20, 7]], ["entrance hall"], "free", floor="ground"),
            room("landing", "landing", [[20, 5], [40, 7]], ["upstairs landing"], "free", floor="upper"),
            room("kitchen", "kitchen", [[0, 0], [7, 5]], type="kitchen", color="white", size="medium", floor="ground"),
            room("dining_room", "dining room", [[7, 0], [13, 5]], type="dining room", color="orange", size="medium", floor="ground"),
            room("laundry_room", "laundry room", [[13, 0], [20, 5]], type="laundry room", color="grey", size="small", floor="ground"),
            room("living_room", "living room", [[0, 7], [8, 12]], type="living room", color="beige", size="large", floor="ground"),
            room("study", "study", [[8, 7], [14, 12]], type="study", color="brown", size="small", owner="Tom", floor="ground"),
            room("playroom", "playroom", [[14, 7], [20, 12]], type="playroom", color="yellow", size="medium", floor="ground"),
            room("bedroom_1", "bedroom", [[20, 0], [28, 5]], type="bedroom", color="green", size="large", owner="Ana", floor="upper"),
            room("bathroom_1", "bathroom", [[28, 0], [32, 5]], type="bathroom", color="blue", size="small", floor="upper"),
            room("bathroom_2", "bathroom", [[32, 0], [36, 5]], type="bathroom", color="yellow", size="small", floor="upper"),
            room("home_office", "home office", [[36, 0], [40, 5]], type="office", color="red", size="small", owner="Tom", floor="upper"),
            room("bedroom_2", "bedroom", [[20, 7], [27, 12]], type="bedroom", color="pink", size="small", owner="Leo", floor="upper"),
            room("guest_room", "guest room", [[27, 7], [34, 12]], type="guest room", color="blue", size="medium", floor="upper"),
            room("music_room", "music room", [[34, 7], [40, 12]], type="music room", color="purple", size="small", owner="Mia", floor="upper"),
        ],
        "connections": [["hall", "landing"]] + [["hall", r] for r in ("kitchen", "dining_room", "laundry_room", "living_room", "study", "playroom")]
                       + [["landing", r] for r in ("bedroom_1", "bathroom_1", "bathroom_2", "home_office", "bedroom_2", "guest_room", "music_room")]}
(HERE / "referring" / "willow_cottage.yaml").write_text("# Blind held-out world (blind2), referring expressions.\n" + yaml.safe_dump(home, sort_keys=False, allow_unicode=True))
