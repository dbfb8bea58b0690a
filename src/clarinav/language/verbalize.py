"""Formula -> English, using the map's region names, so the user can check what the robot understood.

Common shapes get natural wording: a chain of F(a & F(b & ...)) becomes "Go to a, then b"; G !a "never
enter a"; !a U b "do not enter a until you reach b"; G a "stay in a". Every mission pattern of the
catalogue (`clarinav.ltl.patterns`) is recognised by rebuilding it over the formula's places and comparing:
"Keep visiting a and b forever", "Visit a at most 3 times", "Whenever you reach a, go to b next". The
top-level conjunction is said clause by clause, visits first. Anything else is read literally, operator by
operator, so every formula gets a faithful reading.
"""

from __future__ import annotations

from collections import Counter
from collections.abc import Sequence
from functools import lru_cache
from itertools import permutations

from clarinav.language.grounding import describe
from clarinav.ltl import patterns
from clarinav.ltl import (
    Always,
    And,
    Atom,
    Constant,
    Eventually,
    Formula,
    Next,
    Not,
    Or,
    Release,
    Until,
    WeakNext,
    WeakUntil,
    conj,
)
from clarinav.world import World


def verbalize(formula: Formula, world: World) -> str:
    """One or more English sentences saying what `formula` asks of the robot on `world`."""
    parts = list(formula.args) if isinstance(formula, And) else [formula]
    clauses = []
    avoided = [p for p in parts if isinstance(p, Always) and isinstance(p.arg, Not) and _name(p.arg.arg, world)]
    core = [p for p in parts if p not in avoided]
    said = _pattern(conj(*core), world) if core else None
    if said is not None:
        clauses.append(said)
        parts = avoided
    visits = [p for p in parts if _is_visit(p)]
    others = [p for p in parts if not _is_visit(p)]
    if visits:
        clauses.append(_visits(visits, world))
    clauses.extend(_constraint(p, world) if _temporal(p) else f"at the start, {_literal(p, world)}"
                   for p in others)
    text = ", and ".join(clauses) if len(clauses) <= 2 else "; ".join(clauses[:-1]) + "; and " + clauses[-1]
    return text[0].upper() + text[1:] + "."


def verbalize_parts(parts: Sequence[tuple[Formula, bool]], world: World) -> str:
    """A combination said part by part: each part's formula read as `verbalize` reads it, and a part that
    follows the one before it ("then") said as such ("Visit the kitchen at least twice, then: go to the
    garden.")."""
    clauses: list[str] = []
    for formula, follows in parts:
        said = verbalize(formula, world).rstrip(".")
        said = said[0].lower() + said[1:]
        clauses.append(f"after that, {said}" if follows and clauses else said)
    if len(clauses) == 1:
        text = clauses[0]
    else:
        text = "; ".join(clauses[:-1]) + "; and " + clauses[-1] if len(clauses) > 2 else " and ".join(clauses) \
            if clauses[1].startswith("after that") else ", and ".join(clauses)
    return text[0].upper() + text[1:] + "."


def _name(f: Formula, world: World) -> str | None:
    """'the red room', "Maria's office", 'aisle 2' (grounding.describe's articles) for atoms, and 'either
    ... or ...' for disjunctions of atoms."""
    if isinstance(f, Atom):
        return describe((f.name,), world) if world.has(f.name) else f"'{f.name}'"
    if isinstance(f, Or) and all(isinstance(a, Atom) for a in f.args):
        names = [_name(a, world) for a in f.args]
        return "either " + ", ".join(names[:-1]) + " or " + names[-1]
    return None


def _chain(f: Formula, world: World) -> list[str] | None:
    """F(a & F(b & F c)) -> [a, b, c] (names), or None when `f` is not such a chain."""
    if not isinstance(f, Eventually):
        return None
    inner = f.arg
    here = _name(inner, world)
    if here is not None:
        return [here]
    if isinstance(inner, And) and len(inner.args) == 2:
        place, rest = inner.args
        if _name(place, world) is None:
            place, rest = rest, place
        name, tail = _name(place, world), _chain(rest, world)
        if name is not None and tail is not None:
            return [name, *tail]
    return None


