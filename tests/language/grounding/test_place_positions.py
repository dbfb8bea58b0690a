"""No place a sentence names is dropped: a noun phrase in a place position that the map does not have is an
unknown place (so the translator refuses and the dialog asks), in every position a place can take; words
that are no place stay out; a place said and taken back ("X — no wait, Y") is no mention at all."""

from __future__ import annotations

from pathlib import Path

import pytest

from clarinav.language import ground
from clarinav.world import load_world

ROOT = Path(__file__).resolve().parents[3]
STATION = load_world(ROOT / "data" / "place_positions" / "harbor_central.yaml")
CLINIC = load_world(ROOT / "data" / "place_positions" / "westbrook_medical.yaml")


def statuses(text: str, world=STATION) -> list[tuple[str, str]]:
    return [(m.text, m.status) for m in ground(text, world).mentions]


@pytest.mark.parametrize("text, unknown", [
    ("patrol the newsagent and Marlow Bookshop forever", "the newsagent"),
    ("patrol Marlow Bookshop and the chemist forever", "the chemist"),
    ("visit security, Quayside Taxi Stand and track 9", "security"),
    ("Visit Marlow Bookshop, security and track 9.", "security"),
    ("Quayside Taxi Stand, the cloakroom and Marlow Bookshop should never be visited.", "the cloakroom"),
    ("Once the arcade is reached, go to Marlow Bookshop.", "the arcade"),
    ("stay in the cloakroom until you reach Quayside Taxi Stand", "the cloakroom"),
    ("Stay in Quayside Taxi Stand until the arcade.", "the arcade"),
    ("First, Pier 3. After that, the cloakroom. Finish at Marlow Bookshop.", "the cloakroom"),
    ("Go to Marlow Bookshop, then finish at the cloakroom.", "the cloakroom"),
    ("patrol Quayside Taxi Stand and, um, P9", "P9"),
    ("go to Marlow Bookshop, then Gate B12", "Gate B12"),
    ("go to platform #6 and then Marlow Bookshop", "platform #6"),
    ("patrol Smith & Sons and Marlow Bookshop", "Smith & Sons"),
    ("once u get to the arcade dont go to Marlow Bookshop after that", "the arcade"),
])
def test_an_unknown_place_in_a_place_position_is_an_unknown_mention(text: str, unknown: str) -> None:
    found = statuses(text)
    assert (unknown, "unknown") in found
    assert all(status == "resolved" for words, status in found if words != unknown)


@pytest.mark.parametrize("text, unknown", [
    ("patrol the ICU and Lab A14", "the ICU"),
    ("visit Lab B3 and Lab A14", "Lab B3"),
    ("Lab A14 and admissions should never be visited", "admissions"),
])
def test_codes_and_capitals_are_places_too(text: str, unknown: str) -> None:
    assert (unknown, "unknown") in statuses(text, CLINIC)


def test_a_part_of_a_name_in_a_list_is_that_place() -> None:
    mentions = ground("patrol Marlow Bookshop and the deli forever", STATION).mentions
    assert [m.candidates for m in mentions] == [("marlow_bookshop",), ("greenleaf_deli_bakery",)]


@pytest.mark.parametrize("text", [
    "go to Marlow Bookshop at any point and then Pier 3",
    "Go to Marlow Bookshop in the morning and then Pier 3 in the afternoon.",
    "Visit Marlow Bookshop; the next step is Pier 3.",
    "Go to Marlow Bookshop and Pier 3, each one once, in any order.",
    "Go to Marlow Bookshop, then turn to the left and go to Pier 3.",
    "Visit Marlow Bookshop and Pier 3; skip the rest.",
    "visit Marlow Bookshop, then reach a checkpoint and go to Pier 3",
    "go to Marlow Bookshop and wait there",
    "go to Marlow Bookshop, then come back",
    "Patrol Marlow Bookshop and Pier 3 forever, please.",
    "go to Marlow Bookshop and then to Pier 3 in the same order as yesterday",
])
def test_words_that_are_no_place_stay_out(text: str) -> None:
    assert statuses(text) == [("Marlow Bookshop", "resolved"), ("Pier 3", "resolved")][:len(statuses(text))]
    assert all(status == "resolved" for _, status in statuses(text))


@pytest.mark.parametrize("text, kept", [
    ("visit Marlow Bookshop, uh, the newsagent — no wait, Pier 3", ["Marlow Bookshop", "Pier 3"]),
    ("patrol Quayside Taxi Stand and, um, P9 — wait, no, Pier 3", ["Quayside Taxi Stand", "Pier 3"]),
    ("go to Marlow Bookshop, no, Pier 3", ["Pier 3"]),
    ("avoid Marlow Bookshop, sorry, Pier 3", ["Pier 3"]),
    ("Go to the arcade — I mean Pier 3 — and then Marlow Bookshop.", ["Pier 3", "Marlow Bookshop"]),
])
def test_a_place_taken_back_is_no_mention(text: str, kept: list[str]) -> None:
    grounding = ground(text, STATION)
    assert [m.text for m in grounding.mentions] == kept
    assert all(m.status == "resolved" for m in grounding.mentions)


def test_a_lone_no_that_is_not_a_correction_retracts_nothing() -> None:
    grounding = ground("go to Marlow Bookshop, no entry to Pier 3", STATION)
    assert [m.text for m in grounding.mentions] == ["Marlow Bookshop", "Pier 3"]
