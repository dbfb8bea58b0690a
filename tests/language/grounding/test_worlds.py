"""Grounding on maps built here: the same sentence resolved on one map and ambiguous on another, and
names, numbers, owners and attributes nobody wrote into the example worlds."""

from __future__ import annotations

from typing import Any

import pytest

from clarinav.language import describe, ground
from clarinav.world import grid_world, world_from_dict


def row_world(rooms: list[dict[str, Any]]) -> Any:
    """Rooms in a row of 4x4 boxes above a free corridor that connects them all."""
    regions = [{"shape": {"box": [[4 * i, 4], [4 * i + 4, 8]]}, **room} for i, room in enumerate(rooms)]
    regions.append(
        {"id": "corridor", "name": "corridor", "kind": "free", "shape": {"box": [[0, 0], [4 * len(rooms), 4]]}}
    )
    return world_from_dict(
        {
            "name": "row",
            "bounds": [[0, 0], [4 * len(rooms), 8]],
            "start": "corridor",
            "regions": regions,
            "connections": [["corridor", r["id"]] for r in rooms],
        }
    )


def office(meeting_rooms: int):
    rooms: list[dict[str, Any]] = [
        {"id": "kitchen", "name": "kitchen", "attributes": {"type": "kitchen"}},
        {"id": "lab", "name": "lab", "aliases": ["laboratory"], "attributes": {"type": "lab"}},
    ]
    for i in range(meeting_rooms):
        rooms.append(
            {
                "id": f"meeting_{'ab'[i]}",
                "name": f"meeting room {'AB'[i]}",
                "attributes": {"type": "meeting room", "size": ("large", "small")[i], "colour": ("teal", "yellow")[i]},
            }
        )
    return row_world(rooms)


def statuses(text: str, world) -> list[tuple[str, tuple[str, ...]]]:
    return [(m.status, m.candidates) for m in ground(text, world).mentions]


@pytest.mark.parametrize("text", ["go to the meeting room", "Go to the Meeting Room, please."])
def test_same_sentence_resolved_with_one_meeting_room_and_ambiguous_with_two(text):
    assert statuses(text, office(1)) == [("resolved", ("meeting_a",))]
    assert statuses(text, office(2)) == [("ambiguous", ("meeting_a", "meeting_b"))]


def test_attributes_tell_apart_the_two_meeting_rooms():
    two = office(2)
    assert statuses("go to the teal meeting room", two) == [("resolved", ("meeting_a",))]
    assert statuses("go to the yellow room", two) == [("resolved", ("meeting_b",))]
    assert statuses("go to the bigger meeting room", two) == [("resolved", ("meeting_a",))]
    assert statuses("go to the tiny one", two) == [("resolved", ("meeting_b",))]
    assert statuses("go to the purple meeting room", two)[0][0] == "unknown"
    assert statuses("go to both meeting rooms", two) == [("collective", ("meeting_a", "meeting_b"))]
    assert statuses("go to both meeting rooms", office(1)) == [("resolved", ("meeting_a",))]


def test_numbered_rooms_and_wards():
    world = row_world(
        [
            {"id": "room_101", "name": "room 101"},
            {"id": "room_102", "name": "room 102"},
            {"id": "ward_2", "name": "ward 2", "attributes": {"type": "ward"}},
            {"id": "ward_3", "name": "Ward 3", "attributes": {"type": "ward"}},
        ]
    )
    assert statuses("go to room 101 then room 102", world) == [("resolved", ("room_101",)), ("resolved", ("room_102",))]
    assert statuses("go to ward two", world) == [("resolved", ("ward_2",))]
    assert statuses("visit the wards", world) == [("collective", ("ward_2", "ward_3"))]
    assert statuses("go to the ward", world) == [("ambiguous", ("ward_2", "ward_3"))]
    assert statuses("go to room 103", world)[0][0] == "unknown"


def test_owners_possessives_and_of_phrases():
    world = row_world(
        [
            {"id": "office_1", "name": "office 1", "attributes": {"type": "office", "owner": "Carla"}},
            {"id": "office_2", "name": "office 2", "attributes": {"type": "office", "owner": "Dmitri"}},
            {"id": "pantry", "name": "pantry"},
        ]
    )
    assert statuses("go to Carla's office", world) == [("resolved", ("office_1",))]
    assert statuses("go to the office of Dmitri", world) == [("resolved", ("office_2",))]
    assert statuses("go to the offices", world) == [("collective", ("office_1", "office_2"))]
    assert statuses("go to an office", world) == [("any", ("office_1", "office_2"))]
    mention = ground("go to my office and then to the pantry", world).mentions
    assert [(m.status, m.preference_key) for m in mention] == [("preference", "my office"), ("resolved", None)]


def test_aliases_types_and_typos_on_an_unseen_map():
    world = row_world(
        [
            {"id": "infirmary", "name": "infirmary", "aliases": ["sick bay"], "attributes": {"type": "clinic"}},
            {"id": "mess", "name": "mess hall", "aliases": ["canteen"], "attributes": {"type": "dining room"}},
            {"id": "armoury", "name": "armoury", "attributes": {"colour": "grey", "locked": True}},
        ]
    )
    assert statuses("report to the sick bay", world) == [("resolved", ("infirmary",))]
    assert statuses("meet me in the canteen", world) == [("resolved", ("mess",))]
    assert statuses("go to the infirmry", world) == [("resolved", ("infirmary",))]
    assert statuses("go to the dining room", world) == [("resolved", ("mess",))]
    assert statuses("go to the gray room", world) == [("resolved", ("armoury",))]
    assert statuses("go to the locked room", world) == [("resolved", ("armoury",))]
    assert statuses("go to the clinic", world) == [("resolved", ("infirmary",))]
    assert statuses("go to the gym", world) == [("unknown", ())]


