"""General English cues of the mission patterns, in wordings that are not in the training data: both ways
("vice versa", "the converse") is a bound reaction unless a step between the places is said; rounds, laps
and loops are ongoing; an order word between the places of a patrol makes it a sequenced patrol; where each
place stands relative to the cues (relations.py); and a command the mission model reads as one pattern is
not rewritten as a bare prohibition because grounding put its place under "no more than"."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from clarinav.language.translate import EmbeddedTranslator, translate
from clarinav.ltl import patterns as catalogue
from clarinav.language.translate.recognise import recognise
from clarinav.language.translate.relations import FEATURE_NAMES, relation_names
from clarinav.ltl import Atom, to_spot
from clarinav.world import load_world

ROOT = Path(__file__).resolve().parents[3]
WORDINGS = [json.loads(line)["wording"].lower() for line in (ROOT / "data" / "pattern_wordings.jsonl").open()]


def _unseen(lifted: str) -> str:
    """The sentence, checked not to be a training wording (placeholders as slots)."""
    slots = lifted
    for i, slot in enumerate("ABCD"):
        slots = slots.replace(f"ph{i}", "{" + slot + "}")
    assert slots.lower() not in WORDINGS
    return lifted


@pytest.mark.parametrize("lifted, pattern", [
    ("being in ph0 means being in ph1, and conversely", "bound_reaction"),
    ("you are at ph0 whenever you are at ph1, and the converse holds too", "bound_reaction"),
    ("if you are in ph0 you are in ph1 too, and the other way around", "bound_reaction"),
    ("whenever you are at ph0 go to ph1 at the next step, and vice versa for the step before", "bound_delay"),
    ("ph1 comes one step after ph0, and conversely ph0 one step before ph1, every time", "bound_delay"),
])
def test_both_ways_is_a_bound_reaction_unless_a_step_is_said(lifted: str, pattern: str) -> None:
    reading = recognise(_unseen(lifted))
    assert reading is not None and reading.pattern == pattern


@pytest.mark.parametrize("lifted, pattern", [
    ("go past ph0 and ph1, lap after lap", "patrolling"),
    ("check ph0 , ph1 and ph2 once per circuit, never-ending", "patrolling"),
    ("head to ph0 and ph1 and then keep repeating that", "patrolling"),
    ("swing by ph0 then ph1, round after round", "sequenced_patrolling"),
    ("keep looping: ph0 , after that ph1 , after that ph2", "sequenced_patrolling"),
    ("inspect ph0 followed by ph1 on and on", "sequenced_patrolling"),
])
def test_rounds_laps_and_loops_are_ongoing(lifted: str, pattern: str) -> None:
    reading = recognise(_unseen(lifted))
    assert reading is not None and reading.pattern == pattern


def test_a_repeated_count_is_not_a_patrol() -> None:
    reading = recognise(_unseen("visit ph0 and then ph1 , and repeat that twice"))
    assert reading is not None and "patrolling" not in reading.pattern


@pytest.mark.parametrize("lifted, present, absent", [
    ("head to ph0 later whenever you have stopped at ph1", {"cond>z", "a>later"}, {"cond>a"}),
    ("whenever you have stopped at ph0 , head to ph1 later", {"cond>a", "z>later"}, {"cond>z"}),
    ("until you reach ph0 , remain in ph1", {"until>a", "stay>z"}, {"stay>a"}),
    ("remain in ph0 until you reach ph1", {"stay->a", "a>until"}, {"stay->z"}),
    ("never enter ph0 after ph1", {"neg:a", "after>z"}, {"neg:z"}),
    ("first ph0 , then ph1 , then ph2 , finally ph3", {"start>a", "end>z", "first:a"}, {"first:z"}),
])
def test_relations_say_which_place_a_cue_is_about(lifted: str, present: set[str], absent: set[str]) -> None:
    names = relation_names(lifted)
    assert present <= names and not absent & names, sorted(names)
    assert names <= set(FEATURE_NAMES)


HARBOR = load_world(ROOT / "data" / "patterns" / "harbor_town.yaml")


@pytest.fixture(scope="module")
def translator() -> EmbeddedTranslator:
    return EmbeddedTranslator().load()


@pytest.mark.parametrize("sentence, count", [
    ("No more than three stops at Harbor Fish Market in total, please.", 3),
    ("Please keep it to no more than two separate visits to Saint Anne Cathedral.", 2),
    ("I want no more than 4 separate trips into Riverside Public Library, and none is fine too.", 4),
])
def test_no_more_than_is_a_count_not_a_prohibition(translator, sentence: str, count: int) -> None:
    import spot

    assert sentence.lower() not in WORDINGS
    result = translate(sentence, HARBOR, translator=translator)
    place = next(iter(result.formula.atoms()))
    expected = catalogue.build("upper_restricted_avoidance", [Atom(place)], count)
    assert spot.are_equivalent(spot.formula(result.ltl), spot.formula(to_spot(expected))), result.ltl


@pytest.mark.parametrize("sentence, places", [
    ("Refrain from entering Harbor Fish Market or Saint Anne Cathedral, ever.",
     ["harbor_fish_market", "saint_anne_cathedral"]),
    ("Harbor Fish Market: off limits, permanently.", ["harbor_fish_market"]),
    ("Keep your distance from Harbor Fish Market at all times.", ["harbor_fish_market"]),
    ("Saint Anne Cathedral and Riverside Public Library: banned, at all times.",
     ["saint_anne_cathedral", "riverside_public_library"]),
])
def test_a_prohibition_grounding_does_not_attach_is_still_read(translator, sentence: str, places: list[str]) -> None:
    import spot

    result = translate(sentence, HARBOR, translator=translator)
    expected = catalogue.build("global_avoidance", [Atom(p) for p in places])
    assert spot.are_equivalent(spot.formula(result.ltl), spot.formula(to_spot(expected))), result.ltl


@pytest.mark.parametrize("sentence", [
    "Never stop going round Harbor Fish Market and Saint Anne Cathedral.",
    "Start at Harbor Fish Market and finish at Saint Anne Cathedral.",
])
def test_no_prohibition_is_made_up(translator, sentence: str) -> None:
    from clarinav.language.translate.types import TranslationError

    try:
        result = translate(sentence, HARBOR, translator=translator)
    except TranslationError:
        return
    assert "G !harbor_fish_market" not in result.ltl and "G !saint_anne_cathedral" not in result.ltl


@pytest.mark.parametrize("lifted, pattern", [
    ("stop at ph0 , ph1 and ph2 in that exact order; side trips to other spots in between are acceptable",
     "sequenced_visit"),
    ("reach ph0 and then ph1 in the right order, early passes through ph1 are harmless", "sequenced_visit"),
    ("visit ph0 , ph1 and ph2 in order, never one before the previous one; revisiting is okay", "ordered_visit"),
    ("keep touring ph0 then ph1 in the same order forever, detours between them are no problem",
     "sequenced_patrolling"),
])
def test_allowed_detours_and_repeats_loosen_the_order(lifted: str, pattern: str) -> None:
    reading = recognise(_unseen(lifted))
    assert reading is not None and reading.pattern == pattern


def test_forbidden_repeats_do_not_loosen_the_order() -> None:
    reading = recognise(_unseen("visit ph0 and then ph1 in that order, each exactly once; revisits are not allowed"))
    assert reading is not None and reading.pattern == "strictly_ordered_visit"


@pytest.mark.parametrize("sentence, pattern, count", [
    ("Make no fewer than 4 separate trips to Harbor Fish Market.", "lower_restricted_avoidance", 4),
    ("Do not stop by Saint Anne Cathedral fewer than 3 times.", "lower_restricted_avoidance", 3),
    ("Never go into Riverside Public Library more than twice.", "upper_restricted_avoidance", 2),
])
def test_a_negated_count_is_a_count(translator, sentence: str, pattern: str, count: int) -> None:
    import spot

    assert sentence.lower() not in WORDINGS
    result = translate(sentence, HARBOR, translator=translator)
    place = next(iter(result.formula.atoms()))
    expected = catalogue.build(pattern, [Atom(place)], count)
    assert spot.are_equivalent(spot.formula(result.ltl), spot.formula(to_spot(expected))), result.ltl


def test_a_negation_with_no_number_still_keeps_out(translator) -> None:
    result = translate("Never go to Harbor Fish Market, not even once.", HARBOR, translator=translator)
    assert result.ltl == "G !harbor_fish_market"
