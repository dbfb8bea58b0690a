"""Places no word list knows are still places when a motion, visit or avoid word takes them as its object."""

from __future__ import annotations

import pytest

from clarinav.language import ground
from clarinav.world import load_world

OFFICE = load_world("worlds/office.yaml")


def readings(text: str) -> list[tuple[str, str, tuple[str, ...], bool]]:
    return [(m.text, m.status, m.candidates, m.negated) for m in ground(text, OFFICE).mentions]


@pytest.mark.parametrize(
    ("text", "phrase"),
    [
        ("go to the parking lot", "the parking lot"),
        ("head to the loading ramp quickly", "the loading ramp"),
        ("please visit the old mill tomorrow", "the old mill"),
        ("stop by the kiosk", "the kiosk"),
        ("drive into the big yellow hangar bay now", "the big yellow hangar bay"),
        ("get to my car", "my car"),
        ("go to the roof", "the roof"),
    ],
)
def test_unlisted_place_after_a_motion_word_is_unknown(text, phrase):
    assert readings(text) == [(phrase, "unknown", (), False)]


@pytest.mark.parametrize(
    "text", ["avoid the parking lot", "stay out of the parking lot", "keep away from the parking lot"]
)
def test_unlisted_place_under_negation_is_unknown_and_negated(text):
    assert readings(text) == [("the parking lot", "unknown", (), True)]


def test_container_clause_does_not_hide_a_later_destination():
    assert readings("put the cup in the dishwasher, then go into the parking lot") == [
        ("the parking lot", "unknown", (), False)
    ]


def test_unlisted_place_keeps_the_known_places_around_it():
    assert readings("go to the parking lot and then the kitchen") == [
        ("the parking lot", "unknown", (), False),
        ("the kitchen", "resolved", ("kitchen",), False),
    ]


@pytest.mark.parametrize(
    "text",
    [
        "turn to the left",
        "go there in the morning",
        "visit them in the same order",
        "talk to the guard",
        "pick up the parcel",
        "go through the door",
        "go to it",
        "go home",
        "avoid any other objects",
        "go to the chair and push the chair",
        "put the cup in the dishwasher",
        "visit every room in the building",
        "go to the kitchn",
    ],
)
def test_phrases_that_are_not_new_places_are_left_alone(text):
    assert all(m.status != "unknown" or m.candidates for m in ground(text, OFFICE).mentions), readings(text)


def test_a_misspelt_place_the_map_cannot_read_is_asked_about_not_dropped():
    assert [(words, status) for words, status, _, _ in readings("go to the green rpom")] == [
        ("the green rpom", "unknown")]


@pytest.mark.parametrize(
    "text",
    [
        "wait in the kitchen until the lecture is over",
        "wait in the lab until the kettle boils",
        "clean the lab before the alarm sounds",
        "bring the parcels to the lobby",
        "patrol the floor and skip the server room",
        "go to the library and wiat",
    ],
)
def test_events_carried_things_the_storey_and_mistyped_verbs_are_no_places(text):
    assert all(status == "resolved" for _, status, _, _ in readings(text))


@pytest.mark.parametrize(("text", "region"), [("end in the server rom", "server_room"),
                                              ("then stay in the librry", "library")])
def test_a_short_typo_in_a_place_position_is_put_right(text, region):
    assert [(status, candidates) for _, status, candidates, _ in readings(text)] == [("resolved", (region,))]


def test_a_plural_place_after_before_is_still_asked_about():
    assert ("the loading docks", "unknown", (), False) in readings("visit the lab before the loading docks")
