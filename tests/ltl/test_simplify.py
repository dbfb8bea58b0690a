"""simplify: equivalence (decided by our DFA; the Spot tests also compare simplify(f) with f), size,
determinism, and the individual rules."""

from __future__ import annotations

import itertools

import pytest
from hypothesis import HealthCheck, given, settings

from clarinav.ltl import equivalent, parse, simplify
from formula_strategies import formulas

SETTINGS = {"derandomize": True, "deadline": None, "suppress_health_check": [HealthCheck.too_slow]}
SETS = tuple(frozenset(s) for r in range(3) for s in itertools.combinations("ab", r))


@settings(max_examples=300, **SETTINGS)
@given(formulas(("a", "b"), max_size=14))
def test_simplify_preserves_meaning_and_never_grows(f):
    g = simplify(f)
    assert g.size <= f.size
    verdict = equivalent(f, g, SETS)
    assert verdict.equivalent, f"{f} -> {g}, differ on {verdict.counterexample}"
    assert simplify(f) == g  # deterministic
    assert simplify(g) == g  # a fixpoint


@pytest.mark.parametrize(
    "before, after",
    [
        ("!!a", "a"),
        ("!true", "false"),
        ("a & true", "a"),
        ("a & false & b", "false"),
        ("a | true", "true"),
        ("a | false | b", "a | b"),
        ("a & b & a", "a & b"),
        ("a & !a", "false"),
        ("F a | !F a", "true"),
        ("a & (a | b)", "a"),
        ("a | (b & a)", "a"),
        ("F F a", "F a"),
        ("G G a", "G a"),
        ("F(a U b)", "F b"),
        ("G(a R b)", "G b"),
        ("true U a", "F a"),
        ("false U a", "a"),
        ("a U false", "false"),
        ("false R a", "G a"),
        ("true R a", "a"),
        ("a W false", "G a"),
        ("a M true", "F a"),
        ("a U a", "a"),
        ("X false", "false"),
        ("N true", "true"),
        ("X true", "X true"),  # not valid in LTLf: it says "there is a next position"
        ("N false", "N false"),
        ("a -> false", "!a"),
        ("true -> a", "a"),
        ("a -> a", "true"),
        ("false <-> a", "!a"),
        ("true xor a", "!a"),
        ("a xor a", "false"),
        ("G !a & F(b & F(c & true))", "G !a & F(b & F c)"),
        ("F(a & F(b & F c))", "F(a & F(b & F c))"),
    ],
)
def test_rules(before, after):
    assert simplify(parse(before)) == parse(after)
