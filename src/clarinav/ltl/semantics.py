"""LTLf semantics by direct evaluation on a finite trace.

This is the textbook definition, written out position by position with the quantifiers of the
definitions (``f U g`` at i: some k >= i has g, and every j in [i, k) has f), and shares no code with the
automaton construction, so each checks the other in the tests.

A trace is a finite, non-empty sequence of letters. A letter is either a `str`, a region id meaning
"exactly this atom is true" (the robot is in one region at a time), or a `frozenset[str]` of the atoms
that are true (general LTLf).
"""

from __future__ import annotations

from collections.abc import Sequence

from .formula import (
    Always,
    And,
    Atom,
    Constant,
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

__all__ = ["Letter", "evaluate", "letter_atoms"]

Letter = str | frozenset[str]
"""A trace letter: a region id ``str`` (exactly that atom is true) or a ``frozenset[str]`` of true atoms."""


def letter_atoms(letter: Letter) -> frozenset[str]:
    """The atoms a letter makes true."""
    if isinstance(letter, str):
        return frozenset((letter,))
    if isinstance(letter, frozenset):
        return letter
    raise TypeError(f"a letter is a str or a frozenset of str, got {type(letter).__name__}: {letter!r}")


def evaluate(f: Formula, trace: Sequence[Letter]) -> bool:
    """Whether the finite, non-empty `trace` satisfies `f` (at position 0). ValueError on an empty trace."""
    letters = [letter_atoms(letter) for letter in trace]
    n = len(letters)
    if n == 0:
        raise ValueError("LTLf is about non-empty traces: evaluate() got an empty trace")
    memo: dict[Formula, list[bool]] = {}

    def truth(g: Formula) -> list[bool]:
        """truth(g)[i] is whether g holds at position i."""
        if g in memo:
            return memo[g]
        kind = type(g)
        positions = range(n)
        if kind is Atom:
            out = [g.name in letters[i] for i in positions]  # type: ignore[attr-defined]
        elif kind is Constant:
            out = [g.value] * n  # type: ignore[attr-defined]
        elif kind is Not:
            a = truth(g.arg)  # type: ignore[attr-defined]
            out = [not a[i] for i in positions]
        elif kind is And or kind is Or:
            parts = [truth(c) for c in g.children]
            combine = all if kind is And else any
            out = [combine(p[i] for p in parts) for i in positions]
        elif kind is Next:  # strong: a next position exists and satisfies arg
            a = truth(g.arg)  # type: ignore[attr-defined]
            out = [i + 1 < n and a[i + 1] for i in positions]
        elif kind is WeakNext:  # weak: no next position, or it satisfies arg
            a = truth(g.arg)  # type: ignore[attr-defined]
            out = [i + 1 >= n or a[i + 1] for i in positions]
        elif kind is Eventually:
            a = truth(g.arg)  # type: ignore[attr-defined]
            out = [any(a[k] for k in range(i, n)) for i in positions]
        elif kind is Always:
            a = truth(g.arg)  # type: ignore[attr-defined]
            out = [all(a[k] for k in range(i, n)) for i in positions]
        else:
            left, right = truth(g.left), truth(g.right)  # type: ignore[attr-defined]
            if kind is Until:
                out = [_until(left, right, i, n) for i in positions]
            elif kind is WeakUntil:
                out = [_until(left, right, i, n) or all(left[k] for k in range(i, n)) for i in positions]
            elif kind is Release:  # every k >= i has right, unless left held somewhere in [i, k)
                out = [all(right[k] or any(left[j] for j in range(i, k)) for k in range(i, n)) for i in positions]
            elif kind is StrongRelease:  # right U (left & right)
                both = [left[k] and right[k] for k in positions]
                out = [_until(right, both, i, n) for i in positions]
            elif kind is Implies:
                out = [(not left[i]) or right[i] for i in positions]
            elif kind is Equiv:
                out = [left[i] == right[i] for i in positions]
            elif kind is Xor:
                out = [left[i] != right[i] for i in positions]
            else:  # pragma: no cover - every node kind is handled above
                raise TypeError(f"not a formula node: {g!r}")
        memo[g] = out
        return out

    return truth(f)[0]


def _until(left: list[bool], right: list[bool], i: int, n: int) -> bool:
    """Some k in [i, n) has right[k], and left holds at every j in [i, k)."""
    for k in range(i, n):
        if right[k]:
            return True
        if not left[k]:
            return False
    return False
