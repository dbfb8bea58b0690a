"""Every pattern of the catalogue, said in wordings that are not in data/patterns.jsonl, on maps with plain
and with long proper names: the translation must be LTL-equivalent (infinite traces, Spot) to the pattern's
formula, and said back in English."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from clarinav.language.translate import EmbeddedTranslator, translate
from clarinav.ltl import patterns as catalogue
from clarinav.ltl import Atom, to_spot
from clarinav.world import load_world

spot = pytest.importorskip("spot")
ROOT = Path(__file__).resolve().parents[3]
HOUSE = load_world(ROOT / "worlds" / "house.yaml")
HARBOR = load_world(ROOT / "data" / "patterns" / "harbor_town.yaml")

K, G, Y = "the kitchen", "the garden", "the garage"
LIB, CAT, MKT = "Riverside Public Library", "Saint Anne Cathedral", "Harbor Fish Market"
IDS = {K: "kitchen", G: "garden", Y: "garage", LIB: "riverside_public_library", CAT: "saint_anne_cathedral",
       MKT: "harbor_fish_market"}

# (sentence, pattern, places in mission order, count)
CASES = [
    (f"could you pop into {K}, {G} and {Y}, whichever order suits you", "visit", [K, G, Y], None),
    (f"I'd like you to see {LIB}, {CAT} and {MKT}", "visit", [LIB, CAT, MKT], None),
    (f"head for {K} and after that go on to {G}", "sequenced_visit", [K, G], None),
    (f"visit {LIB}, {CAT} and {MKT} in that order", "sequenced_visit", [LIB, CAT, MKT], None),
    (f"go to {G} but only once you have been to {K}", "ordered_visit", [K, G], None),
    (f"visit {LIB}, {CAT} and {MKT} in that specific order, never one out of turn", "ordered_visit",
     [LIB, CAT, MKT], None),
    (f"go to {K}, then {G}, then {Y}, each only once", "strictly_ordered_visit", [K, G, Y], None),
    (f"visit {LIB} and then {CAT}, and do not go back after leaving one",
     "strictly_ordered_visit", [LIB, CAT], None),
    (f"visit {K} and {G}, alternating between the two", "fair_visit", [K, G], None),
    (f"keep checking on {K} and {G}", "patrolling", [K, G], None),
    (f"do not ever stop going round {LIB}, {CAT} and {MKT}", "patrolling", [LIB, CAT, MKT], None),
    (f"patrol {K} and then {G}, again and again", "sequenced_patrolling", [K, G], None),
    (f"keep visiting {K} and then {G} forever, and never go to {G} before {K}", "ordered_patrolling",
     [K, G], None),
    (f"keep visiting {K} and {G} in that order forever, each once per round", "strictly_ordered_patrolling",
     [K, G], None),
    (f"keep visiting {K} and {G} forever, taking turns", "fair_patrolling", [K, G], None),
    (f"stay out of {G} until you have reached {K}", "past_avoidance", [G, K], None),
    (f"{MKT} is off limits until you have been to {LIB}", "past_avoidance", [MKT, LIB], None),
    (f"{K}, {G} and {Y} must never be entered", "global_avoidance", [K, G, Y], None),
    (f"never go near {LIB} or {CAT}", "global_avoidance", [LIB, CAT], None),
    (f"once you have reached {K}, keep away from {G} from then on", "future_avoidance", [K, G], None),
    (f"after visiting {LIB} you may never enter {MKT}", "future_avoidance", [LIB, MKT], None),
    (f"go to {K} at least three times", "lower_restricted_avoidance", [K], 3),
    (f"you have to stop at {CAT} on no fewer than 4 separate occasions", "lower_restricted_avoidance", [CAT], 4),
    (f"do not enter {G} more than twice", "upper_restricted_avoidance", [G], 2),
    (f"visit {MKT} at most five times", "upper_restricted_avoidance", [MKT], 5),
    (f"go to {Y} exactly twice", "exact_restricted_avoidance", [Y], 2),
    (f"pay exactly three visits to {LIB}", "exact_restricted_avoidance", [LIB], 3),
    (f"whenever you are in {K} you must be in {G} at the same time", "instantaneous_reaction", [K, G], None),
    (f"each time you reach {K}, you have to go to {G} at some point afterwards", "delayed_reaction", [K, G], None),
    (f"if you ever visit {LIB} you must also visit {CAT} later on", "delayed_reaction", [LIB, CAT], None),
    (f"as soon as you enter {K}, go to {G} immediately", "prompt_reaction", [K, G], None),
    (f"whenever you get to {MKT}, move to {LIB} at the very next step", "prompt_reaction", [MKT, LIB], None),
    (f"be in {G} exactly when you are in {K}, at the same time and at no other time", "bound_reaction",
     [K, G], None),
    (f"go to {G} immediately after each visit to {K} and never enter {G} at any other time", "bound_delay",
     [K, G], None),
    (f"stay put in {K} until you see {G}", "wait", [K, G], None),
    (f"do not leave {CAT} until you have seen {MKT}", "wait", [CAT, MKT], None),
]


def _world(places: list[str]):
    return HARBOR if places[0] in (LIB, CAT, MKT) else HOUSE


@pytest.fixture(scope="module")
def translator() -> EmbeddedTranslator:
    return EmbeddedTranslator().load()


def test_wordings_here_are_not_in_the_pattern_data() -> None:
    data = {json.loads(line)["text"].lower() for line in (ROOT / "data" / "patterns.jsonl").open()}
    assert not {sentence.lower() for sentence, *_ in CASES} & data


def test_every_pattern_has_wordings_here() -> None:
    assert {pattern for _, pattern, *_ in CASES} == set(catalogue.PATTERNS)


KNOWN_MISSES: dict[str, str] = {}  # read wrong today, kept so that the day they are read right is seen (strict xfail)
PARAMS = [pytest.param(*case, id=case[0][:50],
                       marks=[pytest.mark.xfail(strict=True, reason=KNOWN_MISSES[case[0]])] if case[0] in KNOWN_MISSES
                       else []) for case in CASES]


@pytest.mark.parametrize("sentence, pattern, places, count", PARAMS)
def test_pattern_wording_translates_to_the_pattern(translator, sentence, pattern, places, count) -> None:
    world = _world(places)
    result = translate(sentence, world, translator=translator)
    expected = catalogue.build(pattern, [Atom(IDS[p]) for p in places], count)
    assert spot.are_equivalent(spot.formula(result.ltl), spot.formula(to_spot(expected))), (result.ltl,
                                                                                          result.translator)
    assert result.english.endswith(".") and "eventually" not in result.english.lower()


@pytest.mark.parametrize("sentence, english", [
    ("keep visiting the kitchen and the garden", "Keep visiting the kitchen and the garden forever."),
    ("visit the garage at most 3 times", "Visit the garage at most three times."),
    ("whenever you reach the kitchen, go to the garden next", "Whenever you reach the kitchen, go to the garden next."),
    ("patrol the kitchen and the garden, never enter the garage",
     "Keep visiting the kitchen and the garden forever, and never enter the garage."),
])
def test_patterns_read_back_naturally(translator, sentence, english) -> None:
    assert translate(sentence, HOUSE, translator=translator).english == english


def test_combined_patrol_and_avoidance_keeps_every_place(translator) -> None:
    result = translate("patrol the kitchen and the garden, never enter the garage", HOUSE, translator=translator)
    assert result.formula.atoms() == {"kitchen", "garden", "garage"}
    assert result.translator in ("embedded:pattern:patrolling", "embedded:combination:patrolling+global_avoidance")
    assert spot.are_equivalent(spot.formula(result.ltl), spot.formula("G F kitchen & G F garden & G !garage"))
