"""Rule-based semantic parser of lifted instructions: tokens (lexicon.py) -> grammar (lifted.lark) -> formula.

lark's Earley parser keeps every reading of an ambiguous sentence; the parser is *confident* only when the
sentence parses and all its readings mean the same formula. Otherwise the embedded translator asks the
learned model. The semantics build `clarinav.ltl` formulas over the lifted atoms of lifting.py (``p<i>``,
``w<i>``, ``home``), which `lifting.fill` then instantiates on the map: no formula is written as text.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from functools import lru_cache
from importlib import resources

from lark import Lark, Token, Transformer
from lark.exceptions import LarkError, VisitError
from lark.visitors import CollapseAmbiguities

from clarinav.language.text import normalise_text as normalise
from clarinav.language.translate.lexicon import simplify, tokens
from clarinav.ltl import Always, Atom, Eventually, Formula, Not, Until, conj, disj, to_spot

MAX_READINGS = 64

Goal = tuple[str, tuple[str, ...]]  # ("one" | "all" | "any", atoms)


@dataclass(frozen=True)
class ParseResult:
    """The readings of a sentence; `formula` is set when they all agree."""

    readings: tuple[Formula, ...]

    @property
    def confident(self) -> bool:
        return len(self.readings) == 1

    @property
    def formula(self) -> Formula | None:
        return self.readings[0] if self.confident else None


@lru_cache(maxsize=1)
def _grammar() -> Lark:
    text = resources.files("clarinav.language.translate").joinpath("lifted.lark").read_text(encoding="utf-8")
    return Lark(text, parser="earley", ambiguity="explicit", lexer="basic")


def construction(lifted: str) -> str:
    """The grammar tokens of a lifted sentence ("VISIT ph0 WITHOUT ph1"), '' when a word is unknown:
    sentences built the same way share it, whatever their wording."""
    sequence = tokens(lifted)
    return " ".join(simplify(sequence)) if sequence else ""


AVOID_WORDS = frozenset({"AVOID", "NOTGO", "WITHOUT", "NOTFIRST"})
_IN_GROUP = frozenset({"AND", "OR", "COMMA", "EITHER", "BOTH"})


# A list of places said before its prohibition: "ph0 , ph1 and ph2 are never visited", "ph0 , ph1 never be
# entered", "ph0 and ph1 are completely off limits".
_LIST_PROHIBITED = re.compile(
    r"((?:ph\d+ (?:, )?(?:and |or |nor )?)+)(?:\w+ ){0,2}?(?:(?:should|must|are|is|shall|will|to) )?(?:never|not) "
    r"(?:ever )?(?:be )?(?:visited|entered|reached|approached|gone to)\b"
    r"|((?:ph\d+ (?:, )?(?:and |or )?)+)(?:are|is|be|remain|stay) (?:\w+ )?(?:off limits|out of bounds|forbidden"
    r"|prohibited|banned)\b")


def avoided_places(lifted: str) -> frozenset[str]:
    """Lifted atoms of the places named right after an avoid word ("never enter ph0 or ph1": p0, p1), or
    listed before a prohibition ("ph0 , ph1 and ph2 are never visited"), which no reading of the sentence
    may require visiting without also keeping out of them. In "avoid going to ph0 through ph1" the place
    avoided is the one gone through."""
    sequence = tokens(lifted, skip_unknown=True) or []
    found: set[str] = set()
    text = " ".join(normalise(lifted).replace(",", " , ").split())
    for match in _LIST_PROHIBITED.finditer(text):
        found |= {_atom(p) for p in re.findall(r"ph\d+", match.group(1) or match.group(2))}
    for index, token in enumerate(sequence):
        if token in AVOID_WORDS:
            group, after = _group_at(sequence, index + 1)
            if after < len(sequence) and sequence[after] in ("THROUGH", "PTHROUGH"):
                group, _ = _group_at(sequence, after + 1)
            found |= group
    return frozenset(found)


def _group_at(sequence: list[str], start: int) -> tuple[set[str], int]:
    """The lifted atoms of the places listed from `start` ("ph0 and ph1") and the index after them."""
    group: set[str] = set()
    index = start
    while index < len(sequence) and (sequence[index].startswith("ph") or sequence[index] in _IN_GROUP):
        if sequence[index].startswith("ph"):
            group.add(_atom(sequence[index]))
        index += 1
    return group, index


def parse_lifted(lifted: str) -> ParseResult:
    """All distinct formulas the grammar reads into a lifted sentence (none if it does not parse)."""
    return _parse_tokens(construction(lifted))


@lru_cache(maxsize=4096)
def _parse_tokens(sequence: str) -> ParseResult:
    """Sentences share token sequences ("go to ph0 then ph1"), so parses are cached by them."""
    if not sequence:
        return ParseResult(())
    try:
        tree = _grammar().parse(sequence)
    except LarkError:
        return ParseResult(())
    readings: dict[Formula, None] = {}
    for derivation in CollapseAmbiguities().transform(tree)[:MAX_READINGS]:
        try:
            readings[_Semantics().transform(derivation)] = None
        except VisitError as error:
            if not isinstance(error.orig_exc, _Unresolved):
                raise
    return ParseResult(tuple(readings))


def _atom(token: str) -> str:
    return "p" + token[2:]


def _disjunction(atoms: tuple[str, ...]) -> Formula:
    return disj(*(Atom(atom) for atom in atoms))


@dataclass(frozen=True)
class _Route:
    """The first and last goal of a route, for constraints phrased relative to it ("once there")."""

    first: Goal
    last: Goal


@dataclass(frozen=True)
class _Pending:
    """A constraint that needs a goal: `place` is allowed only once `after` is reached ('permit', with
    None meaning the route's last goal) or avoided until the route's first goal ('not_first')."""

    kind: str
    place: Goal
    after: Goal | None = None


@dataclass(frozen=True)
class _Side:
    """Constraints a step of a route brings along ("... without passing through ph1")."""

    conjuncts: frozenset[Formula]


class _Unresolved(Exception):
    """A reading whose pending constraint has no single route to refer to; it is dropped."""


Conjuncts = frozenset[Formula | _Route | _Pending]


def _render(conjuncts: Conjuncts) -> Formula:
    """The conjunction of the formulas, in one order per set (sorted by their Spot text), so equal readings
    are equal formulas."""
    return conj(*sorted((c for c in conjuncts if isinstance(c, Formula)), key=to_spot))


def _alternatives(goal: Goal) -> list[tuple[str, ...]]:
    """The atom sets a formula is stated for: the whole disjunction of an 'any' goal, else each atom
    ("all" goals are required one by one)."""
    mode, atoms = goal
    return [atoms] if mode == "any" else [(a,) for a in atoms]


def _eventually(goals: list[Goal]) -> Conjuncts:
    """F(g1 & F(g2 & ...)): every goal of an 'all' step must come before the rest of the sequence."""
    if not goals:
        return frozenset()
    rest = _eventually(goals[1:])
    parts = set()
    for tail in _alternatives(goals[0]):
        here = _disjunction(tail)
        parts.add(Eventually(here) if not rest else Eventually(conj(here, _render(rest))))
    return frozenset(parts)


def _route(items: list[Goal | _Side]) -> Conjuncts:
    """The sequence of goals, the constraints its steps brought along, and the route's ends."""
    goals = [item for item in items if not isinstance(item, _Side)]
    sides = frozenset().union(*(item.conjuncts for item in items if isinstance(item, _Side)))
    return _eventually(goals) | sides | {_Route(goals[0], goals[-1])} if goals else sides


def _resolve(conjuncts: Conjuncts) -> Conjuncts:
    """Turn pending constraints into formulas: permission to enter a place after a goal replaces avoiding
    it for ever by avoiding it until that goal."""
    routes = {c for c in conjuncts if isinstance(c, _Route)}
    resolved = {c for c in conjuncts if isinstance(c, Formula)}
    for pending in (c for c in conjuncts if isinstance(c, _Pending)):
        goal = pending.after
        if goal is None:
            if len(routes) != 1:
                raise _Unresolved(pending)
            route = next(iter(routes))
            goal = route.last if pending.kind == "permit" else route.first
        resolved = (resolved - _avoid(pending.place)) | _until(pending.place, goal)
    return frozenset(resolved)


def _avoid(goal: Goal) -> Conjuncts:
    return frozenset({Always(Not(_disjunction(goal[1])))})


def _until(avoided: Goal, target: Goal, kept_out: bool = True) -> Conjuncts:
    """(!)avoided U target: kept out of (or, with `kept_out` False, kept in) `avoided` until `target`."""
    held = Not(_disjunction(avoided[1])) if kept_out else _disjunction(avoided[1])
    return frozenset(Until(held, _disjunction(t)) for t in _alternatives(target))


class _Semantics(Transformer):
    """Tree -> formula. Steps become lists of goals; clauses become conjuncts."""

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

    def from_to(self, children: list) -> list[Goal]:
        """"go from ph0 to ph1": be in ph0, then go to ph1 (the Drone set's reading, and safe when the
        robot is already in ph0)."""
        return self._goals(children)

    def back(self, children: list) -> list[Goal]:
        return self._goals(children) or [("one", ("home",))]

    @staticmethod
    def _steps(children: list) -> list[list[Goal]]:
        return [c for c in children if isinstance(c, list)]

    def sequence(self, children: list) -> Conjuncts:
        return _route([item for step in self._steps(children) for item in step])

    def after(self, children: list) -> Conjuncts:
        later, earlier = self._steps_or_groups(children)
        return _route(earlier + later)

    def leading_after(self, children: list) -> Conjuncts:
        earlier, later = self._steps(children)
        return _route(earlier + later)

    def _steps_or_groups(self, children: list) -> list[list[Goal]]:
        return [c if isinstance(c, list) else [c] for c in children if isinstance(c, (list, tuple))]

    def avoid(self, children: list) -> Conjuncts:
        return _avoid(self._goals(children)[0])

    def avoid_until(self, children: list) -> Conjuncts:
        avoided, target = self._goals(children)
        return _until(avoided, target)

    def reach_without(self, children: list) -> Conjuncts:
        target, avoided = self._goals(children)
        return _until(avoided, target)

    def visit_without(self, children: list) -> list:
        """"reach ph0 without passing through ph1" is a step of the route (ph0) that brings a constraint
        along (ph1 avoided until ph0)."""
        target, avoided = self._goals(children)
        return [target, _Side(_until(avoided, target))]

    def without_visit(self, children: list) -> list:
        avoided, target = self._goals(children)
        return [target, _Side(_until(avoided, target))]

    def avoid_via(self, children: list) -> Conjuncts:
        """"avoid going to ph0 through ph1": reach ph0, not through ph1."""
        target, avoided = self._goals(children)
        return _until(avoided, target)

    def not_first(self, children: list) -> Conjuncts:
        return frozenset({_Pending("not_first", self._goals(children)[0])})

    def permit(self, children: list) -> Conjuncts:
        goal, place = self._goals(children)[:2]
        return frozenset({_Pending("permit", place, goal)})

    def permit_last(self, children: list) -> Conjuncts:
        """The place allowed is the one to go to, not the one to stay in ("stay in ph0 or go to ph1")."""
        goals = self._goals(children)
        stays_first = isinstance(children[0], Token) and children[0].type in ("STAY", "STAYPUT")
        return frozenset({_Pending("permit", goals[-1] if stays_first else goals[0])})

    def leave(self, children: list) -> Conjuncts:
        """"leave ph0": end up somewhere else."""
        return frozenset({Eventually(Not(_disjunction(self._goals(children)[0][1])))})

    def stay_until(self, children: list) -> Conjuncts:
        kept, target = self._goals(children)
        return _until(kept, target, kept_out=False)

    def stay(self, children: list) -> Conjuncts:
        return frozenset({Always(_disjunction(self._goals(children)[0][1]))})

    def sentence(self, children: list) -> Conjuncts:
        return frozenset().union(*(c for c in children if isinstance(c, frozenset)))

    def start(self, children: list) -> Formula:
        return _render(_resolve(frozenset().union(*(c for c in children if isinstance(c, frozenset)))))