def _temporal(f: Formula) -> bool:
    return isinstance(f, (Eventually, Always, Until, WeakUntil, Release, Next, WeakNext)) or any(
        _temporal(c) for c in f.children)


def _is_visit(f: Formula) -> bool:
    return isinstance(f, Eventually)


def _visits(visits: list[Formula], world: World) -> str:
    chains = [_chain(v, world) for v in visits]
    if all(c is not None and len(c) == 1 for c in chains) and len(chains) > 1:
        names = [c[0] for c in chains]
        return "visit " + ", ".join(names[:-1]) + " and " + names[-1] + " in any order"
    said = []
    for visit, chain in zip(visits, chains):
        if chain is None:
            said.append(_literal(visit, world))
        elif len(chain) == 1:
            said.append(f"go to {chain[0]}")
        else:
            said.append(f"go to {chain[0]}, " + ", ".join(f"then {c}" for c in chain[1:]))
    return ", and ".join(said)


def _constraint(f: Formula, world: World) -> str:
    if isinstance(f, Always) and isinstance(f.arg, Not) and _name(f.arg.arg, world):
        return f"never enter {_name(f.arg.arg, world).removeprefix('either ')}".replace(" or ", " or ")
    if isinstance(f, Always) and _name(f.arg, world):
        return f"stay in {_name(f.arg, world).removeprefix('either ')}"
    if isinstance(f, Until) and isinstance(f.left, Not) and _name(f.left.arg, world) and _name(f.right, world):
        return f"do not enter {_name(f.left.arg, world)} until you reach {_name(f.right, world)}"
    return _literal(f, world)


def _literal(f: Formula, world: World) -> str:
    """Operator-by-operator reading for shapes without a natural phrasing."""
    name = _name(f, world)
    if name is not None:
        return f"being in {name}"
    if isinstance(f, Constant):
        return "anything" if f.value else "nothing (impossible)"
    if isinstance(f, Not):
        return f"not {_literal(f.arg, world)}"
    if isinstance(f, And):
        return "both " + " and ".join(_literal(a, world) for a in f.args)
    if isinstance(f, Or):
        return "either " + " or ".join(_literal(a, world) for a in f.args)
    if isinstance(f, Eventually):
        return f"eventually {_literal(f.arg, world)}"
    if isinstance(f, Always):
        return f"always {_literal(f.arg, world)}"
    if isinstance(f, Next):
        return f"at the next step {_literal(f.arg, world)}"
    if isinstance(f, WeakNext):
        return f"at the next step, if there is one, {_literal(f.arg, world)}"
    if isinstance(f, Until):
        return f"{_literal(f.left, world)} until {_literal(f.right, world)}"
    if isinstance(f, WeakUntil):
        return f"{_literal(f.left, world)} until {_literal(f.right, world)}, or forever"
    if isinstance(f, Release):
        return f"{_literal(f.right, world)} until and including when {_literal(f.left, world)}"
    children = ", ".join(_literal(c, world) for c in f.children)
    return f"{type(f).__name__.lower()}({children})"


