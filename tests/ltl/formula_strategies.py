"""Hypothesis strategies for random LTL formulas and traces: test support, kept out of the runtime package.

Tests of other packages can draw from them too (``formulas(atoms=("kitchen", "hall"))``) after putting this
folder on the path, as conftest.py here does.
"""

from __future__ import annotations

from collections.abc import Sequence
from functools import cache

from hypothesis import strategies as st

from clarinav.ltl.formula import (
    FALSE,
    TRUE,
    Always,
    And,
    Atom,
    Equiv,
    Eventually,
    Formula,
    Implies,
    Next,
    Not,
    Or,
    Release,
    StrongRelease,
    Until,
    WeakNext,
    WeakUntil,
    Xor,
)
from clarinav.ltl.semantics import Letter

__all__ = ["BINARY", "NAVIGATION_BINARY", "NAVIGATION_UNARY", "UNARY", "formulas", "traces"]

UNARY = (Not, Next, WeakNext, Eventually, Always)
BINARY = (Until, Release, WeakUntil, StrongRelease, Implies, Equiv, Xor)
NAVIGATION_UNARY = (Not, Eventually, Always)
NAVIGATION_BINARY = (Until, Implies)


def formulas(
    atoms: Sequence[str] = ("a", "b", "c"),
    *,
    max_size: int = 10,
    unary: Sequence[type] = UNARY,
    binary: Sequence[type] = BINARY,
    constants: bool = True,
) -> st.SearchStrategy[Formula]:
    """Random formulas over `atoms` of at most `max_size` nodes (sizes spread evenly up to it), using
    every operator given (``&`` and ``|`` always, with two or three operands). Strategies are cached,
    so calling this inside ``@st.composite`` is cheap."""
    return _formulas(tuple(atoms), max_size, tuple(unary), tuple(binary), constants)


@cache
def _formulas(
    atoms: tuple[str, ...], max_size: int, unary: tuple[type, ...], binary: tuple[type, ...], constants: bool
) -> st.SearchStrategy[Formula]:
    leaves = [Atom(a) for a in atoms] * (4 if constants else 1) + ([TRUE, FALSE] if constants else [])
    leaf = st.sampled_from(leaves)
    kinds = ["unary"] * bool(unary) + ["binary"] * bool(binary) + ["and", "or"]

    @st.composite
    def tree(draw, budget: int) -> Formula:
        """A formula of at most `budget` nodes."""
        if budget < 2 or (budget == 2 and not unary):
            return draw(leaf)
        kind = "unary" if budget == 2 else draw(st.sampled_from(kinds))
        if kind == "unary":
            return draw(st.sampled_from(unary))(draw(tree(budget - 1)))
        arity = 2 if kind == "binary" or budget < 4 else draw(st.integers(2, 3))
        rest = budget - 1
        children = []
        for i in range(arity):
            share = rest - (arity - i - 1) if i == arity - 1 else draw(st.integers(1, rest - (arity - i - 1)))
            children.append(draw(tree(share)))
            rest -= share
        if kind == "binary":
            return draw(st.sampled_from(binary))(*children)
        return (And if kind == "and" else Or)(*children)

    # Hypothesis favours small integers; draw the size budget from a list so that large formulas are
    # as common as small ones (the upper half is listed twice).
    budgets = list(range(1, max_size + 1)) + list(range(max_size // 2 + 1, max_size + 1))
    return st.sampled_from(budgets).flatmap(tree)


def traces(alphabet: Sequence[Letter], *, min_size: int = 1, max_size: int = 6) -> st.SearchStrategy[tuple]:
    """Random non-empty traces over `alphabet`."""
    return st.lists(st.sampled_from(list(alphabet)), min_size=min_size, max_size=max_size).map(tuple)
