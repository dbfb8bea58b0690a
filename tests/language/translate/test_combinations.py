"""Commands that combine mission patterns: split into parts, each read as one pattern, conjoined (or sequenced
with "then"); single-pattern sentences are never split; what cannot be read part by part is refused. The
sentences are the team's own, not the writers' of data/combination_wordings.jsonl."""

from __future__ import annotations

from pathlib import Path

import pytest

from clarinav.language.translate import EmbeddedTranslator, TranslationError
from clarinav.ltl import patterns as catalogue
from clarinav.language.translate.combination_wordings import load_combination_wordings, part_formula
from clarinav.language.translate.combinations import split, then
from clarinav.ltl import Always, Atom, Eventually, Not, conj, to_spot
from clarinav.world import load_world

spot = pytest.importorskip("spot")
ROOT = Path(__file__).resolve().parents[3]
HOUSE = load_world(ROOT / "worlds" / "house.yaml")
HARBOR = load_world(ROOT / "data" / "patterns" / "harbor_town.yaml")
a, b, c = (Atom(n) for n in ("a", "b", "c"))


def same(left, right) -> bool:  # type: ignore[no-untyped-def]
    return spot.are_equivalent(spot.formula(to_spot(left)), spot.formula(to_spot(right)))


@pytest.mark.parametrize("lifted, parts", [
    ("patrol ph0 and ph1, and never enter ph2", [("patrol ph0 and ph1", False), ("never enter ph2", False)]),
    ("Never enter ph2. Keep an eye on ph0 and ph1 forever.",
     [("Never enter ph2", False), ("Keep an eye on ph0 and ph1 forever", False)]),
    ("1) check ph0 at least twice 2) stay clear of ph1",
     [("check ph0 at least twice", False), ("stay clear of ph1", False)]),
    ("go round ph0 and, without ever entering ph2, ph1", [("go round ph0 and ph1", False),
                                                          ("without ever entering ph2", False)]),
    ("stop at ph0 three times; after that, head to ph1", [("stop at ph0 three times", False), ("head to ph1", True)]),
    ("Keep visiting ph0. Meanwhile, whenever you pass ph1, go to ph2 right after.",
     [("Keep visiting ph0", False), ("whenever you pass ph1, go to ph2 right after", False)]),
    ("Step one: ph0. Step two: ph1. Step three: ph2.", [("ph0", False), ("ph1", True), ("ph2", True)]),
    ("First stop: ph0. Second stop: ph1.", [("ph0", False), ("ph1", True)]),
    ("To start, visit ph0. Once that is done, go on to ph1. To finish, visit ph2.",
     [("visit ph0", False), ("go on to ph1", True), ("visit ph2", True)]),
])
def test_combinations_split_into_their_parts(lifted: str, parts: list[tuple[str, bool]]) -> None:
    assert [(p.lifted, p.then) for p in split(lifted)] == parts


@pytest.mark.parametrize("lifted", [
    "go to ph0 and then ph1",
    "visit ph0, ph1, and ph2",
    "do not leave ph0 until you reach ph1",
    "whenever you reach ph0, go to ph1 afterwards",
    "if you see ph0 then go to ph1",
    "visit ph1, but only after ph0",
    "go to ph0, then ph1, then ph2, each only once",
    "visit ph0, then ph1, then ph2, repeating forever, never one out of order",
    "Go to ph0, ph1 and ph2. Do it in this order.",
    "Route ph0 then ph1 then ph2; each location one visit only.",
    "At ph0? Then be at ph1 right after.",
    "whenever you are in ph0, be in ph1 at the same time",
    "Go to ph0. After that ph1. Only once each.",  # the strictness is about the whole sequence
    "Visit ph0. Then visit ph1. Then visit ph2. Do not visit any of them twice.",
])
def test_single_pattern_sentences_stay_whole(lifted: str) -> None:
    """No split, or only into a sequence of plain visits that means what the sentence means."""
    parts = split(lifted)
    assert len(parts) == 1 or all(p.then for p in parts[1:]) and len(parts) == len(set(
        p for q in parts for p in q.places)), [(p.lifted, p.then) for p in parts]


def test_then_nests_the_next_part_into_the_last_visit() -> None:
    twice_then_b = then(catalogue.lower_restricted_avoidance(a, 2), Eventually(b))
    spelled = spot.formula("F(a & F(!a & F(a & F b)))")
    assert spot.are_equivalent(spot.formula(to_spot(twice_then_b)), spelled)
    either_order = then(catalogue.visit([a, b]), Eventually(c))  # either place may come last
    assert not same(either_order, catalogue.sequenced_visit([a, b, c]))
    assert spot.are_equivalent(spot.formula(to_spot(either_order)), spot.formula("F(a & F(b & F c)) | F(b & F(a & F c))"))
    ordered = then(catalogue.ordered_visit([a, b]), Always(Not(c)))
    assert spot.are_equivalent(spot.formula(to_spot(ordered)), spot.formula("(!b U a) & F(b & G !c)"))
    assert then(catalogue.patrolling([a]), Eventually(b)) is None
    assert then(catalogue.delayed_reaction(a, b), Eventually(c)) is None
    exactly = then(catalogue.exact_restricted_avoidance(a, 1), Eventually(b))
    assert spot.are_equivalent(spot.formula(to_spot(exactly)), spot.formula(
        to_spot(conj(Eventually(conj(a, Eventually(b))), catalogue.upper_restricted_avoidance(a, 1),
                     Eventually(Always(Not(a)))))))


