"""Reading formulas: the three syntaxes, precedence (checked against Spot's own parser), round trips,
error columns, and every line of the CleanUp and Drone data sets."""

from __future__ import annotations

import pickle
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings

from clarinav.errors import InputError
from clarinav.ltl import (
    FALSE,
    TRUE,
    Always,
    And,
    Atom,
    Equiv,
    Eventually,
    Formula,
    Implies,
    LTLSyntaxError,
    Next,
    Not,
    Or,
    Release,
    StrongRelease,
    Until,
    WeakNext,
    WeakUntil,
    Xor,
    equivalent,
    parse,
    to_spot,
)
from formula_strategies import formulas

a, b, c, d = (Atom(n) for n in "abcd")
SETTINGS = {"derandomize": True, "deadline": None, "suppress_health_check": [HealthCheck.too_slow]}
DATASETS = Path(__file__).resolve().parents[2].parent / "shared" / "datasets"


@pytest.mark.parametrize(
    "text, expected",
    [
        ("a", a),
        ("true", TRUE),
        ("1", TRUE),
        ("false", FALSE),
        ("0", FALSE),
        ("!a", Not(a)),
        ("F(a & F(b & F c))", Eventually(And(a, Eventually(And(b, Eventually(c)))))),
        ("G !a", Always(Not(a))),
        ("!a U b", Until(Not(a), b)),
        ("!(a U b)", Not(Until(a, b))),
        ("F a U b", Until(Eventually(a), b)),
        ("a U b U c", Until(a, Until(b, c))),
        ("a U b R c", Until(a, Release(b, c))),
        ("a W b M c", WeakUntil(a, StrongRelease(b, c))),
        ("a & b U c", And(a, Until(b, c))),
        ("a & b | c", Or(And(a, b), c)),
        ("a | b & c", Or(a, And(b, c))),
        ("a && b || c", Or(And(a, b), c)),
        ("a & b & c", And(a, b, c)),
        ("a & (b & c)", And(a, b, c)),
        ("a | b | c", Or(a, b, c)),
        ("a xor b xor c", Xor(Xor(a, b), c)),
        ("a | b xor c", Or(a, Xor(b, c))),
        ("a xor b & c", Xor(a, And(b, c))),
        ("a -> b -> c", Implies(a, Implies(b, c))),
        ("a -> b <-> c", Implies(a, Equiv(b, c))),
        ("a <-> b -> c", Equiv(a, Implies(b, c))),
        ("a | b -> c", Implies(Or(a, b), c)),
        ("X a", Next(a)),
        ("X[!] a", Next(a)),
        ("N a", WeakNext(a)),
        ("GFa", Always(Eventually(a))),
        ("XXa", Next(Next(a))),
        ("G(a -> F b)", Always(Implies(a, Eventually(b)))),
        ('"B" & "blue room" & "x\\"y"', And(Atom("B"), Atom("blue room"), Atom('x"y'))),
        ('"true" | "xor"', Or(Atom("true"), Atom("xor"))),
        ("trueish & xor_room", And(Atom("trueish"), Atom("xor_room"))),
        ("landmark_1 U r2d2", Until(Atom("landmark_1"), Atom("r2d2"))),
        ("  (  a  )  ", a),
    ],
)
def test_spot_syntax(text: str, expected: Formula):
    assert parse(text) == expected
    assert parse(to_spot(expected)) == expected


def test_printing_is_minimal_and_readable():
    assert str(parse("F(a & F(b & F c))")) == "F(a & F(b & F c))"
    assert str(parse("((a)) U ((b) U (c))")) == "a U b U c"
    assert str(parse("(a U b) U c")) == "(a U b) U c"
    assert str(parse("(a -> b) -> c")) == "(a -> b) -> c"
    assert str(parse("a xor (b xor c)")) == "a xor (b xor c)"
    assert str(parse("!(a & b) | !F a")) == "!(a & b) | !F a"
    assert str(Next(a)) == "X a" and str(WeakNext(a)) == "N a"
    assert to_spot(Next(WeakNext(a)), spot_ltlf=True) == "X[!] X a"
    assert str(Atom("blue room")) == '"blue room"'
    assert str(Atom("x")) == "x"


