"""The DFA: letter classes, completeness, minimality, the planner-facing API, and (without Spot) agreement
with the trace evaluator on every short trace."""

from __future__ import annotations

import itertools
from collections import deque

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from clarinav.ltl import DFA, Formula, FormulaTooComplexError, equivalent, evaluate, parse, to_dfa
from formula_strategies import formulas

SETTINGS = {"derandomize": True, "deadline": None, "suppress_health_check": [HealthCheck.too_slow]}
SETS = tuple(frozenset(s) for r in range(3) for s in itertools.combinations("ab", r))


def distinguishable(dfa: DFA, p: int, q: int) -> bool:
    """Some suffix leads exactly one of p, q to acceptance (BFS over pairs of states)."""
    seen = {(p, q)}
    queue = deque([(p, q)])
    while queue:
        x, y = queue.popleft()
        if (x in dfa.accepting) != (y in dfa.accepting):
            return True
        for ci in range(len(dfa.letter_classes)):
            pair = (dfa.step_class(x, ci), dfa.step_class(y, ci))
            if pair not in seen:
                seen.add(pair)
                queue.append(pair)
    return False


def check_well_formed(dfa: DFA) -> None:
    n = dfa.num_states
    assert dfa.initial == 0 and dfa.initial not in dfa.accepting
    for state in range(n):
        moves = dfa.transitions_from(state)
        assert sorted(moves) == list(range(len(dfa.letter_classes)))  # complete
        assert all(0 <= target < n for target in moves.values())
    reachable = {dfa.initial}
    queue = deque([dfa.initial])
    while queue:
        for target in dfa.transitions_from(queue.popleft()).values():
            if target not in reachable:
                reachable.add(target)
                queue.append(target)
    assert reachable == set(range(n))
    for p, q in itertools.combinations(range(n), 2):
        assert distinguishable(dfa, p, q), f"states {p} and {q} are equivalent: not minimal"
    assert dfa.live == {s for s in range(n) if reaches_acceptance(dfa, s)}


def reaches_acceptance(dfa: DFA, state: int) -> bool:
    seen = {state}
    queue = deque([state])
    while queue:
        s = queue.popleft()
        if s in dfa.accepting:
            return True
        for target in dfa.transitions_from(s).values():
            if target not in seen:
                seen.add(target)
                queue.append(target)
    return False


def check_against_evaluator(f: Formula, alphabet: tuple, max_length: int) -> None:
    dfa = to_dfa(f, alphabet)
    for n in range(1, max_length + 1):
        for trace in itertools.product(alphabet, repeat=n):
            assert dfa.accepts(trace) == evaluate(f, trace), (str(f), trace)


@settings(max_examples=250, **SETTINGS)
@given(formulas(("a", "b"), max_size=12), st.sampled_from([("a", "b", "z"), ("a",), SETS]))
def test_dfa_agrees_with_evaluator_on_all_short_traces(f, alphabet):
    check_against_evaluator(f, alphabet, 4 if len(alphabet) <= 3 else 3)
    check_well_formed(to_dfa(f, alphabet))


@pytest.mark.parametrize(
    "text",
    ["F(a & F(b & F c))", "G !a & F c", "!a U b", "G(a -> F b)", "F a & F b & F c", "X X a", "F(a & N false)"],
)
def test_navigation_formulas_are_minimal_and_right(text):
    f = parse(text)
    alphabet = ("a", "b", "c", "other")
    check_well_formed(to_dfa(f, alphabet))
    check_against_evaluator(f, alphabet, 5)


def test_sequence_automaton_shape():
    dfa = to_dfa(parse("F(a & F(b & F c))"), ["hall", "a", "b", "c", "kitchen"])
    assert dfa.num_states == 4  # waiting for a, for b, for c, done
    assert [sorted(cls.atoms) for cls in dfa.letter_classes] == [[], ["a"], ["b"], ["c"]]
    assert dfa.letter_classes[0].letters == ("hall", "kitchen")
    assert dfa.witness() == ("a", "b", "c")
    assert dfa.live == frozenset(range(4))
    assert dfa.accepts(["hall", "a", "kitchen", "b", "c"])
    assert not dfa.accepts(["a", "c", "b"])
    assert not dfa.accepts([])


