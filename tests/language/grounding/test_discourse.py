"""References the sentence itself settles, and deixis: apposition, definitions, the speaker, "one", "other"."""

from __future__ import annotations

from pathlib import Path

import pytest

from clarinav.language import ground
from clarinav.world import load_world

WORLDS = Path(__file__).resolve().parents[3] / "worlds"
PAPER, OFFICE, HOUSE = (load_world(WORLDS / f"{name}.yaml") for name in ("paper", "office", "house"))


def summary(text: str, world) -> list[tuple[str, str, tuple[str, ...], str | None]]:
    return [(m.text, m.status, m.candidates, m.preference_key) for m in ground(text, world).mentions]


def test_apposition_settles_a_preference_and_keeps_its_key():
    assert summary("Go to my favourite room, the kitchen.", OFFICE) == [
        ("my favourite room, the kitchen", "resolved", ("kitchen",), "favourite room")
    ]


def test_a_definition_earlier_in_the_sentence_settles_the_mention():
    mentions = summary("My favourite bathroom is the guest bathroom; go there and then to the kitchen.", HOUSE)
    assert mentions[0] == ("My favourite bathroom", "resolved", ("guest_bathroom",), "favourite bathroom")
    assert [m[1] for m in mentions] == ["resolved"] * 3
    assert not ground("My favourite bathroom is the guest bathroom; go there.", HOUSE).needs_preference


def test_the_speaker_owns_my_office():
    assert summary("I'm Ben; please take this to my office.", OFFICE) == [
        ("my office", "resolved", ("ben_office",), None)
    ]
    assert summary("This is Ana speaking: bring the charger to my office", OFFICE) == [
        ("my office", "resolved", ("ana_office",), None)
    ]


def test_a_first_person_clause_names_my_place():
    mentions = summary("I work in the lab, so bring the parcel to my office", OFFICE)
    assert mentions[1][1] == "preference"
    world = load_world(WORLDS / "school.yaml")
    mentions = summary("I teach in classroom 2, so please bring the books to my classroom.", world)
    assert mentions[1][:3] == ("my classroom", "resolved", ("classroom_2",))


def test_one_takes_the_head_noun_of_the_mention_before_it():
    assert summary("Make a stop at the green room and then the red one.", PAPER)[1][:3] == (
        "the red one",
        "resolved",
        ("red_room",),
    )
    assert summary("Go to my bedroom, the big one.", HOUSE) == [
        ("my bedroom, the big one", "resolved", ("master_bedroom",), "my bedroom")
    ]


def test_any_other_room_means_the_rooms_not_named():
    mentions = ground("go from the lobby to the lab; do not enter any other room", OFFICE).mentions
    other = mentions[-1]
    assert other.text == "any other room" and other.status == "any" and other.negated
    assert "lobby" not in other.candidates and "lab" not in other.candidates and "kitchen" in other.candidates


@pytest.mark.parametrize(
    ("text", "status"),
    [
        ("Go there and pick up the tray.", "ambiguous"),
        ("go to the kitchen and wait there", None),
    ],
)
def test_there_is_ambiguous_only_without_an_earlier_place(text, status):
    there = [m for m in ground(text, OFFICE).mentions if m.text == "there"]
    assert [m.status for m in there] == ([status] if status else [])


@pytest.mark.parametrize(
    ("text", "status"),
    [
        ("go to any room you like", "any"),
        ("go to the room where my sister usually reads", "ambiguous"),
        ("take this to my colleague's office", "ambiguous"),
        ("go to the room I find most relaxing", "preference"),
        ("go to my reading nook", "preference"),
        ("take me to the room in my favourite colour", "preference"),
    ],
)
def test_whose_choice_or_preference_it_is(text, status):
    mentions = ground(text, OFFICE).mentions
    assert [m.status for m in mentions] == [status]


def test_favourite_colour_key_and_negated_alternatives():
    assert ground("take me to the room in my favourite colour", PAPER).mentions[0].preference_key == "favourite colour"
    assert summary("go to the room that isn't red or green", PAPER) == [
        ("the room that isn't red or green", "resolved", ("blue_room",), None)
    ]
    assert summary("go to the bedroom that isn't the master bedroom", HOUSE)[0][1:3] == ("resolved", ("kids_bedroom",))


def test_parts_of_named_groups_and_synonyms():
    hospital = load_world(WORLDS / "hospital.yaml")
    assert summary("go to the nurse station of ward A", hospital) == [
        ("the nurse station of ward A", "resolved", ("ward_a_nurse_station",), None)
    ]
    assert summary("go to room 3 in ward B", hospital) == [("room 3 in ward B", "resolved", ("ward_b_room_3",), None)]
    assert summary("wait for me in the corridor", PAPER) == [("the corridor", "resolved", ("hall",), None)]


def test_with_clauses_filter_by_what_the_map_records():
    cleanup = load_world(WORLDS / "cleanup.yaml")
    mention = ground("go to the room with the chair", cleanup).mentions[0]
    assert (mention.status, mention.candidates) == ("ambiguous", ("chair_alcove_east", "chair_alcove_north"))
    assert [m.status for m in ground("go to the room with the broken light", PAPER).mentions] == ["ambiguous"]