def test_id_words_name_a_region():
    world = grid_world(2, 2)
    assert statuses("go to cell 1 0 then r0_c1", world) == [("resolved", ("r1_c0",)), ("resolved", ("r0_c1",))]


def test_a_free_region_is_not_a_room():
    world = row_world([{"id": "den", "name": "den"}])
    assert statuses("go to the room", world) == [("resolved", ("den",))]
    assert statuses("go along the corridor", world) == [("resolved", ("corridor",))]


def hospital():
    return row_world(
        [
            {"id": "ward_1", "name": "Ward 1", "attributes": {"type": "ward", "floor": 1}},
            {"id": "ward_2", "name": "Ward 2", "attributes": {"type": "ward", "floor": 2}},
            {"id": "icu", "name": "ICU", "aliases": ["intensive care unit"]},
            {"id": "nurse_station", "name": "nurses' station"},
            {
                "id": "smith_office",
                "name": "Dr. Smith's office",
                "attributes": {"type": "office", "owner": "Dr. Smith"},
            },
            {"id": "jones_office", "name": "Dr Jones's office", "attributes": {"type": "office"}},
        ]
    )


def test_hospital_names_titles_and_floors():
    world = hospital()
    assert statuses("take the meds to the ICU then to ward two", world) == [
        ("resolved", ("icu",)),
        ("resolved", ("ward_2",)),
    ]
    assert statuses("go to the nurse station", world) == [("resolved", ("nurse_station",))]
    assert statuses("go to the office of Dr. Jones", world) == [("resolved", ("jones_office",))]
    assert statuses("go to Dr. Smith's office.", world) == [("resolved", ("smith_office",))]
    assert statuses("go to the ward on floor 2", world) == [("resolved", ("ward_2",))]
    assert statuses("go to the ward on the first floor", world) == [("resolved", ("ward_1",))]
    assert statuses("go to the ward on floor 3", world)[0][0] == "unknown"
    assert [m.text for m in ground("go to the ward on the first floor", world).mentions] == [
        "the ward on the first floor"
    ]


def test_a_generic_noun_the_map_uses_names_only_those_regions():
    world = row_world(
        [
            {"id": "zone_a", "name": "zone A", "attributes": {"type": "storage zone"}},
            {"id": "zone_b", "name": "zone B", "attributes": {"type": "storage zone"}},
            {"id": "dock", "name": "loading dock"},
        ]
    )
    assert statuses("go to the zone", world) == [("ambiguous", ("zone_a", "zone_b"))]
    assert statuses("go to the area", world) == [("ambiguous", ("zone_a", "zone_b", "dock"))]
    assert statuses("go to the room", world) == [("ambiguous", ("zone_a", "zone_b", "dock"))]
    assert statuses("go to zone b and then the loading dock", world) == [
        ("resolved", ("zone_b",)),
        ("resolved", ("dock",)),
    ]


def test_accents_and_curly_apostrophes():
    world = row_world([{"id": "cafe", "name": "Café Olé"}, {"id": "jose", "name": "José's office"}])
    assert statuses("go to the cafe ole", world) == [("resolved", ("cafe",))]
    mentions = ground("visit José’s office, then the Café Olé", world).mentions
    assert [(m.text, m.candidates) for m in mentions] == [("José’s office", ("jose",)), ("the Café Olé", ("cafe",))]


def test_abbreviated_ordinals():
    world = row_world([{"id": "first_floor", "name": "first floor"}, {"id": "second_floor", "name": "2nd floor"}])
    assert statuses("go to the 1st floor, then the second floor", world) == [
        ("resolved", ("first_floor",)),
        ("resolved", ("second_floor",)),
    ]


def museum():
    rooms = [
        ("egypt", "Egyptian gallery", {"type": "gallery", "floor": 1, "colour": "gold"}),
        ("rome", "Roman gallery", {"type": "gallery", "floor": 2, "size": "large"}),
        ("shop", "gift shop", {"type": "shop"}),
        ("wc", "restrooms", {}),
    ]
    world = row_world([{"id": i, "name": n, "attributes": a} for i, n, a in rooms])
    return world_from_dict({**world.to_dict(), "name": "museum"})


def test_an_unseen_museum():
    world = museum()
    assert statuses("go to the gallery", world) == [("ambiguous", ("egypt", "rome"))]
    assert statuses("visit both galleries", world) == [("collective", ("egypt", "rome"))]
    assert statuses("go to the golden gallery", world) == [("resolved", ("egypt",))]
    assert statuses("go to the gallery on the second floor", world) == [("resolved", ("rome",))]
    assert statuses("go to the museum shop", world) == [("resolved", ("shop",))]
    assert statuses("go to the restrooms", world) == [("resolved", ("wc",))]
    assert statuses("go to the Greek gallery", world) == [("unknown", ("egypt", "rome"))]
    assert [m.preference_key for m in ground("go to the gallery I like the most", world).mentions] == [
        "favourite gallery"
    ]
    assert describe(("egypt", "rome", "shop"), world) == "the Egyptian gallery, the Roman gallery or the gift shop"
