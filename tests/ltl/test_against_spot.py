"""Spot as the oracle: our DFA, our trace evaluator and our equivalence verdicts against `spot.from_ltlf`.

Spot reads LTLf by encoding: ``from_ltlf(f)`` is an LTL formula over the extra proposition ``alive``,
true on the trace's positions and false forever after. Our DFA is exported in that same encoding
(`DFA.to_hoa`), so Spot can decide exactly whether the two languages are equal.

Alphabets: general LTLf letters are sets of true atoms, and an alphabet that is a subset of 2^AP is the
constraint ``G(alive -> OR of the letters' minterms)``. Region letters (one atom true at a time) are the
constraint ``G(alive -> exactly one of the letters is true, and the formula's other atoms are false)``.
Both sides are restricted by the same constraint before they are compared.
"""

from __future__ import annotations

import itertools

import pytest
from hypothesis import HealthCheck, event, given, settings
from hypothesis import strategies as st
from hypothesis.control import currently_in_test_context

from clarinav.ltl import (
    Eventually,
    Formula,
    Next,
    WeakNext,
    equivalent,
    evaluate,
    letter_atoms,
    nnf,
    parse,
    rebuild,
    simplify,
    to_dfa,
    to_spot,
)
from formula_strategies import formulas, traces

spot = pytest.importorskip("spot")

SETTINGS = {
    "derandomize": True,
    "deadline": None,
    "suppress_health_check": [HealthCheck.too_slow, HealthCheck.data_too_large, HealthCheck.filter_too_much],
}

GENERAL_AP = ("a", "b", "c")
REGION_POOL = ("a", "b", "c", "d", "e")
FORMULA_ATOMS = ("a", "b", "c", "d")


# --- encoding into Spot -------------------------------------------------------------------------------
def _conj(parts: list[str]) -> str:
    return " & ".join(f"({p})" for p in parts) if parts else "true"


def _minterm(true: frozenset[str], names: frozenset[str]) -> str:
    return _conj([n if n in true else f"!{n}" for n in sorted(names)])


def alphabet_constraint(alphabet: tuple, atoms: frozenset[str]) -> str:
    """G(alive -> "the letter is one of the alphabet's"), over the letters' and the formula's atoms."""
    if all(isinstance(letter, str) for letter in alphabet):  # regions: exactly one of them is true
        regions = frozenset(alphabet)
        names = regions | atoms
        choices = [_minterm(frozenset((r,)), names) for r in sorted(regions)]
    else:
        names = frozenset().union(*(letter_atoms(x) for x in alphabet)) | atoms
        choices = [_minterm(letter_atoms(x), names) for x in alphabet]
    return f"G(alive -> ({' | '.join(f'({c})' for c in choices)}))"


def spot_ltlf(f: Formula, alphabet: tuple, atoms: frozenset[str] | None = None):
    """Spot's automaton for f read as LTLf, restricted to traces over the alphabet."""
    atoms = f.atoms() if atoms is None else atoms
    text = f"({spot.from_ltlf(spot.formula(to_spot(f, spot_ltlf=True)))}) & {alphabet_constraint(alphabet, atoms)}"
    return spot.translate(spot.formula(text))


def ours_in_spot(f: Formula, alphabet: tuple):
    """Our DFA for f as a Spot automaton, restricted by the same alphabet constraint."""
    constraint = spot.translate(spot.formula(alphabet_constraint(alphabet, f.atoms())))
    return spot.product(spot.automaton(to_dfa(f, alphabet).to_hoa()), constraint)


def spot_accepts(aut, trace: tuple, alphabet: tuple, atoms: frozenset[str]) -> bool:
    """Does Spot's automaton accept the finite trace (as the word trace;(!alive)^omega)?"""
    if all(isinstance(letter, str) for letter in alphabet):
        names = frozenset(alphabet) | atoms
    else:
        names = frozenset().union(*(letter_atoms(x) for x in alphabet)) | atoms
    steps = [f"alive & {_minterm(letter_atoms(x), names)}" for x in trace]
    word = spot.parse_word("; ".join(f"({s})" for s in steps) + "; cycle{!alive}")
    return aut.intersects(word.as_automaton())


def statistic(text: str) -> None:
    """Record an event for --hypothesis-show-statistics (only while Hypothesis runs a test)."""
    if currently_in_test_context():
        event(text)


