"""Seed expansion: labels come from the map, formulas are filled per answer, bad seeds fail loudly."""

from __future__ import annotations

from functools import cache
from pathlib import Path

import pytest

from clarinav.datasets.seeds import expand_seed_file, matches_category
from clarinav.errors import InputError
from clarinav.world import load_world

WORLDS = Path(__file__).resolve().parents[2] / "worlds"
NO_PARAPHRASES = {"ambiguous": 0, "clear": 0, "preference": 0}


@cache
def worlds():
    return {name: load_world(WORLDS / f"{name}.yaml") for name in ("office", "studio", "house")}


def expand(items, world=("office", "studio"), variants=NO_PARAPHRASES):
    data = {
        "world": list(world) if isinstance(world, tuple) else world,
        "items" if isinstance(world, tuple) else "ambiguous": items,
    }
    return expand_seed_file(data, "t", worlds(), variants, "seeds.yaml")


def test_the_same_words_are_clear_on_one_map_and_ambiguous_on_another():
    office, studio = expand(
        [
            {
                "text": "Go to [the meeting room], then come back.",
                "spans": ["the meeting room"],
                "ltl": "F({0} & F({start}))",
            }
        ]
    )
    assert (office.world, office.label, studio.world, studio.label) == ("office", "ambiguous", "studio", "clear")
    assert studio.ltl == "F(meeting_room & F(entrance))" and not studio.spans
    assert office.ltl is None and office.spans[0].text == "the meeting room"
    assert office.spans[0].candidates == ("meeting_room_a", "meeting_room_b")
    assert office.question == "Which meeting room do you mean: meeting room A or meeting room B?"
    assert {a.ltl for a in office.answers} == {"F(meeting_room_a & F(lobby))", "F(meeting_room_b & F(lobby))"}
    assert {a.rewrite for a in office.answers} == {
        "Go to meeting room A, then come back.",
        "Go to meeting room B, then come back.",
    }


def test_collective_and_free_choice_references_are_clear():
    (both,) = expand([{"text": "Visit [both meeting rooms].", "spans": ["all meeting room"], "ltl": "{0&:F(%)}"}])
    assert (both.world, both.label, both.ltl) == ("office", "clear", "(F(meeting_room_a) & F(meeting_room_b))")
    anyone = expand([{"text": "Go to [a meeting room].", "spans": ["any meeting room"], "ltl": "F({0})"}])
    assert [r.ltl for r in anyone] == ["F((meeting_room_a | meeting_room_b))", "F(meeting_room)"]


def test_paraphrases_share_the_group_and_label():
    records = expand(
        [
            {
                "text": "Go to [the meeting room] and then to the kitchen.",
                "spans": ["the meeting room"],
                "ltl": "F({0} & F(kitchen))",
            }
        ],
        variants={"ambiguous": 3, "clear": 3, "preference": 0},
    )
    assert len(records) == 8
    assert len({r.group for r in records}) == 1
    assert {(r.world, r.label) for r in records} == {("office", "ambiguous"), ("studio", "clear")}


def test_preference_needs_several_candidates():
    records = expand(
        [{"text": "Take this to [my office].", "spans": ["the office"], "key": "my office", "ltl": "F({0})"}]
    )
    assert [(r.world, r.label, r.preference_key) for r in records] == [("office", "preference", "my office")]
    assert records[0].question == "Which office is yours: Ana's office or Ben's office?"


@pytest.mark.parametrize(
    ("item", "message"),
    [
        ({"text": "Go to [the room].", "spans": []}, "1 bracketed spans but 0 specs"),
        ({"text": "Go to [the room].", "spans": [["nowhere"]]}, "unknown region 'nowhere'"),
        ({"text": "Go to [the lab].", "spans": ["the lab"]}, "needs a span with several candidates"),
        ({"text": "Go to [the room].", "spans": ["rooms"], "key": "best room"}, "unknown preference key"),
        ({"text": "Go to [the room].", "spans": ["rooms"], "ltl": "F({3})"}, "placeholder {3} has no span"),
    ],
)
def test_bad_seeds_name_file_and_field(item, message):
    with pytest.raises(InputError, match=message.replace("{", r"\{").replace("}", r"\}")) as caught:
        expand([item], world="office")
    assert caught.value.location.file == "seeds.yaml"
    assert caught.value.location.field.startswith("ambiguous[0]")


def test_categories_match_types_names_and_exact_aliases():
    house = worlds()["house"]
    assert [r.id for r in house.regions if matches_category(r, "bathroom")] == ["main_bathroom", "guest_bathroom"]
    office = worlds()["office"]
    assert [r.id for r in office.regions if matches_category(r, "bathroom")] == ["restroom"]
    assert [r.id for r in office.regions if matches_category(r, "corridor")] == ["corridor"]
