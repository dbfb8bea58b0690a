"""Which place a negation governs (`grounding.negation`, cue words from `language.text`): a comma aside after
the cue keeps its scope, a "not" in a condition about the past keeps out of nothing, and a "without" after a
negated verb makes its place a requirement. Sentences written for this test, on the paper and office maps."""

from __future__ import annotations

from pathlib import Path

import pytest

from clarinav.language import ground
from clarinav.world import load_world

WORLDS = Path(__file__).resolve().parents[3] / "worlds"
PAPER, OFFICE = (load_world(WORLDS / f"{name}.yaml") for name in ("paper", "office"))


def flags(text: str) -> list[tuple[str, bool]]:
    world = OFFICE if any(w in text for w in ("lab", "kitchen", "library")) else PAPER
    return [(m.text, m.negated) for m in ground(text, world).mentions]


@pytest.mark.parametrize(("text", "expected"), [
    ("Never, at any point, go to the lab.", [("the lab", True)]),
    ("Don't, under any circumstances, enter the library", [("the library", True)]),
    ("Never, not even once, enter the kitchen, and go to the lab.", [("the kitchen", True), ("the lab", False)]),
    ("Avoid, if you can, the red room", [("the red room", True)]),
    ("No, actually, go to the red room", [("the red room", False)]),  # an answer, not a ban
    ("Don't worry, go to the blue room", [("the blue room", False)]),
    ("never go to the lab, go to the kitchen", [("the lab", True), ("the kitchen", False)]),
])
def test_a_comma_aside_keeps_the_scope_of_its_cue(text, expected):
    assert flags(text) == expected


@pytest.mark.parametrize(("text", "expected"), [
    ("stay away from the lab as long as you haven't been to the kitchen", [("the lab", True), ("the kitchen", False)]),
    ("keep out of the red room while you have not yet visited the blue room",
     [("the red room", True), ("the blue room", False)]),
    ("avoid the library so long as the robot has not reached the lab", [("the library", True), ("the lab", False)]),
    ("don't enter the green room unless you have been to the red room",
     [("the green room", True), ("the red room", False)]),
    ("go to the blue room while never entering the red room", [("the blue room", False), ("the red room", True)]),
])
def test_a_condition_on_the_past_negates_no_place(text, expected):
    assert flags(text) == expected


@pytest.mark.parametrize(("text", "expected"), [
    ("never be in the lab without being in the kitchen", [("the lab", True), ("the kitchen", False)]),
    ("don't go to the red room without passing through the blue room",
     [("the red room", True), ("the blue room", False)]),
    ("go to the red room without passing through the blue room", [("the red room", False), ("the blue room", True)]),
])
def test_without_after_a_negation_is_a_requirement(text, expected):
    assert flags(text) == expected


@pytest.mark.parametrize(("text", "expected"), [
    ("avoid the lab but visit the kitchen", [("the lab", True), ("the kitchen", False)]),
    ("visit the kitchen, but never the lab", [("the kitchen", False), ("the lab", True)]),
    ("don't go to the lab before the kitchen", [("the lab", True), ("the kitchen", False)]),
    ("hold your horses on the red room until you have seen the green room",
     [("the red room", True), ("the green room", False)]),
])
def test_a_negation_governs_its_own_clause_only(text, expected):
    assert flags(text) == expected
