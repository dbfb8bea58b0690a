"""The patterns other writers' wordings were most often misread as (ordered against sequenced visits and
patrols, fair and strict forms, bound delay, which place triggers a reaction, permissions bounded in time,
prohibitions said with commas or after a list), in wordings written for this test and in no data file: the
whole translator must read each as its pattern (Spot equivalence over infinite traces), and each cue rule
behind a fix must keep reading its structure."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from clarinav.language.translate import EmbeddedTranslator, translate
from clarinav.ltl import patterns as catalogue
from clarinav.language.translate.mission_model import _fits
from clarinav.language.translate.parser import avoided_places
from clarinav.language.translate.recognise import (
    permitted_places,
    says_a_bound,
    says_every_place,
    says_order,
    stated_goals,
    stated_trigger,
    without_permissions,
)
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

# (sentence, pattern, places in mission order)
CASES = [
    (f"swing by {K} and then {G}", "sequenced_visit", [K, G]),
    (f"first pop into {LIB}, afterwards head over to {CAT}", "sequenced_visit", [LIB, CAT]),
    (f"go to {K} and {G}, sticking to the order I just gave", "sequenced_visit", [K, G]),
    (f"see {K}, {G} and {Y} in that order, and don't turn up at any of them ahead of its turn",
     "ordered_visit", [K, G, Y]),
    (f"visit {LIB} and {CAT} in this order and never show up at {CAT} early", "ordered_visit", [LIB, CAT]),
    (f"hit {K}, {G} and {Y} in order, each of them exactly once", "strictly_ordered_visit", [K, G, Y]),
    (f"visit {LIB} then {CAT}, one visit apiece and no going back", "strictly_ordered_visit", [LIB, CAT]),
    (f"visit {K} and {G}, but never the same one twice in a row", "fair_visit", [K, G]),
    (f"go to {LIB}, {CAT} and {MKT} on a turn-taking basis", "fair_visit", [LIB, CAT, MKT]),
    (f"keep doing rounds of {K}, then {G}, then {Y}, and start over each time", "sequenced_patrolling",
     [K, G, Y]),
    (f"patrol {K} and {G} in that order forever, never getting to {G} ahead of its turn", "ordered_patrolling",
     [K, G]),
    (f"keep cycling through {LIB}, {CAT} and {MKT} in order forever, once each per round",
     "strictly_ordered_patrolling", [LIB, CAT, MKT]),
    (f"keep visiting {K} and {G} forever, never the same one twice in a row", "fair_patrolling", [K, G]),
    (f"go to {G} right after each visit to {K}, and never enter {G} at any other time", "bound_delay", [K, G]),
    (f"go to {G} at some point whenever you have stopped at {K}", "delayed_reaction", [K, G]),
    (f"be in {K} whenever you are in {G}, at that same moment", "instantaneous_reaction", [G, K]),
    (f"{K} is fine until you have been to {G}; after that, stay out of {K}", "future_avoidance", [G, K]),
    (f"you may go to {LIB} before {CAT}, but never after you have been to {CAT}", "future_avoidance",
     [CAT, LIB]),
    (f"never, ever, go into {K}", "global_avoidance", [K]),
    (f"make sure {LIB}, {CAT} and {MKT} are never visited", "global_avoidance", [LIB, CAT, MKT]),
]


@pytest.fixture(scope="module")
def translator() -> EmbeddedTranslator:
    return EmbeddedTranslator().load()


def test_wordings_here_are_in_no_data_file() -> None:
    written = {json.loads(line)["text"].lower() for line in (ROOT / "data" / "patterns.jsonl").open()}
    wordings = {json.loads(line)["wording"].lower() for line in (ROOT / "data" / "pattern_wordings.jsonl").open()}
    for sentence, _, places in CASES:
        lifted = sentence
        for slot, place in zip("ABCD", places):
            lifted = lifted.replace(place, "{" + slot + "}")
        assert sentence.lower() not in written and lifted.lower() not in wordings


@pytest.mark.parametrize("sentence, pattern, places", CASES, ids=[case[0][:50] for case in CASES])
def test_weak_pattern_wording_is_read_right(translator, sentence, pattern, places) -> None:
    world = HARBOR if places[0] in (LIB, CAT, MKT) else HOUSE
    result = translate(sentence, world, translator=translator)
    expected = catalogue.build(pattern, [Atom(IDS[p]) for p in places])
    assert spot.are_equivalent(spot.formula(result.ltl), spot.formula(to_spot(expected))), (result.ltl,
                                                                                          result.translator)


@pytest.mark.parametrize("lifted, trigger", [
    ("go to ph0 later whenever you have dropped by ph1", "p1"),
    ("every visit to ph0 must be followed by ph1", "p0"),
    ("at any moment you are in ph0 , you are in ph1 too", "p0"),
    ("as soon as ph1 is reached , head to ph0", "p1"),
    ("you may be at ph0 only when you are at ph1", None),  # "only" turns the condition round
    ("never be at ph0 at a moment when you are not at ph1", None),
    ("every visit to ph0 must be followed at once by ph1", "p0"),  # "at once" is no condition
])
def test_the_place_a_condition_governs_triggers(lifted, trigger) -> None:
    assert stated_trigger(lifted) == trigger


def test_an_ordered_sentence_is_no_visit_in_any_order() -> None:
    assert says_order("could you drop by ph0 and then ph1 ?")
    assert says_order("go to ph0 and ph1 , keeping to the listed order")
    assert not says_order("reach ph0 , ph1 and ph2 , though not necessarily in the listed order")
    assert not says_order("visit ph0 and ph1 in any order")
    assert not _fits("visit", 2, "drop by ph0 and then ph1")
    assert _fits("sequenced_visit", 2, "drop by ph0 and then ph1")


def test_asking_for_both_places_rules_out_avoidance() -> None:
    lifted = "don't go to ph0 until you have been to ph1 , and make sure you go to both"
    assert says_every_place(lifted)
    assert not _fits("past_avoidance", 2, lifted)
    assert _fits("ordered_visit:reversed", 2, lifted)
    assert not says_every_place("do not go to ph0 until you have been to ph1")


def test_a_permission_bounded_in_time_is_part_of_the_rule() -> None:
    for lifted in ("you may visit ph0 before ph1 , but never after you have been to ph1",
                   "ph0 is fine until you have been to ph1 ; after that , keep out of ph0"):
        assert without_permissions(lifted) is None
        assert "p1" not in permitted_places(lifted)
    assert without_permissions("head to ph0 , and feel free to cut through ph1 .") == "head to ph0 ."
    assert permitted_places("you may only be at ph0 while you are at ph1") == frozenset()


def test_prohibitions_said_with_commas_or_after_a_list() -> None:
    assert "p0" not in stated_goals("uh , never , ever , enter ph0 .")
    assert "p0" not in stated_goals("never , at any point , go to ph0")
    assert "p0" in stated_goals("do not go to ph1 , go to ph0")
    assert avoided_places("ensure that ph0 , ph1 , and ph2 are never visited") == {"p0", "p1", "p2"}
    assert avoided_places("ph0 and ph1 are completely off limits") == {"p0", "p1"}
    assert avoided_places("visit ph0 and ph1") == frozenset()


def test_a_plain_count_is_no_upper_bound() -> None:
    assert not says_a_bound("stop at ph0 twice")
    assert not _fits("upper_restricted_avoidance", 1, "stop at ph0 twice")
    for lifted in ("visit ph0 at most twice", "no more than 3 trips to ph0", "ph0 : 2 visits tops",
                   "upper bound on ph0 : two entries", "going to ph0 is fine, just not more than twice"):
        assert says_a_bound(lifted), lifted


def test_colloquial_verbs_and_lists_state_goals() -> None:
    """A visit read for a part of a combination must name goals of the part ("make it to ph1", "get to ph1 and
    ph2"), so these are goals; a negated list is not."""
    assert stated_goals("make it to ph1 .") == {"p1"}
    assert stated_goals("swing by ph2 at some point") == {"p2"}
    assert stated_goals("get to ph1 and ph2 , all") == {"p1", "p2"}
    assert stated_goals("go to ph0 , ph1 and ph2") == {"p0", "p1", "p2"}
    assert stated_goals("never go to ph0 and ph1") == set()
    assert stated_goals("visit ph0 and never ph1") == {"p0"}


def test_a_prompt_reaction_or_bound_delay_is_said_at_once() -> None:
    """"stop at ph0, followed by ph1" is a sequence: no word says that ph1 comes at once."""
    from clarinav.language.translate.recognise import says_at_once

    assert not says_at_once("stop at ph0 , followed by ph1")
    assert says_at_once("whenever you reach ph0 , go to ph1 next")
    assert says_at_once("ph0 at step t means ph1 at step t+1")
    assert says_at_once("every time you hit ph0 , go straight to ph1")
