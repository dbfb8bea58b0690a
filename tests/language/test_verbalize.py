"""verbalize: natural wording for the usual shapes, a literal reading for everything else."""

from __future__ import annotations

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from clarinav.language.verbalize import verbalize
from clarinav.ltl import Always, And, Atom, Eventually, Next, Not, Or, Release, Until, WeakNext, WeakUntil, parse
from clarinav.world import load_world, world_from_dict

PAPER = load_world("worlds/paper.yaml")


@pytest.mark.parametrize("ltl, english", [
    ("F(green_room & F red_room) & G !blue_room",
     "Go to the green room, then the red room, and never enter the blue room."),
    ("F red_room & F green_room", "Visit the red room and the green room in any order."),
    ("!blue_room U green_room", "Do not enter the blue room until you reach the green room."),
    ("F(red_room | green_room)", "Go to either the red room or the green room."),
    ("G hall & F red_room", "Go to the red room, and stay in the hall."),
    ("F(red_room & F(hall & F start_area))", "Go to the red room, then the hall, then the start area."),
])
def test_common_shapes_read_naturally(ltl: str, english: str) -> None:
    assert verbalize(parse(ltl), PAPER) == english


def test_unusual_nesting_is_read_literally() -> None:
    text = verbalize(parse("G(red_room -> X green_room)"), PAPER)
    assert "the red room" in text and "the green room" in text and "next" in text


ATOMS = st.sampled_from([Atom(i) for i in PAPER.ids])
FORMULAS = st.recursive(ATOMS, lambda inner: st.one_of(
    inner.map(Not), inner.map(Eventually), inner.map(Always), inner.map(Next), inner.map(WeakNext),
    st.tuples(inner, inner).map(lambda p: Until(*p)), st.tuples(inner, inner).map(lambda p: Release(*p)),
    st.tuples(inner, inner).map(lambda p: WeakUntil(*p)), st.tuples(inner, inner).map(lambda p: And(*p)),
    st.tuples(inner, inner).map(lambda p: Or(*p))), max_leaves=6)


@settings(max_examples=100, deadline=None)
@given(FORMULAS)
def test_every_formula_gets_a_sentence_naming_its_regions(formula) -> None:
    text = verbalize(formula, PAPER)
    assert text.endswith(".") and text[0].isupper()
    for atom in formula.atoms():
        assert PAPER.region(atom).name in text


def test_names_take_articles_like_grounding_describe() -> None:
    world = world_from_dict({"name": "names", "bounds": [[0, 0], [3, 1]], "start": "dock", "regions": [
        {"id": "maria", "name": "Maria's office", "shape": {"box": [[0, 0], [1, 1]]}},
        {"id": "aisle_2", "name": "aisle 2", "shape": {"box": [[1, 0], [2, 1]]}},
        {"id": "dock", "name": "loading dock", "shape": {"box": [[2, 0], [3, 1]]}}]})
    assert verbalize(parse("F(maria & F aisle_2) & G !dock"), world) == (
        "Go to Maria's office, then aisle 2, and never enter the loading dock.")
