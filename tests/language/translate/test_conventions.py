"""Labelling conventions: learned per map and construction, pooled for new maps only where they can apply."""

from __future__ import annotations

from clarinav.language.translate.conventions import Conventions, operators
from clarinav.ltl import Formula, parse

UNTIL_READING = parse("!p1 U p0")
AVOID_LABEL = parse("F p0 & G !p1")
SWAPPED = parse("!p0 U p1")


def without_counts(world: str, labels: list[Formula]) -> Conventions:
    n = len(labels)
    return Conventions().learn([world] * n, ["VISIT ph0 WITHOUT ph1"] * n, [UNTIL_READING] * n, labels)


def test_a_majority_label_other_than_the_grammar_reading_is_the_convention() -> None:
    conventions = without_counts("drone", [AVOID_LABEL] * 3 + [UNTIL_READING, SWAPPED])
    assert conventions.usual("drone", "VISIT ph0 WITHOUT ph1", UNTIL_READING) == AVOID_LABEL
    assert conventions.usual("drone", "VISIT ph0 WITHOUT ph1", UNTIL_READING, share=0.9) is None
    assert conventions.prefers("drone", UNTIL_READING, AVOID_LABEL)
    assert conventions.usual("drone", "VISIT ph0 THEN ph1", UNTIL_READING) is None


def test_a_tie_or_a_single_example_is_no_convention() -> None:
    assert without_counts("drone", [AVOID_LABEL, UNTIL_READING]).usual("drone", "VISIT ph0 WITHOUT ph1",
                                                                       UNTIL_READING) is None
    assert without_counts("drone", [UNTIL_READING] * 3).usual("drone", "VISIT ph0 WITHOUT ph1",
                                                              UNTIL_READING) is None
    assert without_counts("drone", [AVOID_LABEL]).usual("drone", "VISIT ph0 WITHOUT ph1", UNTIL_READING) is None


def test_conventions_stay_with_their_map_when_it_was_seen() -> None:
    conventions = without_counts("drone", [AVOID_LABEL] * 3)
    conventions.learn(["office"] * 3, ["VISIT ph0 WITHOUT ph1"] * 3, [UNTIL_READING] * 3, [UNTIL_READING] * 3)
    assert conventions.usual("office", "VISIT ph0 WITHOUT ph1", UNTIL_READING) is None
    assert conventions.usual("drone", "VISIT ph0 WITHOUT ph1", UNTIL_READING) is not None


def test_a_new_map_pools_only_sets_that_could_have_written_the_reading() -> None:
    no_until = without_counts("cleanup", [AVOID_LABEL] * 5)
    assert no_until.usual("new_map", "VISIT ph0 WITHOUT ph1", UNTIL_READING) is None
    with_until = without_counts("drone", [AVOID_LABEL] * 5 + [SWAPPED])
    assert with_until.usual("new_map", "VISIT ph0 WITHOUT ph1", UNTIL_READING) == AVOID_LABEL


def test_operators_name_every_operator_kind() -> None:
    assert operators(UNTIL_READING) == {"Until", "Not"}
    assert operators(AVOID_LABEL) == {"And", "Eventually", "Always", "Not"}
    assert operators(parse("p0")) == frozenset()