def _fully_parenthesised_for_spot(f: Formula) -> str:
    """Spot text with parentheses around every operand (Spot's conventions for next)."""
    kind = type(f)
    if kind is Atom:
        return to_spot(f)
    if f in (TRUE, FALSE):
        return "1" if f == TRUE else "0"
    if f.children and len(f.children) == 1:
        symbol = {Not: "!", Next: "X[!]", WeakNext: "X", Eventually: "F", Always: "G"}[kind]
        return f"{symbol}({_fully_parenthesised_for_spot(f.children[0])})"
    symbol = {
        And: "&",
        Or: "|",
        Until: "U",
        Release: "R",
        WeakUntil: "W",
        StrongRelease: "M",
        Implies: "->",
        Equiv: "<->",
        Xor: "xor",
    }[kind]
    return f" {symbol} ".join(f"({_fully_parenthesised_for_spot(x)})" for x in f.children)


@settings(max_examples=300, **SETTINGS)
@given(formulas(("a", "b", "c"), max_size=14))
def test_minimal_parentheses_mean_the_same_tree_to_spot(f: Formula):
    """Spot's parser reads our minimally parenthesised text as the fully parenthesised tree."""
    spot = pytest.importorskip("spot")
    assert spot.formula(to_spot(f, spot_ltlf=True)) == spot.formula(_fully_parenthesised_for_spot(f))


@settings(max_examples=700, **SETTINGS)
@given(formulas(("a", "b", "room_1", "B", "blue room", 'q"uote', "back\\slash", "xor", "true", "é"), max_size=16))
def test_round_trip(f: Formula):
    text = to_spot(f)
    assert parse(text) == f, text
    assert str(f) == text


@pytest.mark.parametrize(
    "text, column, message",
    [
        ("F(a & F(b & c)))", 16, "unexpected ')' at column 16"),
        ("(a U b) & c)", 12, "unexpected ')' at column 12"),
        ("a & ", 5, "unexpected end of formula"),
        ("F (a", 5, "unexpected end of formula"),
        ("", 1, "unexpected end of formula"),
        ("a $ b", 3, "unknown operator '$' at column 3"),
        ("a & Q", 5, "unknown operator 'Q' at column 5"),
        ("a b", 3, "unexpected 'b' at column 3"),
        ("a U U b", 5, "unexpected 'U' at column 5"),
        ('a & "open', 5, "unterminated quoted atom at column 5"),
        ('""', 1, "empty quoted atom at column 1"),
        ("xor a", 1, "unexpected 'xor' at column 1"),
    ],
)
def test_errors_have_columns(text: str, column: int, message: str):
    with pytest.raises(LTLSyntaxError) as caught:
        parse(text)
    assert caught.value.column == column
    assert message in str(caught.value)
    assert isinstance(caught.value, InputError)


@pytest.mark.parametrize(
    "text, syntax, column, message",
    [
        ("F & B", "cleanup", 6, "unexpected end of formula"),
        ("F B C", "cleanup", 5, "unexpected 'C' at column 5"),
        ("F & B U C", "cleanup", 7, "unknown operator 'U' at column 7"),
        ("", "cleanup", 1, "unexpected end of formula"),
        ("F ( a & F ( b ) ) )", "drone", 19, "unexpected ')' at column 19"),
        ("~ ( a ) U", "drone", 10, "unexpected end of formula"),
        ("F ( a -> b )", "drone", 7, "unknown operator '-' at column 7"),
        ("F ( a ) X b", "drone", 9, "unknown operator 'X' at column 9"),
    ],
)
def test_dataset_syntax_errors(text: str, syntax: str, column: int, message: str):
    with pytest.raises(LTLSyntaxError) as caught:
        parse(text, syntax)  # type: ignore[arg-type]
    assert caught.value.column == column
    assert message in str(caught.value)


