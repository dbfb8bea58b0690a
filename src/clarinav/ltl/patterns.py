"""The mission-pattern catalogue of Menghi et al., "Specification Patterns for Robotic Missions" (IEEE TSE
2019, arXiv 1901.02077), as `clarinav.ltl` formulas.

Each builder takes the places (atoms, or a disjunction for "either ... or") in mission order and returns
the pattern's LTL template, in the variant peer NL-to-LTL work labels its data with (the "fixed" templates
of Lang2LTL's sampler: after a visit the robot need not leave at the very next step; "exactly N" is
"at least N and at most N", then out of the place for good, as the template's `a U G !a` ends). The
templates are read over infinite traces; docs/translation.md gives each one's English wordings and
read-back. `PATTERNS` lists them with their arity for the recogniser, the
read-back and the tests.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

from .formula import Always, Atom, Equiv, Eventually, Formula, Implies, Next, Not, Until, WeakUntil, conj

MAX_COUNT = 5  # restricted avoidance is defined (and fast to plan) up to five visits


def _places(places: Sequence[Formula]) -> list[Formula]:
    if not places:
        raise ValueError("a mission pattern needs at least one place")
    return list(places)


# --- coverage: reach places --------------------------------------------------------------------------
def visit(places: Sequence[Formula]) -> Formula:
    """Every place, in any order: F a & F b & ..."""
    return conj(*(Eventually(p) for p in _places(places)))


def sequenced_visit(places: Sequence[Formula]) -> Formula:
    """The places in this order, others allowed in between: F(a & F(b & F c))."""
    ps = _places(places)
    formula: Formula = Eventually(ps[-1])
    for place in reversed(ps[:-1]):
        formula = Eventually(conj(place, formula))
    return formula


def _not_before(ps: list[Formula]) -> list[Formula]:
    """!b U a, !c U b, ...: no place before its predecessor."""
    return [Until(Not(later), earlier) for earlier, later in zip(ps, ps[1:])]


def ordered_visit(places: Sequence[Formula]) -> Formula:
    """The places in this order, none before its predecessor: (!b U a) & (!c U b) & F c."""
    ps = _places(places)
    return conj(*_not_before(ps), Eventually(ps[-1]))


def _once_before_next(ps: list[Formula]) -> list[Formula]:
    """!a U (a U (!a U b)): one stay in a before b."""
    return [Until(Not(a), Until(a, Until(Not(a), b))) for a, b in zip(ps, ps[1:])]


def strictly_ordered_visit(places: Sequence[Formula]) -> Formula:
    """Ordered visit, and no place visited again before its successor."""
    ps = _places(places)
    return conj(ordered_visit(ps), *_once_before_next(ps))


def _alternates(a: Formula, b: Formula) -> Formula:
    """G(a -> (a W (!a & (!a W b)))): after leaving a, no return to a before b."""
    return Always(Implies(a, WeakUntil(a, conj(Not(a), WeakUntil(Not(a), b)))))


def _fair(ps: list[Formula]) -> list[Formula]:
    return [_alternates(a, b) for a, b in zip(ps, ps[1:] + ps[:1])] if len(ps) > 1 else []


def fair_visit(places: Sequence[Formula]) -> Formula:
    """Every place, each visited about as often as the others (no place twice before the next one)."""
    ps = _places(places)
    return conj(visit(ps), *_fair(ps))


# --- surveillance: reach places forever ------------------------------------------------------------
def patrolling(places: Sequence[Formula]) -> Formula:
    """Every place, again and again: G F a & G F b & ..."""
    return conj(*(Always(Eventually(p)) for p in _places(places)))


def sequenced_patrolling(places: Sequence[Formula]) -> Formula:
    """Round after round in this order: G F(a & F(b & F c))."""
    return Always(sequenced_visit(places))


def ordered_patrolling(places: Sequence[Formula]) -> Formula:
    """Rounds in this order, none before its predecessor in any round."""
    ps = _places(places)
    back = [_alternates(later, earlier) for earlier, later in zip(ps, ps[1:])]
    return conj(sequenced_patrolling(ps), *_not_before(ps), *back)


def strictly_ordered_patrolling(places: Sequence[Formula]) -> Formula:
    """Ordered rounds, and no place visited twice within a round."""
    ps = _places(places)
    return conj(ordered_patrolling(ps), *(_alternates(a, b) for a, b in zip(ps, ps[1:])))


def fair_patrolling(places: Sequence[Formula]) -> Formula:
    """Every place forever, each as often as the others."""
    ps = _places(places)
    return conj(Always(visit(ps)), *_fair(ps))


# --- avoidance -------------------------------------------------------------------------------------------
def past_avoidance(avoided: Formula, until: Formula) -> Formula:
    """Keep out of `avoided` until `until` is reached: !a U b."""
    return Until(Not(avoided), until)


def global_avoidance(places: Sequence[Formula]) -> Formula:
    """Never enter any of the places: G !a & G !b & ..."""
    return conj(*(Always(Not(p)) for p in _places(places)))


def future_avoidance(trigger: Formula, avoided: Formula) -> Formula:
    """Once `trigger` is reached, never enter `avoided` afterwards: G(a -> X G !b)."""
    return Always(Implies(trigger, Next(Always(Not(avoided)))))


def _count(n: int) -> int:
    if not 1 <= n <= MAX_COUNT:
        raise ValueError(f"visit counts go from 1 to {MAX_COUNT}, not {n}")
    return n


def _at_least(place: Formula, n: int) -> Formula:
    """F(a & (a U (!a & (!a U ...F a)))): n separate visits, leaving `place` in between."""
    formula: Formula = Eventually(place)
    for _ in range(n - 1):
        formula = Eventually(conj(place, Until(place, conj(Not(place), Until(Not(place), formula)))))
    return formula


def lower_restricted_avoidance(place: Formula, n: int) -> Formula:
    """At least n separate visits."""
    return _at_least(place, _count(n))


def upper_restricted_avoidance(place: Formula, n: int) -> Formula:
    """At most n separate visits: not n + 1 of them."""
    return Not(_at_least(place, _count(n) + 1))


def exact_restricted_avoidance(place: Formula, n: int) -> Formula:
    """Exactly n separate visits, then out for good (F G !a), as the published template ends in `a U G !a`."""
    return conj(lower_restricted_avoidance(place, n), upper_restricted_avoidance(place, n),
                Eventually(Always(Not(place))))


# --- triggers: rules that hold all the time ------------------------------------------------------------
def instantaneous_reaction(trigger: Formula, response: Formula) -> Formula:
    """Whenever `trigger` holds, `response` holds too: G(a -> b)."""
    return Always(Implies(trigger, response))


def delayed_reaction(trigger: Formula, response: Formula) -> Formula:
    """Whenever `trigger` is reached, `response` is reached later: G(a -> F b)."""
    return Always(Implies(trigger, Eventually(response)))


def prompt_reaction(trigger: Formula, response: Formula) -> Formula:
    """Whenever `trigger` is reached, `response` at the very next step: G(a -> X b)."""
    return Always(Implies(trigger, Next(response)))


def bound_reaction(trigger: Formula, response: Formula) -> Formula:
    """`response` exactly when `trigger`: G(a <-> b)."""
    return Always(Equiv(trigger, response))


def bound_delay(trigger: Formula, response: Formula) -> Formula:
    """`response` at the next step exactly when `trigger` now: G(a <-> X b)."""
    return Always(Equiv(trigger, Next(response)))


def wait(held: Formula, until: Formula) -> Formula:
    """Stay in `held` until `until`: a U b."""
    return Until(held, until)


@dataclass(frozen=True)
class Pattern:
    """A catalogue entry: `kind` says how the builder is called: "list" (places), "pair" (two places) or
    "count" (a place and a number of visits)."""

    name: str
    family: str
    kind: str
    build: Callable[..., Formula]


PATTERNS: dict[str, Pattern] = {p.name: p for p in (
    Pattern("visit", "coverage", "list", visit),
    Pattern("sequenced_visit", "coverage", "list", sequenced_visit),
    Pattern("ordered_visit", "coverage", "list", ordered_visit),
    Pattern("strictly_ordered_visit", "coverage", "list", strictly_ordered_visit),
    Pattern("fair_visit", "coverage", "list", fair_visit),
    Pattern("patrolling", "surveillance", "list", patrolling),
    Pattern("sequenced_patrolling", "surveillance", "list", sequenced_patrolling),
    Pattern("ordered_patrolling", "surveillance", "list", ordered_patrolling),
    Pattern("strictly_ordered_patrolling", "surveillance", "list", strictly_ordered_patrolling),
    Pattern("fair_patrolling", "surveillance", "list", fair_patrolling),
    Pattern("past_avoidance", "avoidance", "pair", past_avoidance),
    Pattern("global_avoidance", "avoidance", "list", global_avoidance),
    Pattern("future_avoidance", "avoidance", "pair", future_avoidance),
    Pattern("lower_restricted_avoidance", "avoidance", "count", lower_restricted_avoidance),
    Pattern("upper_restricted_avoidance", "avoidance", "count", upper_restricted_avoidance),
    Pattern("exact_restricted_avoidance", "avoidance", "count", exact_restricted_avoidance),
    Pattern("instantaneous_reaction", "trigger", "pair", instantaneous_reaction),
    Pattern("delayed_reaction", "trigger", "pair", delayed_reaction),
    Pattern("prompt_reaction", "trigger", "pair", prompt_reaction),
    Pattern("bound_reaction", "trigger", "pair", bound_reaction),
    Pattern("bound_delay", "trigger", "pair", bound_delay),
    Pattern("wait", "trigger", "pair", wait),
)}


def build(name: str, places: Sequence[Formula], count: int | None = None) -> Formula:
    """The formula of pattern `name` over `places` (and `count` for restricted avoidance)."""
    pattern = PATTERNS[name]
    if pattern.kind == "list":
        return pattern.build(places)
    if pattern.kind == "pair":
        if len(places) != 2:
            raise ValueError(f"{name} relates two places, not {len(places)}")
        return pattern.build(*places)
    if len(places) != 1 or count is None:
        raise ValueError(f"{name} counts the visits of one place")
    return pattern.build(places[0], count)


def atoms(*names: str) -> list[Formula]:
    return [Atom(name) for name in names]
