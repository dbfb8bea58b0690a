"""The LTL GBNF grammar admits formulas over the given atoms only; checked with Spot where available."""

from __future__ import annotations

import json

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from clarinav.llm import gbnf_checker, ltl_answer_gbnf, ltl_answer_schema, ltl_gbnf, parse_json_answer

ATOMS = ["kitchen", "bath", "hall_2", "f", "true_room", "xor_a"]  # keyword prefixes must stay atoms
CHECK = gbnf_checker(ltl_gbnf(ATOMS))

ACCEPTED = [
    "F kitchen", "Fkitchen", "G !bath", "F kitchen & G !bath", "(kitchen U bath) -> X hall_2",
    "!(kitchen | bath)", "kitchen R bath", "kitchen W bath", "kitchen M bath", "kitchen <-> bath",
    "true", "false", "G(F kitchen)", "F (kitchen & F (bath & F hall_2))", "GF kitchen", "F f", "X X f",
    "( kitchen )", "!true -> false", "Ftrue_room", "G xor_a U true",
]
REJECTED = [
    "", "F garage", "F Kitchen", "kitchenUbath", "kitchen  & bath", "F  kitchen", "(kitchen", "kitchen)",
    "kitchen bath", "F", "kitchen &", "& bath", "kitchen => bath", "F kitchen.", " F kitchen",
    "F kitchen\n", "kitchen xor bath", "[]kitchen", "F(kitchen))", "kitchen U  bath", "1", "F kitchen_2",
]


@pytest.mark.parametrize("text", ACCEPTED)
def test_formulas_are_accepted(text):
    assert CHECK.error(text) is None


@pytest.mark.parametrize("text", REJECTED)
def test_non_formulas_and_unknown_atoms_are_rejected(text):
    assert CHECK.error(text) is not None


@pytest.mark.parametrize("bad", [[], ["Kitchen"], ["true"], ["xor"], ["2nd_floor"], ["room-1"], "kitchen"])
def test_atoms_must_be_spot_safe_region_ids(bad):
    with pytest.raises((ValueError, TypeError)):
        ltl_gbnf(bad)


def formulas(depth: int = 3) -> st.SearchStrategy[str]:
    leaves = st.sampled_from([*ATOMS, "true", "false"])

    def extend(inner: st.SearchStrategy[str]) -> st.SearchStrategy[str]:
        unary = st.tuples(st.sampled_from(["!", "F", "G", "X"]), st.sampled_from(["", " "]), inner).map(
            lambda t: f"{t[0]}{t[1]}({t[2]})")
        binary = st.tuples(inner, st.sampled_from(["&", "|", "->", "<->", "U", "R", "W", "M"]), inner).map(
            lambda t: f"({t[0]}) {t[1]} ({t[2]})")
        return unary | binary

    return st.recursive(leaves, extend, max_leaves=8)


@settings(max_examples=60, deadline=None, derandomize=True)
@given(formulas())
def test_generated_formulas_are_accepted_and_parse_in_spot(text):
    spot = pytest.importorskip("spot")
    assert CHECK.error(text) is None, text
    atoms = {str(a) for a in spot.atomic_prop_collect(spot.formula(text))}
    assert atoms <= set(ATOMS)


TOKENS = [*ATOMS, "garage", "true", "false", "!", "F", "G", "X", "U", "R", "&", "|", "->", "<->", "(", ")"]
TOKEN_SOUP = st.lists(st.tuples(st.sampled_from(TOKENS), st.sampled_from(["", " ", " ", "  "])), min_size=1,
                      max_size=9).map(lambda parts: "".join(token + gap for token, gap in parts).rstrip())


@settings(max_examples=300, deadline=None, derandomize=True)
@given(TOKEN_SOUP)
def test_every_accepted_string_is_a_spot_formula_over_the_atoms(text):
    """Soundness: random token soup the grammar lets through is always valid Spot LTL over ATOMS."""
    spot = pytest.importorskip("spot")
    if CHECK.error(text) is None:
        atoms = {str(a) for a in spot.atomic_prop_collect(spot.formula(text))}
        assert atoms <= set(ATOMS), text


def test_spot_canonical_output_is_accepted_where_it_is_spaced_canonically():
    spot = pytest.importorskip("spot")
    for text in ["F kitchen & G !bath", "(kitchen U bath) -> X hall_2", "G(kitchen -> F bath)"]:
        assert CHECK.error(str(spot.formula(text))) is None


def test_answer_grammar_constrains_the_formula_inside_json():
    check = gbnf_checker(ltl_answer_gbnf(["kitchen", "bath"]))
    good = json.dumps({"ltl": "F kitchen & G !bath", "english": "reach the kitchen, never the \"bath\""})
    assert check.error(good) is None
    assert parse_json_answer(good, ltl_answer_schema())["ltl"] == "F kitchen & G !bath"
    assert check.error('{"ltl": "F garage", "english": "x"}') is not None
    assert check.error('{"english": "x", "ltl": "F bath"}') is not None
    assert check.error('{"ltl": "F bath", "english": "line\nbreak"}') is not None