def test_region_classes_ignore_atoms_outside_the_alphabet():
    # "d" names no region of this world: it is never true, so G !d holds and F d never does
    assert to_dfa(parse("F d"), ["a", "b"]).is_empty()
    assert to_dfa(parse("G !d"), ["a", "b"]).witness() == ("a",)
    # every letter is named by the formula: no "other" class
    assert len(to_dfa(parse("F a | F b"), ["a", "b"]).letter_classes) == 2


def test_set_letter_classes():
    letters = [frozenset(), frozenset({"a"}), frozenset({"a", "noise"}), frozenset({"a", "b"}), "b"]
    dfa = to_dfa(parse("F(a & b)"), letters)
    assert [sorted(c.atoms) for c in dfa.letter_classes] == [[], ["a"], ["a", "b"], ["b"]]
    assert dfa.letter_classes[1].letters == (frozenset({"a"}), frozenset({"a", "noise"}))
    assert dfa.class_of("b") == 3 and dfa.class_of(frozenset({"a", "noise"})) == 1
    assert dfa.witness() == (frozenset({"a", "b"}),)


def test_live_dead_and_empty():
    dfa = to_dfa(parse("!a U b"), ["a", "b", "c"])
    dead = dfa.run(["a"])
    assert dead not in dfa.live and dfa.run(["c", "c"]) in dfa.live
    assert dfa.step(dead, "b") == dead
    assert to_dfa(parse("F(a & b)"), ["a", "b"]).is_empty()
    assert to_dfa(parse("F(a & b)"), ["a", "b"]).witness() is None
    assert not to_dfa(parse("F(a & b)"), [frozenset("ab")]).is_empty()
    assert to_dfa(parse("true"), ["a"]).witness() == ("a",)
    assert to_dfa(parse("X X true"), ["a"]).witness() == ("a", "a", "a")


def test_letters_outside_the_alphabet_are_errors():
    dfa = to_dfa(parse("F a"), ["a", "b"])
    with pytest.raises(ValueError, match="not in"):
        dfa.step(dfa.initial, "zebra")
    with pytest.raises(ValueError):
        dfa.accepts([["a"]])  # unhashable
    with pytest.raises(TypeError):
        to_dfa(parse("F a"), [["a"]])


def test_state_budget_for_untrusted_formulas():
    visits = parse("F a & F b & F c & F d & F e")
    assert to_dfa(visits, list("abcdef")).num_states == 32
    with pytest.raises(FormulaTooComplexError, match="more than 20 states"):
        to_dfa(visits, list("abcdef"), max_states=20)


def test_degenerate_alphabets():
    empty = to_dfa(parse("true"), [])
    assert empty.num_states == 1 and empty.is_empty() and empty.letter_classes == ()
    dup = to_dfa(parse("F a"), ["a", "b", "a", "b"])
    assert dup.alphabet == ("a", "b")


def test_ten_thousand_regions_collapse_to_one_class_per_named_region():
    """The automaton's size depends on the formula, not the world (timings: benchmarks/ltl_to_dfa.py)."""
    regions = [f"room_{i}" for i in range(10_000)]
    f = parse("F(room_1 & F(room_2 & F room_3)) & G !room_4 & (!room_5 U room_6)")
    dfa = to_dfa(f, regions)
    small = to_dfa(f, [f"room_{i}" for i in range(8)])
    assert len(dfa.letter_classes) == len(small.letter_classes) == 7
    assert dfa.num_states == small.num_states
    assert len(dfa.letter_classes[0].letters) == 10_000 - 6
    assert dfa.accepts(["room_6", "room_1", "room_9999", "room_2", "room_3"])
    assert not dfa.accepts(["room_5", "room_6", "room_1", "room_2", "room_3"])
    assert not dfa.accepts(["room_6", "room_4", "room_1", "room_2", "room_3"])


def test_equivalent_gives_shortest_counterexamples():
    regions = ["a", "b", "c"]
    result = equivalent(parse("F a"), parse("F a & F b"), regions)
    assert not result and result.counterexample == ("a",)
    result = equivalent(parse("F(a & F b)"), parse("F a & F b"), regions)
    assert not result.equivalent and len(result.counterexample) == 2
    cex = result.counterexample
    assert evaluate(parse("F(a & F b)"), cex) != evaluate(parse("F a & F b"), cex)
    assert equivalent(parse("!(F a)"), parse("G !a"), regions)
    assert equivalent(parse("a & b"), parse("false"), regions)  # regions: never two at once
    assert not equivalent(parse("a & b"), parse("false"), [frozenset("ab")])
