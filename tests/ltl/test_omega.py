"""Infinite traces of regions (`clarinav.ltl.omega`) against Spot as the oracle.

- `stop_formula(f)` on a finite trace w (our LTLf evaluator) agrees with Spot's LTL acceptance of w·last^ω;
- `to_buchi(f)` run on a lasso word by a hand-written acceptance check agrees with Spot's word check;
- `ends_whenever_satisfiable(f)` is sound: on lassos that satisfy f, a prefix followed by staying does too.
"""

from __future__ import annotations

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from clarinav.ltl import Formula, Next, WeakNext, evaluate, parse
from clarinav.ltl.omega import (
    can_end,
    ends_whenever_satisfiable,
    has_next,
    infinite_text,
    lasso_word,
    stop_formula,
    to_buchi,
)
from formula_strategies import formulas

spot = pytest.importorskip("spot")

SETTINGS = {"derandomize": True, "deadline": None, "max_examples": 200,
            "suppress_health_check": [HealthCheck.too_slow, HealthCheck.filter_too_much,
                                     HealthCheck.large_base_example]}
ATOMS = ("a", "b", "c")
REGIONS = ("a", "b", "c", "d")          # d: a region no formula names


def spot_accepts(f: Formula, prefix: tuple[str, ...], cycle: tuple[str, ...]) -> bool:
    """Spot's verdict on prefix·cycle^ω (cycle empty: the last letter forever), letters full cubes."""
    automaton = spot.translate(spot.formula(infinite_text(f)))
    word = spot.parse_word(lasso_word(prefix, cycle, REGIONS), automaton.get_dict())
    return automaton.intersects(word.as_automaton())


def buchi_accepts(f: Formula, prefix: tuple[str, ...], cycle: tuple[str, ...]) -> bool:
    """Our tabulated Büchi automaton on a lasso word: is an accepting state on a cycle of the finite
    product (automaton state x position in the lasso) reachable?"""
    buchi = to_buchi(f, REGIONS)
    word = prefix + cycle
    loop_start = len(prefix)

    def successors(node: tuple[int, int]) -> set[tuple[int, int]]:
        state, position = node
        letter = buchi.class_of(word[position])
        following = position + 1 if position + 1 < len(word) else loop_start
        return {(t, following) for s, c, t in buchi.transitions if s == state and c == letter}

    def reach(starts: set[tuple[int, int]]) -> set[tuple[int, int]]:
        seen, todo = set(starts), list(starts)
        while todo:
            for nxt in successors(todo.pop()):
                if nxt not in seen:
                    seen.add(nxt)
                    todo.append(nxt)
        return seen

    # node (q, i): in state q, about to read position i of the lasso
    return any(node[0] in buchi.accepting and node in reach(successors(node))
               for node in reach({(buchi.initial, 0)}))


def _drivable(draw, length: int, before: str | None = None, closing: bool = False) -> tuple[str, ...]:
    """`length` regions, none twice in a row (nor equal to `before`); with `closing` the last also differs
    from the first, so the sequence can repeat."""
    out: list[str] = []
    for i in range(length):
        avoid = {out[-1] if out else before}
        if closing and i == length - 1:
            avoid.add(out[0])
        out.append(draw(st.sampled_from([r for r in REGIONS if r not in avoid])))
    return tuple(out)


@st.composite
def lassos(draw) -> tuple[tuple[str, ...], tuple[str, ...]]:
    prefix = _drivable(draw, draw(st.integers(1, 3)))
    return prefix, _drivable(draw, draw(st.integers(2, 4)), before=prefix[-1], closing=True)


@settings(**SETTINGS)
@given(formulas(ATOMS, max_size=9), st.data())
def test_stop_formula_on_a_trace_is_ltl_on_the_trace_then_staying(f: Formula, data) -> None:
    trace = data.draw(st.lists(st.sampled_from(REGIONS), min_size=1, max_size=5).map(tuple))
    assert evaluate(stop_formula(f), trace) == spot_accepts(f, trace, ()), (f, trace)