def test_cleanup_syntax():
    B, C, R, Y, X = (Atom(n) for n in "BCRYX")
    assert parse("F & B F C", "cleanup") == Eventually(And(B, Eventually(C)))
    assert parse("& F C G ! R", "cleanup") == And(Eventually(C), Always(Not(R)))
    assert parse("F & | Y B F C", "cleanup") == Eventually(And(Or(Y, B), Eventually(C)))
    assert parse("F X", "cleanup") == Eventually(X)  # X is an atom in CleanUp, not next
    rooms = {"B": "blue_room", "C": "green_room"}
    assert parse("F & B F C", "cleanup", atoms=rooms) == parse("F(blue_room & F green_room)")
    assert parse("F P", "cleanup", atoms={"P": "pink_room"}) == Eventually(Atom("pink_room"))


def test_drone_syntax():
    assert parse("~ ( purple_room ) U ( third_floor )", "drone") == parse("!purple_room U third_floor")
    assert parse("F ( red_room & F ( landmark_3 ) )", "drone") == parse("F(red_room & F landmark_3)")
    assert parse("F ( a ) & G ( b )", "drone") == And(Eventually(a), Always(b))
    assert parse("F ( a & ~ b )", "drone") == Eventually(And(a, Not(b)))
    assert parse("F a", "drone", atoms={"a": "kitchen"}) == Eventually(Atom("kitchen"))


def test_unknown_syntax_and_types():
    with pytest.raises(ValueError):
        parse("a", "ltl2ba")  # type: ignore[arg-type]
    with pytest.raises(TypeError):
        parse(None)  # type: ignore[arg-type]


def test_formula_values():
    f = parse("F(a & F b) | G !c")
    assert f.atoms() == {"a", "b", "c"}
    assert f.size == 9
    assert hash(f) == hash(parse("F(a & F b) | G !c")) and f == parse("F(a & F b) | G !c")
    assert f != parse("F(a & F b) | G !d")
    assert pickle.loads(pickle.dumps(f)) == f
    assert And(a, And(b, c)) == And(And(a, b), c) == And((a, b, c)) == a & b & c
    assert a | ~b == Or(a, Not(b))
    with pytest.raises(ValueError):
        And(a)
    with pytest.raises(AttributeError):
        f.args = ()  # type: ignore[misc]
    with pytest.raises(TypeError):
        Not("a")  # type: ignore[arg-type]
    assert {parse("a U b"): 1}[Until(a, b)] == 1


def _dataset_lines(name: str) -> list[str]:
    path = DATASETS / name / "ltl.txt"
    if not path.exists():
        pytest.skip(f"{path} is not here (the data sets live in ../shared/datasets)")
    return [line.strip() for line in path.read_text(encoding="utf-8").splitlines() if line.strip()]


def test_every_cleanup_line_parses():
    lines = _dataset_lines("cleanup_gopalan2018")
    assert len(lines) > 3000
    parsed = {line: parse(line, "cleanup") for line in set(lines)}
    assert len(parsed) == 39 and len(set(parsed.values())) == 39
    assert frozenset().union(*(f.atoms() for f in parsed.values())) == set("BCRYXZ")
    # The data set's README: two pairs differ only in the order of an "|", so 37 are distinct in meaning.
    rooms = sorted("BCRYXZ")
    classes: list[Formula] = []
    for f in sorted(parsed.values(), key=str):
        if not any(equivalent(f, g, rooms) for g in classes):
            classes.append(f)
    assert len(classes) == 37


def test_every_drone_line_parses_as_spot_reads_it():
    lines = _dataset_lines("drone_oh2019")
    assert len(lines) > 6000
    parsed = {line: parse(line, "drone") for line in set(lines)}
    assert len(parsed) == 355
    assert len(frozenset().union(*(f.atoms() for f in parsed.values()))) == 12
    spot = pytest.importorskip("spot")
    for line, ours in sorted(parsed.items()):
        assert spot.formula(to_spot(ours, spot_ltlf=True)) == spot.formula(line.replace("~", "!")), line