# --- strategies ---------------------------------------------------------------------------------------
general_alphabets = st.one_of(
    st.just(tuple(frozenset(c) for r in range(4) for c in itertools.combinations(GENERAL_AP, r))),
    st.lists(st.frozensets(st.sampled_from(GENERAL_AP)), min_size=1, max_size=5, unique=True).map(tuple),
)
region_alphabets = st.lists(st.sampled_from(REGION_POOL), min_size=1, max_size=5, unique=True).map(tuple)


@st.composite
def case(draw, alphabets, atoms):
    alphabet = draw(alphabets)
    f = draw(formulas(atoms, max_size=12))
    runs = draw(st.lists(traces(alphabet, max_size=6), min_size=4, max_size=8))
    return f, alphabet, runs


def check_against_spot(f: Formula, alphabet: tuple, runs: list) -> None:
    dfa = to_dfa(f, alphabet)
    statistic(f"formula size {min(f.size, 12) // 4 * 4}+, DFA states {min(dfa.num_states, 8) // 4 * 4}+")
    theirs = spot_ltlf(f, alphabet)
    # (a) exact language equality of our DFA and Spot's translation, over this alphabet
    assert spot.are_equivalent(ours_in_spot(f, alphabet), theirs), f"DFA differs from Spot for {f}"
    # (b) on sample traces: our evaluator, our DFA and Spot's automaton agree
    for trace in runs:
        expected = spot_accepts(theirs, trace, alphabet, f.atoms())
        assert evaluate(f, trace) == expected, f"evaluate({f}, {trace}) disagrees with Spot"
        assert dfa.accepts(trace) == expected, f"DFA for {f} on {trace} disagrees with Spot"


@settings(max_examples=450, **SETTINGS)
@given(case(general_alphabets, GENERAL_AP))
def test_dfa_and_evaluator_match_spot_on_general_letters(data):
    check_against_spot(*data)


@settings(max_examples=450, **SETTINGS)
@given(case(region_alphabets, FORMULA_ATOMS))
def test_dfa_and_evaluator_match_spot_on_region_letters(data):
    check_against_spot(*data)


NAVIGATION = [
    "F(a & F(b & F c))",
    "G !a & F b",
    "!a U b",
    "F a & G !b & (!c U a)",
    "G(a -> F b)",
    "F(a & X b)",
    "F(a & N false)",  # a at the last position
    "G(a -> X !a)",
    "a R !b",
    "(a W b) & (c M d)",
    "F G a <-> G F a",
    "X[!] X[!] true",
]


@pytest.mark.parametrize("text", NAVIGATION)
@pytest.mark.parametrize(
    "alphabet",
    [("a", "b", "c", "d"), ("a", "b", "x"), ("b",), tuple(frozenset(s) for s in ["", "a", "ab", "bc", "d"])],
    ids=["regions", "regions-extra", "one-region", "sets"],
)
def test_navigation_formulas_match_spot(text, alphabet):
    f = parse(text)
    runs = [t for n in range(1, 4) for t in itertools.product(alphabet, repeat=n)]
    check_against_spot(f, alphabet, runs)


def test_the_oracle_can_fail(monkeypatch):
    """The harness notices a wrong automaton, a wrong evaluator and the alphabet restriction."""
    alphabet = ("a", "b")
    assert not spot.are_equivalent(ours_in_spot(parse("F a"), alphabet), spot_ltlf(parse("G a"), alphabet))
    # strong and weak next differ only at the end of a trace, and the harness sees it
    assert not spot.are_equivalent(ours_in_spot(parse("X a"), alphabet), spot_ltlf(parse("N a"), alphabet))
    # with region letters "a & b" is unsatisfiable, with set letters it is not
    assert spot_ltlf(parse("F(a & b)"), alphabet).is_empty()
    assert not spot_ltlf(parse("F(a & b)"), (frozenset("ab"),)).is_empty()
    runs = [("a",), ("b",), ("b", "a"), ("a", "b")]
    check_against_spot(parse("F a"), alphabet, runs)
    real_to_dfa, real_evaluate = to_dfa, evaluate
    monkeypatch.setitem(globals(), "to_dfa", lambda f, letters: real_to_dfa(parse("G a"), letters))
    with pytest.raises(AssertionError, match="DFA differs"):
        check_against_spot(parse("F a"), alphabet, runs)
    monkeypatch.setitem(globals(), "to_dfa", real_to_dfa)
    monkeypatch.setitem(globals(), "evaluate", lambda f, trace: real_evaluate(parse("G a"), trace))
    with pytest.raises(AssertionError, match="evaluate"):
        check_against_spot(parse("F a"), alphabet, runs)


