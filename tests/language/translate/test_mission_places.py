"""Place reading in mission commands: words that speak of the route's own places ("the next one on the list",
"a place", "every one of", "all three"), of the routine ("in the sense that", "a maximum of 3", "each round")
or an English word that is also a place's all-capital alias ("sooner or later" with an operating room
called "OR") are no place of their own, so the command keeps exactly the places it names."""

from __future__ import annotations

from pathlib import Path

import pytest

from clarinav.language import ground
from clarinav.world import load_world

ROOT = Path(__file__).resolve().parents[3]
CAMPUS = load_world(ROOT / "data" / "patterns" / "campus.yaml")
HOSPITAL = load_world(ROOT / "worlds" / "hospital.yaml")


@pytest.mark.parametrize("world, text, places", [
    (CAMPUS, "Visit Main Gate and Student Union in order, and never reach a place before the one listed before it.",
     ["main_gate", "student_union"]),
    (CAMPUS, "Tour Main Gate, Science Museum and Student Union in sequence, without arriving at a later spot "
             "before an earlier one.", ["main_gate", "science_museum", "student_union"]),
    (CAMPUS, "Please make it to every one of Main Gate and Student Union, taking turns.",
     ["main_gate", "student_union"]),
    (CAMPUS, "Keep out of Science Museum until Main Gate, and out of Student Union until Science Museum. "
             "Get to all three.", ["science_museum", "main_gate", "student_union"]),
    (CAMPUS, "The order is Main Gate, then Science Museum, and it is strict in the sense that you never "
             "reach any stop ahead of its turn.", ["main_gate", "science_museum"]),
    (HOSPITAL, "Any visit to the recovery room has to be followed, sooner or later, by a visit to the chapel.",
     ["recovery", "chapel"]),
    (HOSPITAL, "Limit your trips to the chapel to a maximum of 3.", ["chapel"]),
])
def test_only_the_named_places_are_places(world, text: str, places: list[str]) -> None:
    found = [m.candidates[0] for m in ground(text, world).mentions if m.status == "resolved"]
    assert list(dict.fromkeys(found)) == places
    assert all(m.status == "resolved" for m in ground(text, world).mentions)


def test_an_all_capital_alias_is_still_a_place_in_capitals() -> None:
    mentions = ground("go to the OR, then the chapel", HOSPITAL).mentions
    assert [m.candidates for m in mentions] == [("operating_theatre",), ("chapel",)]


def test_a_generic_noun_with_no_named_place_is_still_a_place() -> None:
    assert ground("go to a room", HOSPITAL).mentions[0].status == "any"
