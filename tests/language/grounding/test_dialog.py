"""What the dialog and the translator use: resolved mentions, match_answer() and describe()."""

from __future__ import annotations

from pathlib import Path

import pytest

from clarinav.language import describe, ground, match_answer
from clarinav.world import load_world

WORLDS = Path(__file__).resolve().parents[3] / "worlds"
PAPER, OFFICE, HOUSE = (load_world(WORLDS / f"{name}.yaml") for name in ("paper", "office", "house"))
MEETING = ("meeting_room_a", "meeting_room_b")
BEDROOMS = ("master_bedroom", "kids_bedroom")


def test_resolved_maps_mention_text_to_region():
    grounding = ground("go to the kitchen but never enter the lab", OFFICE)
    assert grounding.resolved == {"the kitchen": "kitchen", "the lab": "lab"}
    assert not grounding.is_ambiguous and not grounding.needs_preference


@pytest.mark.parametrize(
    ("answer", "picked"),
    [
        ("the big one", ("meeting_room_a",)),
        ("The larger one, please", ("meeting_room_a",)),
        ("the small one", ("meeting_room_b",)),
        ("B", ("meeting_room_b",)),
        ("A", ("meeting_room_a",)),
        ("meeting room A", ("meeting_room_a",)),
        ("the second one", ("meeting_room_b",)),
        ("the first", ("meeting_room_a",)),
        ("the last one", ("meeting_room_b",)),
        ("the blue one", ("meeting_room_a",)),
        ("the orange one", ("meeting_room_b",)),
        ("the huddle room", ("meeting_room_b",)),
        ("the one near the kitchen", ("meeting_room_b",)),
        ("the one next to the lobby", ("meeting_room_a",)),
        ("both", MEETING),
        ("both of them", MEETING),
        ("neither", ()),
        ("no idea", ()),
        ("the meeting room", ()),
        ("I left it in the lab", ("lab",)),
        ("actually, go to the library instead", ("library",)),
    ],
)
def test_match_answer_on_the_office_meeting_rooms(answer, picked):
    assert match_answer(answer, MEETING, OFFICE) == picked


@pytest.mark.parametrize(
    ("answer", "picked"),
    [
        ("the kids' one", ("kids_bedroom",)),
        ("the purple one", ("master_bedroom",)),
        ("the main bedroom", ("master_bedroom",)),
        ("the smaller", ("kids_bedroom",)),
        ("either", BEDROOMS),
    ],
)
def test_match_answer_on_the_house_bedrooms(answer, picked):
    assert match_answer(answer, BEDROOMS, HOUSE) == picked


@pytest.mark.parametrize(
    ("answer", "picked"),
    [
        ("not the big one", ("meeting_room_b",)),
        ("no, not B", ("meeting_room_a",)),
        ("anything but meeting room A", ("meeting_room_b",)),
        ("it doesn't matter", MEETING),
        ("whichever you prefer", MEETING),
        ("you choose", MEETING),
        ("I don't know", ()),
        ("none of them", ()),
    ],
)
def test_match_answer_rejections_and_free_choice(answer, picked):
    assert match_answer(answer, MEETING, OFFICE) == picked


def test_match_answer_on_paper_colours_and_yes():
    rooms = ("red_room", "green_room", "blue_room")
    assert match_answer("the green room", rooms, PAPER) == ("green_room",)
    assert match_answer("green", rooms, PAPER) == ("green_room",)
    assert match_answer("red and blue", rooms, PAPER) == ("red_room", "blue_room")
    assert match_answer("yes", ("red_room",), PAPER) == ("red_room",)
    assert match_answer("yes", rooms, PAPER) == ()


def test_describe_names_regions_for_a_question():
    assert describe(MEETING, OFFICE) == "meeting room A or meeting room B"
    assert describe(("red_room", "green_room", "blue_room"), PAPER) == "the red room, the green room or the blue room"
    assert describe(("ana_office", "kitchen"), OFFICE) == "Ana's office or the kitchen"
    assert describe(("lab",), OFFICE) == "the lab"
    assert describe((), OFFICE) == ""
