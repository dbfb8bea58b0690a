"""The trace evaluator on hand-checked cases: the LTLf reading at the end of a trace, both letter kinds."""

from __future__ import annotations

import pytest

from clarinav.ltl import evaluate, parse

REGION_CASES = [
    # (formula, trace, expected)
    ("a", ["a"], True),
    ("a", ["b", "a"], False),
    ("F a", ["b", "b", "a"], True),
    ("F a", ["b", "b"], False),
    ("G a", ["a", "a"], True),
    ("G a", ["a", "b"], False),
    ("F(a & F(b & F c))", ["a", "x", "b", "c"], True),
    ("F(a & F(b & F c))", ["b", "a", "c"], False),
    ("F(a & F(b & F c))", ["a", "b"], False),
    ("!a U b", ["c", "d", "b"], True),
    ("!a U b", ["c", "a", "b"], False),
    ("!a U b", ["c", "c"], False),  # strong until: b must come
    ("!a W b", ["c", "c"], True),  # weak until: never a is enough
    ("G !a", ["b", "c"], True),
    ("F(a & b)", ["a", "b"], False),  # one region at a time
    ("X a", ["b", "a"], True),
    ("X a", ["a"], False),  # strong next: there is no next position
    ("N a", ["a"], True),  # weak next: holds at the last position
    ("N a", ["a", "b"], False),
    ("X true", ["a"], False),  # "not the last position"
    ("N false", ["a"], True),  # "the last position"
    ("F(a & N false)", ["a", "b", "a"], True),  # a at the end
    ("F(a & N false)", ["a", "b"], False),
    ("G F a", ["b", "a"], True),  # on finite traces: a at the last position
    ("G F a", ["a", "b"], False),
    ("F G a", ["b", "a"], True),
    ("G(a -> X b)", ["a", "b", "c"], True),
    ("G(a -> X b)", ["c", "a"], False),  # a at the end has no next b
    ("G(a -> N b)", ["c", "a"], True),
    ("b R a", ["a", "a"], True),  # release: a to the end
    ("b R a", ["a", "c"], False),
    ("c R a", ["a", "a", "c"], False),  # c releases only where a holds too... not here
    ("b M a", ["a", "a"], False),  # strong release needs the releasing position
    ("a M a", ["a"], True),
    ("true", ["q"], True),
    ("false", ["q"], False),
    ("a -> F b", ["c"], True),
    ("a <-> X b", ["a", "b"], True),
    ("a xor F b", ["a", "b"], False),
]


@pytest.mark.parametrize("text, trace, expected", REGION_CASES)
def test_region_traces(text, trace, expected):
    assert evaluate(parse(text), trace) is expected


def test_set_letters():
    s = lambda *atoms: frozenset(atoms)
    assert evaluate(parse("F(a & b)"), [s("a"), s("a", "b")]) is True
    assert evaluate(parse("G(a | b)"), [s("a"), s("b"), s()]) is False
    assert evaluate(parse("a U b"), [s("a", "c"), s("b")]) is True
    assert evaluate(parse("X !a"), [s("a"), s()]) is True
    # a str letter and the one-atom set are the same letter
    assert evaluate(parse("F a & F b"), ["a", s("b", "c")]) is True


def test_empty_trace_and_bad_letters():
    with pytest.raises(ValueError):
        evaluate(parse("true"), [])
    with pytest.raises(TypeError):
        evaluate(parse("a"), [{"a"}])  # a mutable set is not a letter
