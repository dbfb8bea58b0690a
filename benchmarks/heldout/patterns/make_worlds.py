"""Writes the three held-out pattern worlds (long real-world-style proper names)."""
import yaml, pathlib

HERE = pathlib.Path(__file__).parent

WORLDS = {
    "riverside_district": dict(
        description="A riverside downtown block: a hotel, a hospital, shops and a station along Commerce Street.",
        street=("commerce_street", "Commerce Street", ["Commerce St."]),
        places=[
            ("grand_union_hotel", "Grand Union Hotel & Suites - Riverside", ["Grand Union Hotel"]),
            ("st_agnes_hospital", "St. Agnes Children's Hospital", ["Saint Agnes Children's Hospital"]),
            ("seventh_ave_kessler", "7th Ave @ Kessler Blvd", ["7th Avenue and Kessler Boulevard"]),
            ("papa_lous_pizza", "Papa Lou's Pizza & Wings", []),
            ("riverside_library", "Riverside Public Library - Branch No. 4", []),
            ("three_sisters_bakery", "The Three Sisters Bakery", []),
            ("harbor_point_apartments", "Harbor Point Apartments", []),
            ("marquette_tower", "1200 Marquette Tower", []),
            ("union_station", "Union Station / Platform 2", []),
            ("kwik_fill", "Kwik-Fill Gas & Go #118", []),
            ("okafor_dental", "Dr. Okafor's Dental Clinic", []),
        ],
        extra=[("papa_lous_pizza", "riverside_library")],
    ),
    "college_town": dict(
        description="Main St. of a small college town, shops and services on both sides of the street.",
        street=("main_street", "Main St.", ["Main Street"]),
        places=[
            ("ben_jerrys", "Ben & Jerry's - College Ave.", []),
            ("hillcrest_grill", "Hillcrest Sports Bar & Grill", []),
            ("westgate_food_court", "Westgate Mall Food Court", []),
            ("maple_fifth_garage", "Maple & 5th Parking Garage", []),
            ("st_judes_church", "St. Jude's Episcopal Church", []),
            ("two_brothers_hardware", "Two Brothers Hardware", []),
            ("comfort_inn", "Comfort Inn & Suites - Airport Rd.", []),
            ("laundromat_22nd", "22nd Street Laundromat", []),
            ("blue_heron_books", "Blue Heron Books/Cafe", []),
            ("omalleys_pub", "O'Malley's Irish Pub", []),
            ("jefferson_school", "Jefferson Middle School", []),
            ("fire_station_9", "Fire Station No. 9", []),
        ],
        extra=[("jefferson_school", "fire_station_9")],
    ),
    "waterfront": dict(
        description="A harbour waterfront: piers, a hotel, a market and the ferry terminal along the promenade.",
        street=("promenade", "Waterfront Promenade", ["the boardwalk"]),
        places=[
            ("pier39_seafood", "Pier 39 Seafood Co.", []),
            ("harborview_marriott", "Harborview Marriott - Downtown", []),
            ("dunkin_fulton", "Dunkin' @ Fulton Ave", []),
            ("walgreens_4021", "Walgreens #4021", []),
            ("lofts_88_water", "The Lofts at 88 Water St.", []),
            ("farmers_market", "Bayside Farmers' Market", []),
            ("post_office", "U.S. Post Office - Station B", []),
            ("cemetery", "Saints Peter & Paul Cemetery", []),
            ("ferry_terminal", "Ferry Terminal Gate 3/4", []),
            ("golden_dragon", "Golden Dragon Noodles", []),
        ],
        extra=[("pier39_seafood", "harborview_marriott")],
    ),
}

for wname, w in WORLDS.items():
    places = w["places"]
    top = places[: (len(places) + 1) // 2]
    bottom = places[(len(places) + 1) // 2:]
    width = 6 * max(len(top), len(bottom))
    sid, sname, salias = w["street"]
    regions = [dict(id=sid, name=sname, aliases=salias, kind="free",
                    shape={"box": [[0, 8], [width, 12]]})]
    pos = {}
    for i, (pid, name, aliases) in enumerate(top):
        pos[pid] = ("top", i)
        r = dict(id=pid, name=name, shape={"box": [[6 * i, 12], [6 * i + 6, 20]]})
        if aliases:
            r["aliases"] = aliases
        regions.append(r)
    for i, (pid, name, aliases) in enumerate(bottom):
        pos[pid] = ("bottom", i)
        r = dict(id=pid, name=name, shape={"box": [[6 * i, 0], [6 * i + 6, 8]]})
        if aliases:
            r["aliases"] = aliases
        regions.append(r)
    conns = [[sid, p[0]] for p in places]
    for a, b in w["extra"]:
        (sa, ia), (sb, ib) = pos[a], pos[b]
        assert sa == sb and abs(ia - ib) == 1, (a, b)
        conns.append([a, b])
    doc = dict(name=wname, description=w["description"], bounds=[[0, 0], [width, 20]],
               start=sid, regions=regions, connections=conns)
    (HERE / f"{wname}.yaml").write_text(
        f"# Held-out world for mission-pattern commands (written blind).\n"
        + yaml.safe_dump(doc, sort_keys=False, allow_unicode=True, width=120))
    print(wname, len(regions), "regions")
