"""The role each place plays in a lifted formula: required (appears positively) or avoided (negated).

Used to stop a learned template from overriding the grammar with a reading that swaps places: `!p1 U p0`
and `F p0 & G !p1` give p0 and p1 the same roles (a difference of convention), `F p1 & G !p0` does not
(the robot would go where it should stay out of).
"""

from __future__ import annotations

from functools import lru_cache

from clarinav.ltl import Atom, Formula, Not, nnf, parse


@lru_cache(maxsize=4096)
def roles(template: str) -> frozenset[tuple[str, bool]]:
    """(atom, positive) pairs of the formula in negation normal form."""
    found: set[tuple[str, bool]] = set()

    def walk(node: Formula) -> None:
        if isinstance(node, Atom):
            found.add((node.name, True))
        elif isinstance(node, Not) and isinstance(node.arg, Atom):
            found.add((node.arg.name, False))
        else:
            for child in node.children:
                walk(child)

    walk(nnf(parse(template)))
    return frozenset(found)
