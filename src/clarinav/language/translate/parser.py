"""Rule-based semantic parser of lifted instructions: tokens (lexicon.py) -> grammar (lifted.lark) -> formula.

lark's Earley parser keeps every reading of an ambiguous sentence; the parser is *confident* only when the
sentence parses and all its readings mean the same formula. Otherwise the embedded translator asks the
learned model. Formulas are built as Spot-syntax strings over the lifted atoms of lifting.py.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from importlib import resources

from lark import Lark, Token, Transformer
from lark.exceptions import LarkError
from lark.visitors import CollapseAmbiguities

from clarinav.language.translate.lexicon import simplify, tokens

MAX_READINGS = 64

Goal = tuple[str, tuple[str, ...]]  # ("one" | "all" | "any", atoms)


@dataclass(frozen=True)
class ParseResult:
    """The readings of a sentence; `formula` is set when they all agree."""

    readings: tuple[str, ...]

    @property
    def confident(self) -> bool:
        return len(self.readings) == 1

    @property
    def formula(self) -> str | None:
        return self.readings[0] if self.confident else None


@lru_cache(maxsize=1)
def _grammar() -> Lark:
    text = resources.files("clarinav.language.translate").joinpath("lifted.lark").read_text(encoding="utf-8")
    return Lark(text, parser="earley", ambiguity="explicit", lexer="basic")


def parse_lifted(lifted: str) -> ParseResult:
    """All distinct formulas the grammar reads into a lifted sentence (none if it does not parse)."""
    sequence = tokens(lifted)
    return _parse_tokens(" ".join(simplify(sequence))) if sequence else ParseResult(())


@lru_cache(maxsize=4096)
def _parse_tokens(sequence: str) -> ParseResult:
    """Sentences share token sequences ("go to ph0 then ph1"), so parses are cached by them."""
    if not sequence:
        return ParseResult(())
    try:
        tree = _grammar().parse(sequence)
    except LarkError:
        return ParseResult(())
    readings: dict[str, None] = {}
    for derivation in CollapseAmbiguities().transform(tree)[:MAX_READINGS]:
        readings[_Semantics().transform(derivation)] = None
    return ParseResult(tuple(readings))


def _atom(token: str) -> str:
    return "p" + token[2:]


def _disjunction(atoms: tuple[str, ...]) -> str:
    return atoms[0] if len(atoms) == 1 else "(" + " | ".join(atoms) + ")"


Conjuncts = frozenset[str]


def _render(conjuncts: Conjuncts) -> str:
    """One canonical string per set of conjuncts, so equal readings compare equal."""
    parts = sorted(conjuncts)
    if not parts:
        return "1"
    return parts[0] if len(parts) == 1 else " & ".join(f"({p})" for p in parts)


def _eventually(goals: list[Goal]) -> Conjuncts:
    """F(g1 & F(g2 & ...)): every goal of an 'all' step must come before the rest of the sequence."""
    if not goals:
        return frozenset()
    (mode, atoms), rest = goals[0], _eventually(goals[1:])
    tails = [atoms] if mode == "any" else [(a,) for a in atoms]
    parts = set()
    for tail in tails:
        here = _disjunction(tail)
        parts.add(f"F({here})" if not rest else f"F({here} & {_render(rest)})")
    return frozenset(parts)


def _avoid(goal: Goal) -> Conjuncts:
    return frozenset({f"G(!{_disjunction(goal[1])})"})


def _until(avoided: Goal, target: Goal) -> Conjuncts:
    mode, atoms = target
    targets = [atoms] if mode == "any" else [(a,) for a in atoms]
    return frozenset(f"!{_disjunction(avoided[1])} U {_disjunction(t)}" for t in targets)


class _Semantics(Transformer):
    """Tree -> formula string. Steps become lists of goals; clauses become conjuncts."""

    def one(self, children: list[Token]) -> Goal:
        return ("one", tuple(_atom(c) for c in children if c.type == "PH"))

    def all(self, children: list[Token]) -> Goal:
        return ("all", tuple(_atom(c) for c in children if c.type == "PH"))

    def any(self, children: list[Token]) -> Goal:
        return ("any", tuple(_atom(c) for c in children if c.type == "PH"))

    @staticmethod
    def _goals(children: list) -> list[Goal]:
        return [c for c in children if isinstance(c, tuple)]

    def visit(self, children: list) -> list[Goal]:
        return self._goals(children)

    def deliver(self, children: list) -> list[Goal]:
        return [(mode, tuple("w" + atom[1:] for atom in atoms)) for mode, atoms in self._goals(children)]

    def via(self, children: list) -> list[Goal]:
        target, through = self._goals(children)
        return [through, target]

    def through_to(self, children: list) -> list[Goal]:
        return self._goals(children)

    def back(self, children: list) -> list[Goal]:
        return self._goals(children) or [("one", ("home",))]

    @staticmethod
    def _steps(children: list) -> list[list[Goal]]:
        return [c for c in children if isinstance(c, list)]

    def sequence(self, children: list) -> Conjuncts:
        return _eventually([goal for step in self._steps(children) for goal in step])

    def after(self, children: list) -> Conjuncts:
        later, earlier = self._steps(children)
        return _eventually(earlier + later)

    def leading_after(self, children: list) -> Conjuncts:
        earlier, later = self._steps(children)
        return _eventually(earlier + later)

    def avoid(self, children: list) -> Conjuncts:
        return _avoid(self._goals(children)[0])

    def avoid_until(self, children: list) -> Conjuncts:
        avoided, target = self._goals(children)
        return _until(avoided, target)

    def reach_without(self, children: list) -> Conjuncts:
        target, avoided = self._goals(children)
        return _until(avoided, target)

    def without_reach(self, children: list) -> Conjuncts:
        avoided, target = self._goals(children)
        return _until(avoided, target)

    def stay(self, children: list) -> Conjuncts:
        return frozenset({f"G({_disjunction(self._goals(children)[0][1])})"})

    def sentence(self, children: list) -> Conjuncts:
        return frozenset().union(*(c for c in children if isinstance(c, frozenset)))

    def start(self, children: list) -> str:
        return _render(frozenset().union(*(c for c in children if isinstance(c, frozenset))))
