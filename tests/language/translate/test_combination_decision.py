"""The decision of one pattern or several (combination_decision.py), and what the translator does with it: a
command that states several patterns is never answered with one pattern's reading. The commands below are the
team's own, in several styles, and in no training data."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from sklearn.base import clone

from clarinav.language.translate import EmbeddedTranslator, TranslationError
from clarinav.ltl import patterns as catalogue
from clarinav.language.translate.combination_decision import (
    COMBINATION,
    SINGLE,
    CombinationClassifier,
    default_classifier,
    features,
)
from clarinav.language.translate.combinations import then
from clarinav.language.translate.mission_model import MissionReading
from clarinav.ltl import Atom, Eventually, conj, to_spot
from clarinav.world import load_world

spot = pytest.importorskip("spot")
ROOT = Path(__file__).resolve().parents[3]
HOUSE = load_world(ROOT / "worlds" / "house.yaml")
HARBOR = load_world(ROOT / "data" / "patterns" / "harbor_town.yaml")
K, G, Y, L, B = "the kitchen", "the garden", "the garage", "the living room", "the master bedroom"
k, g, y, lv, bd = (Atom(n) for n in ("kitchen", "garden", "garage", "living_room", "master_bedroom"))
LIB, CAT, MKT, BAK = "Riverside Public Library", "Saint Anne Cathedral", "Harbor Fish Market", "Old Mill Bakery"
lib, cat, mkt, bak = (Atom(n) for n in ("riverside_public_library", "saint_anne_cathedral", "harbor_fish_market",
                                        "old_mill_bakery"))


@pytest.fixture(scope="module")
def translator() -> EmbeddedTranslator:
    return EmbeddedTranslator().load()


def test_the_classifier_follows_the_estimator_api() -> None:
    texts = ["go to ph0", "visit ph0 and ph1", "keep visiting ph0 forever", "never enter ph0",
             "patrol ph0; never enter ph1", "keep visiting ph0. Whenever you reach ph1, go to ph2 afterwards",
             "visit ph0 twice, then ph1", "stay out of ph2 and keep checking ph0 and ph1"]
    labels = [SINGLE] * 4 + [COMBINATION] * 4
    model = CombinationClassifier(C=2.0, threshold=0.5).fit(texts, labels)
    assert clone(model).get_params() == {"C": 2.0, "threshold": 0.5, "seed": 0}
    assert hasattr(model, "classifier_") and hasattr(model, "vectorizer_")
    assert set(model.predict(texts)) <= {SINGLE, COMBINATION}
    assert model.predict_proba(texts).shape == (8, 2)


def test_the_features_see_the_clauses_and_their_cues() -> None:
    several = features("keep visiting ph0; whenever you reach ph1, go to ph2 right after")
    assert several["parts"] == 2 and several["disjoint"] == 1.0 and several["parts_with_family"] == 2
    assert features("visit ph0, ph1, and ph2")["parts"] == 1


@pytest.mark.parametrize("lifted", [
    "Keep patrolling ph0 and ph1. ph2 is closed for repairs, so never go in there.",
    "Two things: visit ph0 exactly twice, and stay away from ph1 the whole time.",
    "whenever ph0 gets visited, head to ph1 afterwards; on top of that, keep making rounds of ph2",
])
def test_the_shipped_classifier_calls_new_combinations_so(lifted: str) -> None:
    assert default_classifier(progress=False).probability(lifted) >= 0.5


@pytest.mark.parametrize("lifted", [
    "go to ph0, then ph1, then ph2",
    "keep visiting ph0 and ph1 forever",
    "never enter ph0",
    "whenever you reach ph0, go to ph1 afterwards",
    "do not leave ph0 until you reach ph1",
    "visit ph0 at most twice",
])
def test_the_shipped_classifier_leaves_single_patterns_alone(lifted: str) -> None:
    assert default_classifier(progress=False).probability(lifted) < 0.5


# New combinations, several styles: each is translated right, or refused; never wrong.
NEW = [
    (HOUSE, f"Keep patrolling {K} and {G}. {Y} is closed for repairs, so never go in there.",
     conj(catalogue.patrolling([k, g]), catalogue.global_avoidance([y]))),
    (HOUSE, f"Two things: visit {K} exactly twice, and stay away from {G} the whole time.",
     conj(catalogue.exact_restricted_avoidance(k, 2), catalogue.global_avoidance([g]))),
    (HOUSE, f"first drop by {L} three times; once that's done, go on to {B}",
     then(catalogue.lower_restricted_avoidance(lv, 3), Eventually(bd))),  # a count of one of two places: parts
    (HARBOR, f"whenever {CAT} gets visited, head to {MKT} afterwards; on top of that, keep making rounds of {LIB}",
     conj(catalogue.delayed_reaction(cat, mkt), catalogue.patrolling([lib]))),
    (HARBOR, f"- never set foot in {BAK}\n- go by {LIB}, {CAT} and {MKT} in whatever order",
     conj(catalogue.global_avoidance([bak]), catalogue.visit([lib, cat, mkt]))),
    (HOUSE, f"keep circling {K}, {G} and {L} over and over, but {Y} is strictly off-limits",
     conj(catalogue.patrolling([k, g, lv]), catalogue.global_avoidance([y]))),
]


@pytest.mark.parametrize("world, text, expected", NEW)
def test_new_combinations_are_read_right_or_refused(translator: EmbeddedTranslator, world, text: str,  # type: ignore[no-untyped-def]
                                                    expected) -> None:
    try:
        result = translator.translate(text, world)
    except TranslationError:
        return
    assert spot.are_equivalent(spot.formula(result.ltl), spot.formula(to_spot(expected))), (result.ltl,
                                                                                           result.translator)


class SureOfOnePattern:
    """The shipped mission model, except that it reads the whole sentence `whole` as `reading`, surely."""

    def __init__(self, model, whole: str, reading: MissionReading) -> None:  # type: ignore[no-untyped-def]
        self.model, self.whole, self.reading = model, whole, reading

    def probabilities(self, lifted: str) -> dict[str, float]:
        if lifted == self.whole:
            return {self.reading.pattern: 0.99, "other": 0.01}
        return self.model.probabilities(lifted)

    def read(self, lifted: str, probabilities=None):  # type: ignore[no-untyped-def]
        return self.reading if lifted == self.whole else self.model.read(lifted, probabilities)


@pytest.mark.parametrize("places", [("p0", "p1", "p2"), ("p0", "p1")])
def test_a_one_pattern_reading_that_leaves_a_clause_or_a_place_out_is_not_returned(
        translator: EmbeddedTranslator, places: tuple[str, ...]) -> None:
    """"Keep visiting a; whenever you reach b, go to c afterwards" read surely as one patrol of all three
    places leaves the rule unexplained; read as a patrol of two, it drops c too. Neither is returned."""
    text = f"keep visiting {K}; whenever you reach {G}, go to {Y} afterwards"
    whole = "keep visiting ph0 ; whenever you reach ph1 , go to ph2 afterwards"
    from clarinav.language.translate.lifting import lift_instruction

    assert lift_instruction(text, HOUSE).lifted == whole
    sure = SureOfOnePattern(translator.mission, whole, MissionReading("patrolling", places, None, 0.99))
    guarded = EmbeddedTranslator(model=translator.model, mission=sure, decider=translator.decider)  # type: ignore[arg-type]
    try:
        result = guarded.translate(text, HOUSE)
    except TranslationError:
        return
    assert not result.translator.startswith("embedded:mission")
    expected = conj(catalogue.patrolling([k]), catalogue.delayed_reaction(g, y))
    assert spot.are_equivalent(spot.formula(result.ltl), spot.formula(to_spot(expected)))


@pytest.mark.parametrize("lifted", [
    "Rule: each time you reach ph0, be at ph1 right at the next step. Task: do rounds of ph2 followed by ph3, forever.",
    "Patrol ph0 and ph1 forever; visit ph2 at least three times.",
    "Wait at ph0 until you reach ph1. Keep visiting ph2 and ph3 forever.",
    "whenever you get to ph0 , go to ph1 afterwards ; and keep patrolling ph2 .",
])
def test_clauses_of_different_kinds_over_their_own_places_are_several(lifted: str) -> None:
    from clarinav.language.translate.combination_decision import separate_patterns

    assert separate_patterns(lifted)


@pytest.mark.parametrize("lifted", [
    "every time you stop by ph0 , make sure you swing by ph1 at some point after .",
    "Stay at ph0 ; the waiting ends when you reach ph1 .",
    "Once you have reached ph0 , make your way to ph1 ; when you get there , go on to ph2 .",
    "Keep visiting ph0 and ph1 forever ; whenever you reach ph1 , go to ph0 next .",  # the rule shares the places
    "Go to ph0 . After that ph1 . Only once each .",
    "Visit ph0 , then ph1 , then ph2 , and never enter ph3 .",  # a prohibition is no pattern of its own kind here
])
def test_one_pattern_in_several_clauses_is_not(lifted: str) -> None:
    from clarinav.language.translate.combination_decision import separate_patterns

    assert not separate_patterns(lifted)


@pytest.mark.parametrize("lifted", [
    "reach ph0 ; and whenever you reach ph0 , be at ph1 next",  # the two share ph0
    "Go to ph2 . Whenever you are in ph0 , go to ph1 afterwards .",
    "Head over to ph0 . Once you have been to ph0 , never enter ph1 again .",
])
def test_a_visit_beside_a_rule_that_asks_for_none_is_several(lifted: str) -> None:
    from clarinav.language.translate.combination_decision import visit_beside_rule

    assert visit_beside_rule(lifted)


@pytest.mark.parametrize("lifted", [
    "whenever you reach ph0 , go to ph1 next",
    "visit ph0 and ph1 , but don't show up at ph1 if you haven't been to ph0 yet",  # a precedence: one ordered visit
    "Go to ph0 . After that ph1 . Only once each .",
    "Keep visiting ph0 and ph1 forever ; whenever you reach ph1 , go to ph0 next .",
])
def test_a_rule_alone_or_a_precedence_is_not_a_visit_beside_a_rule(lifted: str) -> None:
    from clarinav.language.translate.combination_decision import visit_beside_rule

    assert not visit_beside_rule(lifted)


def test_no_single_pattern_wording_is_a_visit_beside_a_rule() -> None:
    from clarinav.language.translate.combination_decision import visit_beside_rule

    root = Path(__file__).resolve().parents[3]
    fired = []
    for line in (root / "data" / "pattern_wordings.jsonl").read_text("utf-8").splitlines():
        wording = json.loads(line)["wording"].replace("{L}", "ph0 , ph1 and ph2")
        for i, slot in enumerate("ABCDE"):
            wording = wording.replace("{" + slot + "}", f"ph{i}")
        if visit_beside_rule(wording):
            fired.append(wording)
    assert not fired