@settings(**SETTINGS)
@given(formulas(ATOMS, max_size=8), lassos())
def test_buchi_table_agrees_with_spot_on_lassos(f: Formula, lasso) -> None:
    prefix, cycle = lasso
    assert buchi_accepts(f, prefix, cycle) == spot_accepts(f, prefix, cycle), (f, prefix, cycle)


@settings(**SETTINGS)
@given(formulas(ATOMS, max_size=9), lassos())
def test_formulas_that_end_whenever_satisfiable_really_do(f: Formula, lasso) -> None:
    if not ends_whenever_satisfiable(f):
        return
    prefix, cycle = lasso
    if not spot_accepts(f, prefix, cycle):
        return
    unrolled = prefix + cycle * (f.size + 1)
    assert any(evaluate(stop_formula(f), unrolled[:n]) for n in range(1, len(unrolled) + 1)), (f, prefix, cycle)


def test_stop_formula_changes_only_next() -> None:
    for text in ("F a & G !b", "!a U b", "G F a", "F(a & F(!a & F a))", "G(a -> F b)"):
        f = parse(text)
        assert not has_next(f) and stop_formula(f) == f
    g = parse("G(a -> X b)")
    assert has_next(g) and stop_formula(g) != g
    assert not evaluate(stop_formula(g), ("c", "a"))          # cannot stop in a: the next step stays in a
    assert evaluate(stop_formula(g), ("c", "a", "b"))
    assert evaluate(stop_formula(parse("X a")), ("a",))        # LTLf's strong X fails here; staying makes it true
    assert not evaluate(parse("X a"), ("a",))
    assert infinite_text(WeakNext(parse("a"))) == infinite_text(Next(parse("a"))) == "X a"


def test_which_formulas_are_known_to_end() -> None:
    ends = ["F a", "F a & G !b", "!a U b", "F(a & X b) & G !c", "(F a | F b) & G !c", "F(a & F(!a & F a))"]
    may_not = ["G F a & G F b", "G(a -> F b)", "F G a", "G(a -> X b)", "(F a | G !b) & G !c"]
    assert all(ends_whenever_satisfiable(parse(t)) for t in ends)
    assert not any(ends_whenever_satisfiable(parse(t)) for t in may_not)


def test_buchi_classes_and_quoted_atoms() -> None:
    buchi = to_buchi(parse('G F "room 1" & G F b'), ["room 1", "b", "hall"])
    assert set(buchi.letter_classes) == {frozenset({"room 1"}), frozenset({"b"}), frozenset()}
    assert buchi.class_of("hall") == buchi.letter_classes.index(frozenset())
    assert buchi.accepting

    def moves(letter: str) -> set[tuple[int, int]]:
        return {(s, t) for s, c, t in buchi.transitions if c == buchi.class_of(letter)}

    assert moves("room 1") != moves("hall") and moves("b") != moves("hall")
    only = to_buchi(parse('G "room 1"'), ["room 1", "hall"])
    assert moves_of(only, "room 1") and not moves_of(only, "hall")


def moves_of(buchi, letter: str) -> set[tuple[int, int]]:
    return {(s, t) for s, c, t in buchi.transitions if c == buchi.class_of(letter)}


def test_which_tasks_can_end() -> None:
    ends = ("F a", "G F a", "G(a -> F b)", "F a & G(a -> X b)", "F(a & F(!a & F a))",
            "G(a -> X a) & F a")                           # stopping in a: the next region is a again
    never = ("G F a & G F b", "F a & G(a -> X(!a U b)) & G(b -> X(!b U a))", "F a & G(a -> X b) & G(b -> X a)")
    assert all(can_end(parse(text), REGIONS) for text in ends)
    assert not any(can_end(parse(text), REGIONS) for text in never)