# --- equivalence --------------------------------------------------------------------------------------
def _mutate(f: Formula, path: int, replacement: Formula) -> Formula:
    """f with its `path`-th node (pre-order, modulo the size) replaced."""
    nodes = list(f.subformulas())
    target = nodes[path % len(nodes)]
    done = False

    def go(node: Formula) -> Formula:
        nonlocal done
        if not done and node is target:
            done = True
            return replacement
        return rebuild(node, [go(c) for c in node.children])

    return go(f)


def _swap_next(f: Formula) -> Formula:
    def go(node: Formula) -> Formula:
        children = [go(c) for c in node.children]
        if type(node) is Next:
            return WeakNext(*children)
        if type(node) is WeakNext:
            return Next(*children)
        return rebuild(node, children)

    return go(f)


@st.composite
def pair(draw, alphabets, atoms):
    alphabet = draw(alphabets)
    f = draw(formulas(atoms, max_size=10))
    how = draw(st.sampled_from(["random", "simplify", "nnf", "mutate", "mutate", "swap-next", "eventually"]))
    if how == "random":
        g = draw(formulas(atoms, max_size=10))
    elif how == "simplify":
        g = simplify(f)
    elif how == "nnf":
        g = nnf(f)
    elif how == "mutate":
        g = _mutate(f, draw(st.integers(0, 100)), draw(formulas(atoms, max_size=3)))
    elif how == "swap-next":
        g = _swap_next(f)
    else:
        g = Eventually(f)
    return f, g, alphabet


def check_equivalence(f: Formula, g: Formula, alphabet: tuple) -> bool:
    verdict = equivalent(f, g, alphabet)
    statistic("equivalent" if verdict.equivalent else f"different, counterexample length {len(verdict.counterexample)}")
    atoms = f.atoms() | g.atoms()
    spot_f, spot_g = spot_ltlf(f, alphabet, atoms), spot_ltlf(g, alphabet, atoms)
    assert verdict.equivalent == spot.are_equivalent(spot_f, spot_g), f"verdict on {f} vs {g} differs from Spot"
    if verdict.equivalent:
        assert verdict.counterexample is None
        return True
    cex = verdict.counterexample
    assert cex and all(letter in alphabet for letter in cex)
    assert evaluate(f, cex) != evaluate(g, cex), f"{cex} does not tell {f} from {g}"
    assert spot_accepts(spot_f, cex, alphabet, atoms) != spot_accepts(spot_g, cex, alphabet, atoms)
    # shortest: every shorter trace gets the same verdict from both formulas
    if len(alphabet) ** (len(cex) - 1) <= 400:
        for n in range(1, len(cex)):
            for trace in itertools.product(alphabet, repeat=n):
                assert evaluate(f, trace) == evaluate(g, trace), f"{trace} is shorter than {cex}"
    return False


@settings(max_examples=300, **SETTINGS)
@given(pair(general_alphabets, GENERAL_AP))
def test_equivalence_matches_spot_on_general_letters(data):
    check_equivalence(*data)


@settings(max_examples=300, **SETTINGS)
@given(pair(region_alphabets, FORMULA_ATOMS))
def test_equivalence_matches_spot_on_region_letters(data):
    check_equivalence(*data)


def test_equivalence_examples_both_ways():
    regions = ("a", "b", "c")
    sets = tuple(frozenset(s) for s in ["", "a", "b", "ab"])
    assert check_equivalence(parse("F(a & b)"), parse("false"), regions)  # one region at a time
    assert not check_equivalence(parse("F(a & b)"), parse("false"), sets)
    assert check_equivalence(parse("F G a"), parse("G F a"), regions)  # both: a at the last position
    assert not check_equivalence(parse("X a"), parse("N a"), regions)
    assert check_equivalence(parse("!(a U b)"), parse("!a R !b"), sets)
    assert check_equivalence(parse("!X a"), parse("N !a"), sets)
    assert check_equivalence(parse("a W b"), parse("(a U b) | G a"), sets)
    assert check_equivalence(parse("a M b"), parse("b U (a & b)"), sets)
