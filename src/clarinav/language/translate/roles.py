"""The role each place plays in a lifted formula (required: positive, avoided: negated), and one form per
lifted formula so the grammar's readings and the training labels compare whatever their conjuncts' order.

Used to stop a learned template from overriding the grammar with a reading that swaps places: `!p1 U p0`
and `F p0 & G !p1` give p0 and p1 the same roles (a difference of convention), `F p1 & G !p0` does not
(the robot would go where it should stay out of).
"""

from __future__ import annotations

from functools import lru_cache

from clarinav.ltl import And, Atom, Formula, Not, nnf, to_spot


@lru_cache(maxsize=4096)
def canonical(formula: Formula) -> Formula:
    """The formula with its top-level conjuncts in one order: `F p0 & G !p1` for `G !p1 & F p0`."""
    if isinstance(formula, And):
        return And(*sorted(formula.args, key=_order))
    return formula


def _order(part: Formula) -> str:
    """The sort key of a conjunct: its Spot text, parenthesised when it has a space."""
    text = to_spot(part)
    return f"({text})" if " " in text and not text.startswith("(") else text


@lru_cache(maxsize=4096)
def roles(formula: Formula) -> frozenset[tuple[str, bool]]:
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

    walk(nnf(formula))
    return frozenset(found)
