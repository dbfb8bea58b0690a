"""A place that is only allowed ("feel free to", "you may", "it is fine to") asks for nothing: the reading is
the rest of the sentence, and a reading that sends the robot there is refused, never returned."""

from __future__ import annotations

from pathlib import Path

import pytest

spot = pytest.importorskip("spot")

from clarinav.language.translate import EmbeddedTranslator, TranslationError
from clarinav.language.translate.lifting import lift_instruction
from clarinav.language.translate.validation import problem
from clarinav.ltl import parse
from clarinav.world import load_world

ROOT = Path(__file__).resolve().parents[3]
OFFICE = load_world(ROOT / "worlds" / "office.yaml")
TRANSLATOR = EmbeddedTranslator()


def same(answer: str, expected: str) -> bool:
    return spot.are_equivalent(spot.formula(answer), spot.formula(expected))


@pytest.mark.parametrize(("text", "expected"), [
    ("Head to the kitchen, and feel free to cut through the lab.", "F kitchen"),
    ("You may use the corridor; just make sure you reach the lab.", "F lab"),
    ("Visit the lab; it is fine to pass the kitchen, but never enter meeting room B.", "F lab & G !meeting_room_b"),
    ("Feel free to pop into the kitchen and the lab on your way to meeting room B.", "F meeting_room_b"),
    ("Feel free to pass through the kitchen and the lab, just get to meeting room B.", "F meeting_room_b"),
])
def test_a_permitted_place_is_not_a_goal(text: str, expected: str) -> None:
    assert same(TRANSLATOR.translate(text, OFFICE).ltl, expected)


def test_a_reading_that_requires_a_permitted_place_is_rejected() -> None:
    lifted = lift_instruction("Head to the kitchen, and feel free to cut through the lab.", OFFICE)
    assert "only allows" in problem(parse("F(lab & F kitchen)"), lifted, OFFICE)
    assert problem(parse("F kitchen"), lifted, OFFICE) is None


def test_a_reading_that_forbids_a_permitted_place_is_rejected() -> None:
    lifted = lift_instruction("You're allowed to peek into the lab.", OFFICE)
    assert "forbids" in problem(parse("G !lab"), lifted, OFFICE)


def test_permission_alone_asks_for_nothing() -> None:
    with pytest.raises(TranslationError, match="only allows"):
        TRANSLATOR.translate("Feel free to explore the kitchen.", OFFICE)


def test_permission_after_a_goal_keeps_its_meaning() -> None:
    answer = TRANSLATOR.translate("Avoid the lab until you reach the kitchen; after that you may enter the lab.", OFFICE)
    assert same(answer.ltl, "!lab U kitchen")