_TIMES = {1: "once", 2: "twice", 3: "three times", 4: "four times", 5: "five times"}
_SAID: dict[str, str] = {
    "ordered_visit": "visit {seq}, in that order (none before the one before it)",
    "strictly_ordered_visit": "visit {seq}, in that order, each only once",
    "fair_visit": "visit {all}, taking turns between them",
    "patrolling": "keep visiting {all} forever",
    "sequenced_patrolling": "keep visiting {seq}, round after round, forever",
    "ordered_patrolling": "keep visiting {seq} in that order forever (none before the one before it)",
    "strictly_ordered_patrolling": "keep visiting {seq} in that order forever, each once per round",
    "fair_patrolling": "keep visiting {all} forever, taking turns between them",
    "future_avoidance": "once you reach {0}, never enter {1} after that",
    "lower_restricted_avoidance": "visit {0} at least {n}",
    "upper_restricted_avoidance": "visit {0} at most {n}",
    "exact_restricted_avoidance": "visit {0} exactly {n}",
    "instantaneous_reaction": "whenever you are in {0}, be in {1} as well",
    "delayed_reaction": "whenever you reach {0}, go to {1} afterwards",
    "prompt_reaction": "whenever you reach {0}, go to {1} next",
    "bound_reaction": "be in {1} exactly when you are in {0}",
    "bound_delay": "go to {1} right after each visit to {0}, and at no other time",
    "wait": "stay in {0} until you reach {1}",
}
MAX_PERMUTED_PLACES = 3


def _shape(f: Formula) -> tuple:
    return type(f), len(f.children), f.atoms()


def _operators(f: Formula) -> tuple[tuple[str, int], ...]:
    """How many nodes of each operator a formula has: equal for a pattern and any instance of it."""
    counts = Counter(type(node).__name__ for node in f.subformulas() if not isinstance(node, (Atom, Or)))
    return tuple(sorted(counts.items()))


@lru_cache(maxsize=256)
def _pattern_operators(name: str, places: int) -> tuple[tuple[str, int], ...]:
    pattern = patterns.PATTERNS[name]
    dummies = [Atom(f"_{i}") for i in range(places)]
    return _operators(pattern.build(dummies) if pattern.kind == "list" else pattern.build(*dummies))


def _orders(core: Formula, places: list[Formula]) -> list[tuple[Formula, ...]]:
    """Place orders worth trying: every order of up to three places; for more, first mention and the
    order the formula's "not b until a" parts state."""
    if len(places) <= MAX_PERMUTED_PLACES:
        return list(permutations(places))
    before = {(node.right, node.left.arg) for node in core.subformulas()
              if isinstance(node, Until) and isinstance(node.left, Not)}
    remaining, stated = list(places), []
    while remaining:
        ready = [p for p in remaining if not any((q, p) in before for q in remaining if q != p)] or remaining
        stated.append(ready[0])
        remaining.remove(ready[0])
    return list(dict.fromkeys([tuple(places), tuple(stated)]))


def _pattern(core: Formula, world: World) -> str | None:
    """The catalogue pattern `core` is, said in English, or None: each pattern of the right shape is
    rebuilt over the formula's places and compared with `core`."""
    named = [node for node in core.subformulas() if _name(node, world) is not None]
    inner = {child for node in named if isinstance(node, Or) for child in node.children}
    places = list(dict.fromkeys(node for node in named if node not in inner))
    if not places:
        return None
    shape, operators = _shape(core), _operators(core)
    orders = _orders(core, places)
    for pattern in patterns.PATTERNS.values():
        if pattern.name not in _SAID:
            continue
        if pattern.kind == "count":
            if len(places) != 1:
                continue
            for n in range(2 if pattern.name == "lower_restricted_avoidance" else 1, patterns.MAX_COUNT + 1):
                if pattern.build(places[0], n) == core:
                    return _SAID[pattern.name].format(_name(places[0], world), n=_TIMES[n])
            continue
        if (pattern.kind == "pair" and len(places) != 2) or (len(places) == 1 and pattern.name != "patrolling"):
            continue
        if _pattern_operators(pattern.name, len(places)) != operators:
            continue
        for order in orders:
            built = pattern.build(list(order)) if pattern.kind == "list" else pattern.build(*order)
            if _shape(built) != shape:
                break
            if built == core:
                names = [_name(p, world) for p in order]
                return _SAID[pattern.name].format(*names, all=_and(names), seq=", then ".join(names))
    return None


def _and(names: list[str]) -> str:
    return names[0] if len(names) == 1 else ", ".join(names[:-1]) + " and " + names[-1]
