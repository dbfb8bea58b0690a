"""The role each place plays in a lifted formula (required: positive, avoided: negated), and one spelling
per lifted formula so the grammar's readings and the training labels compare as strings.

Used to stop a learned template from overriding the grammar with a reading that swaps places: `!p1 U p0`
and `F p0 & G !p1` give p0 and p1 the same roles (a difference of convention), `F p1 & G !p0` does not
(the robot would go where it should stay out of).
"""

from __future__ import annotations

from functools import lru_cache

from clarinav.ltl import And, Atom, Formula, Not, nnf, parse, to_spot


@lru_cache(maxsize=4096)
def canonical(template: str) -> str:
    """Spot syntax with the top-level conjuncts sorted: 'F p0 & G !p1' for '(G(!p1)) & (F(p0))'."""
    formula = parse(template)
    if isinstance(formula, And):
        return " & ".join(sorted(_wrapped(to_spot(part)) for part in formula.args))
    return to_spot(formula)


def _wrapped(text: str) -> str:
    return f"({text})" if " " in text and not text.startswith("(") else text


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