K, G, Y, L = "the kitchen", "the garden", "the garage", "the living room"
LIB, CAT, MKT, BAK = "Riverside Public Library", "Saint Anne Cathedral", "Harbor Fish Market", "Old Mill Bakery"
k, g, y, lv = (Atom(n) for n in ("kitchen", "garden", "garage", "living_room"))
lib, cat, mkt, bak = (Atom(n) for n in ("riverside_public_library", "saint_anne_cathedral", "harbor_fish_market",
                                        "old_mill_bakery"))

COMBINATIONS = [
    (HOUSE, f"keep checking {K} and {G}, and stay out of {Y} at all times",
     conj(catalogue.patrolling([k, g]), catalogue.global_avoidance([y]))),
    (HOUSE, f"Do not go into {Y}. Keep an eye on {K} and {G} forever.",
     conj(catalogue.patrolling([k, g]), catalogue.global_avoidance([y]))),
    (HOUSE, f"stop at {K} twice, then head to {G}",
     then(catalogue.lower_restricted_avoidance(k, 2), Eventually(g))),
    (HOUSE, f"keep going round {K} and {G}; every time you reach {G}, go to {Y} afterwards",
     conj(catalogue.patrolling([k, g]), catalogue.delayed_reaction(g, y))),
    (HARBOR, f"Keep visiting {LIB}. Meanwhile, whenever you are at {CAT}, be at {MKT} at the very next step.",
     conj(catalogue.patrolling([lib]), catalogue.prompt_reaction(cat, mkt))),  # read as one sequenced patrol, less surely
    (HARBOR, f"1) visit {LIB} at least three times 2) never set foot in {BAK}",
     conj(catalogue.lower_restricted_avoidance(lib, 3), catalogue.global_avoidance([bak]))),
    (HARBOR, f"go to {LIB} and {CAT} in any order; once both are done, patrol {MKT} forever",
     then(catalogue.visit([lib, cat]), catalogue.patrolling([mkt]))),
    (HOUSE, f"wait in {K} until you get to {G}, and never enter {Y}",
     conj(catalogue.wait(k, g), catalogue.global_avoidance([y]))),
    (HOUSE, f"keep visiting {K} and {G}, and do not go to {Y} more than once",  # a count, not "avoid"
     conj(catalogue.patrolling([k, g]), catalogue.upper_restricted_avoidance(y, 1))),
    (HARBOR, f"Please visit {LIB} exactly two times and also make it to {CAT}.",
     conj(catalogue.exact_restricted_avoidance(lib, 2), Eventually(cat))),
]


@pytest.fixture(scope="module")
def translator() -> EmbeddedTranslator:
    return EmbeddedTranslator().load()


@pytest.mark.parametrize("world, text, expected", COMBINATIONS)
def test_combinations_are_read_part_by_part(translator: EmbeddedTranslator, world, text: str, expected) -> None:  # type: ignore[no-untyped-def]
    result = translator.translate(text, world)
    assert spot.are_equivalent(spot.formula(result.ltl), spot.formula(to_spot(expected))), (result.ltl,
                                                                                           result.translator)


def test_a_combination_reads_back_as_its_parts(translator: EmbeddedTranslator) -> None:
    result = translator.translate(f"stop at {K} twice, then head to {G}", HOUSE)
    assert result.translator.startswith("embedded:combination:")
    assert result.english == "Visit the kitchen at least twice and after that, go to the garden."
    result = translator.translate(f"Keep visiting {LIB}. Meanwhile, whenever you are at {CAT}, be at {MKT} at the "
                                  "very next step.", HARBOR)
    assert result.english == ("Keep visiting Riverside Public Library forever, and whenever you reach Saint Anne "
                              "Cathedral, go to Harbor Fish Market next.")


def test_a_sequence_after_a_task_that_never_ends_is_no_combination() -> None:
    """"Patrol a, then b": a patrol has no end to follow, so the parts are not sequenced (the sentence is read
    again as one, and refused by the combination reader when that one part is no pattern it reads alone)."""
    from clarinav.language.translate.combinations import read_combination

    assert read_combination("keep checking ph0 and ph1 over and over; after that, stop at ph2 three times", None) is None


def test_a_part_read_without_confidence_refuses_the_combination(translator: EmbeddedTranslator) -> None:
    from clarinav.language.translate.combinations import read_combination

    assert read_combination("patrol ph0 and ph1, and flibber the ph2 wobbly", translator.mission) is None


def test_every_combination_wording_has_a_formula() -> None:
    for wording in load_combination_wordings():
        places = {slot: Atom(slot.lower()) for slot in wording.slots}
        for part in wording.parts:
            assert part_formula(part, places).atoms() <= {p.name for p in places.values()}
