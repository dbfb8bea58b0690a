"""clarinav.ltl on the acceptance worlds' alphabets: DFA, evaluator and equivalence agree; errors name columns."""

from __future__ import annotations

import random

import pytest

from clarinav.ltl import LTLSyntaxError, equivalent, evaluate, parse, simplify, to_dfa, to_spot
from clarinav.world import load_world

from .conftest import world
from .test_translate import CASES

FORMULAS = sorted({formula for _, _, acceptable in CASES for formula in acceptable})


@pytest.mark.parametrize("world_name", ["warehouse", "university", "apartment"])
def test_dfa_evaluator_and_simplifier_agree_on_random_traces(world_name):
    ids = load_world(world(world_name)).ids
    rng = random.Random(20261213)
    formulas = [parse(text) for text in FORMULAS if set(parse(text).atoms()) <= set(ids)]
    assert len(formulas) >= 8
    for formula in formulas:
        dfa = to_dfa(formula, ids)
        simpler = simplify(formula)
        assert equivalent(formula, simpler, ids)
        assert parse(to_spot(formula)) == formula or equivalent(parse(to_spot(formula)), formula, ids)
        for _ in range(150):
            trace = [rng.choice(ids) for _ in range(rng.randint(1, 8))]
            expected = evaluate(formula, trace)
            assert dfa.accepts(trace) == expected, (to_spot(formula), trace)
            assert evaluate(simpler, trace) == expected


def test_equivalence_gives_a_counterexample_that_separates():
    ids = load_world(world("apartment")).ids
    until, avoid = parse("!living_room U bedroom"), parse("F bedroom & G !living_room")
    verdict = equivalent(until, avoid, ids)
    assert not verdict
    trace = list(verdict.counterexample)
    assert evaluate(until, trace) != evaluate(avoid, trace)


def test_sequence_is_not_conjunction():
    ids = load_world(world("warehouse")).ids
    assert not equivalent(parse("F(aisle_1 & F aisle_2)"), parse("F aisle_1 & F aisle_2"), ids)
    assert evaluate(parse("F aisle_1 & F aisle_2"), ["aisle_2", "aisle_1"])
    assert not evaluate(parse("F(aisle_1 & F aisle_2)"), ["aisle_2", "aisle_1"])


def test_finite_trace_next_is_strong():
    assert not evaluate(parse("X kitchen"), ["kitchen"])
    assert evaluate(parse("X kitchen"), ["hallway", "kitchen"])


@pytest.mark.parametrize(("text", "column"), [("F aisle_1)", 10), ("aisle_1 U U aisle_2", 11),
                                              ("G (kitchen | | study)", 14)])
def test_syntax_errors_point_at_the_column(text, column):
    with pytest.raises(LTLSyntaxError) as error:
        parse(text)
    assert f"column {column}" in str(error.value)


def test_unfinished_formula_is_a_syntax_error():
    with pytest.raises(LTLSyntaxError):
        parse("F (kitchen &")
