"""The catalogue's templates, checked against the formulas of Menghi et al.'s patterns as NL-to-LTL work labels
them (written out here by hand), by LTL equivalence over infinite traces (Spot)."""

from __future__ import annotations

import pytest

from clarinav.ltl import patterns
from clarinav.ltl import Atom, to_spot

spot = pytest.importorskip("spot")

A, B, C, D = (Atom(name) for name in "abcd")
EXPECTED = [
    ("visit", [A, B, C], None, "F a & F b & F c"),
    ("sequenced_visit", [A, B, C], None, "F(a & F(b & F c))"),
    ("ordered_visit", [A, B, C], None, "(!b U a) & (!c U b) & F c"),
    ("strictly_ordered_visit", [A, B, C], None,
     "(!b U a) & (!c U b) & F c & (!a U (a U (!a U b))) & (!b U (b U (!b U c)))"),
    ("fair_visit", [A, B], None, "F a & F b & G(a -> (a W (!a & (!a W b)))) & G(b -> (b W (!b & (!b W a))))"),
    ("patrolling", [A, B, C], None, "G F a & G F b & G F c"),
    ("sequenced_patrolling", [A, B], None, "G F a & G F b"),
    ("ordered_patrolling", [A, B], None, "G F(a & F b) & (!b U a) & G(b -> (b W (!b & (!b W a))))"),
    ("strictly_ordered_patrolling", [A, B], None,
     "G F(a & F b) & (!b U a) & G(b -> (b W (!b & (!b W a)))) & G(a -> (a W (!a & (!a W b))))"),
    ("fair_patrolling", [A, B], None,
     "G(F a & F b) & G(a -> (a W (!a & (!a W b)))) & G(b -> (b W (!b & (!b W a))))"),
    ("past_avoidance", [A, B], None, "!a U b"),
    ("global_avoidance", [A, B, C], None, "G !a & G !b & G !c"),
    ("future_avoidance", [A, B], None, "G(a -> X G !b)"),
    ("lower_restricted_avoidance", [A], 1, "F a"),
    ("lower_restricted_avoidance", [A], 2, "F(a & (a U (!a & (!a U F a))))"),
    ("upper_restricted_avoidance", [A], 1, "!F(a & (a U (!a & (!a U F a))))"),
    ("exact_restricted_avoidance", [A], 1, "!a U (a & (a U G !a))"),
    ("exact_restricted_avoidance", [A], 2, "!a U (a & (a U (!a & (!a U (a & (a U G !a))))))"),
    ("instantaneous_reaction", [A, B], None, "G(a -> b)"),
    ("delayed_reaction", [A, B], None, "G(a -> F b)"),
    ("prompt_reaction", [A, B], None, "G(a -> X b)"),
    ("bound_reaction", [A, B], None, "G(a <-> b)"),
    ("bound_delay", [A, B], None, "G(a <-> X b)"),
    ("wait", [A, B], None, "a U b"),
]


@pytest.mark.parametrize("name, places, count, expected", EXPECTED, ids=lambda v: v if isinstance(v, str) else "")
def test_template_matches_the_published_formula(name, places, count, expected) -> None:
    built = patterns.build(name, places, count)
    assert spot.are_equivalent(spot.formula(to_spot(built)), spot.formula(expected)), to_spot(built)


def test_every_pattern_of_the_catalogue_is_checked() -> None:
    assert {name for name, *_ in EXPECTED} == set(patterns.PATTERNS)


@pytest.mark.parametrize("n", range(1, patterns.MAX_COUNT + 1))
def test_counts_nest_as_at_least_and_at_most(n: int) -> None:
    at_least = spot.formula(to_spot(patterns.lower_restricted_avoidance(A, n)))
    at_most = spot.formula(to_spot(patterns.upper_restricted_avoidance(A, n)))
    exact = spot.formula(to_spot(patterns.exact_restricted_avoidance(A, n)))
    leaves = spot.formula("F G !a")
    assert spot.are_equivalent(exact, spot.formula_And([at_least, at_most, leaves]))
    if n < patterns.MAX_COUNT:
        more = spot.formula(to_spot(patterns.lower_restricted_avoidance(A, n + 1)))
        assert spot.are_equivalent(at_most, spot.formula_Not(more))


def test_counts_outside_one_to_five_are_rejected() -> None:
    with pytest.raises(ValueError):
        patterns.lower_restricted_avoidance(A, 6)
    with pytest.raises(ValueError):
        patterns.build("wait", [A, B, C])
