"""Every mission pattern (Menghi et al., TSE 2019), planned on the example worlds and checked independently.

The formulas are written here from the patterns' meaning, over three goal rooms a, b, c with a single
door each (so strict orders can be kept), a neighbour n of a, and a region d whose removal keeps the goals
reachable. The check does not trust the planner's automata: Spot must accept the infinite word
regions·cycle^ω (for a task that ends, regions·last^ω), each letter a full cube; a task that ends also
satisfies the formula's LTLf reading on its trace (our evaluator on `stop_formula`, which is the formula
itself when it has no X).
"""

from __future__ import annotations

import random
from functools import cache
from pathlib import Path

import pytest

from clarinav.ltl import evaluate, parse
from clarinav.ltl.omega import has_next, infinite_text, lasso_word, stop_formula
from clarinav.planning import plan
from clarinav.world import World, load_world

from .conftest import check_geometry, reachable_avoiding

spot = pytest.importorskip("spot")

WORLDS = Path(__file__).resolve().parents[2] / "worlds"
PATTERN_WORLDS = ("office", "hospital", "house", "school")   # 3+ rooms with one door, and a spare region


def at_least(a: str, times: int) -> str:
    """`a` entered at least `times` separate times: each further visit after leaving it."""
    body = a
    for _ in range(times - 1):
        body = f"{a} & F(!{a} & F({body}))"
    return f"F({body})"


def at_most(a: str, times: int) -> str:
    return f"!{at_least(a, times + 1)}"


def exactly(a: str, times: int) -> str:
    return f"{at_least(a, times)} & {at_most(a, times)}"


def patterns(a: str, b: str, c: str, n: str, d: str, start: str, step: str) -> dict[str, tuple[str, bool]]:
    """pattern name -> (formula, whether the plan must be a lasso); `step` is a neighbour of `start`."""
    ordered = f"F({a} & F({b} & F {c})) & (!{b} U {a}) & (!{c} U {b})"
    once = f"(!{a} U ({a} & X(!{a} U {b}))) & (!{b} U ({b} & X(!{b} U {c})))"
    patrol = f"G F {a} & G F {b} & G F {c}"
    return {
        # coverage
        "visit": (f"F {a} & F {b} & F {c}", False),
        "sequenced visit": (f"F({a} & F({b} & F {c}))", False),
        "ordered visit": (ordered, False),
        "strict ordered visit": (f"{ordered} & {once}", False),
        "fair visit": (f"F {a} & F {b} & G({a} -> X(!{a} U {b})) & G({b} -> X(!{b} U {a}))", True),
        # surveillance
        "patrolling": (patrol, True),
        "sequenced patrolling": (f"G F({a} & F({b} & F {c}))", True),
        "ordered patrolling": (f"{patrol} & (!{b} U {a}) & (!{c} U {b}) & G({b} -> X(!{b} U {c})) "
                               f"& G({c} -> X(!{c} U {a}))", True),
        "strict ordered patrolling": (f"{patrol} & (!{b} U {a}) & (!{c} U {b}) & G({a} -> X(!{a} U {b})) "
                                      f"& G({b} -> X(!{b} U {c})) & G({c} -> X(!{c} U {a}))", True),
        "fair patrolling": (f"G F {a} & G F {b} & G({a} -> X(!{a} U {b})) & G({b} -> X(!{b} U {a}))", True),
        # avoidance
        "global avoidance": (f"F {a} & F {b} & G !{d}", False),
        "past avoidance": (f"(!{d} U {a}) & F {b}", False),
        "future avoidance": (f"F {a} & G({a} -> X G !{d})", False),
        "at least 2": (at_least(a, 2), False),
        "at most 2": (f"{at_most(a, 2)} & F {b}", False),
        "exactly 3": (exactly(a, 3), False),
        "exactly 5": (exactly(a, 5), False),
        "exactly 2 then b": (f"{exactly(a, 2)} & F({b} & !F {a})", False),
        # triggers
        "instantaneous reaction": (f"F {a} & G({a} -> X {n})", False),
        "delayed reaction": (f"F {a} & G({a} -> F {b})", False),
        "prompt reaction, ongoing": (f"G F {a} & G F {b} & G({a} -> X {n})", True),
        "bound reaction": (f"F {a} & G({a} -> ({n} | X {n} | X X {n}))", False),
        "wait": (f"{start} U {step}", False),
        "trigger rule alone": (f"G({a} -> F {b})", False),
        # combinations
        "patrol and avoid": (f"G F {a} & G F {b} & G !{d}", True),
        "patrol with counting": (f"G F {a} & G F {b} & {at_most(c, 1)}", True),
        "rule while patrolling": (f"G F {b} & G F {c} & G({b} -> F {a})", True),
    }


@cache
def _world(name: str) -> World:
    return load_world(WORLDS / f"{name}.yaml")


def _roles(world: World) -> tuple[str, ...]:
    """Goals a, b, c (rooms with one allowed door), a's neighbour n, d whose removal keeps them reachable,
    the start and a neighbour of it."""
    rng = random.Random(world.name)
    start = world.start_region
    free = reachable_avoiding(world, start, set())
    dead_ends = [r for r in world.ids if r in free and r != start
                 and len([m for m in world.neighbours(r) if m not in world.forbidden]) == 1]
    a, b, c = rng.sample(dead_ends, 3)
    n = next(m for m in world.neighbours(a) if m not in world.forbidden)
    spare = [r for r in free if r not in {a, b, c, n, start}
             and {a, b, c} <= reachable_avoiding(world, start, {r})]
    d = rng.choice(sorted(spare))
    step = next(m for m in world.neighbours(start) if m not in world.forbidden)
    return a, b, c, n, d, start, step


def spot_accepts(formula: str, world: World, prefix: tuple[str, ...], cycle: tuple[str, ...]) -> bool:
    automaton = spot.translate(spot.formula(infinite_text(parse(formula))))
    word = spot.parse_word(lasso_word(prefix, cycle, world.ids), automaton.get_dict())
    return automaton.intersects(word.as_automaton())


CASES = [(w, p) for w in PATTERN_WORLDS for p in patterns(*"abcndst")]


@pytest.mark.parametrize(("world_name", "pattern"), CASES, ids=[f"{w}-{p}" for w, p in CASES])
def test_every_pattern_is_planned_and_the_plan_satisfies_it(world_name: str, pattern: str) -> None:
    world = _world(world_name)
    formula, ongoing = patterns(*_roles(world))[pattern]
    result = plan(world, formula)
    assert result.satisfiable, (formula, result.reason)
    assert result.ongoing == ongoing, (formula, result.regions, result.cycle)
    assert result.regions[0] == world.start_region
    check_geometry(world, result, start_point=world.start_point)
    assert spot_accepts(formula, world, result.regions, result.cycle), (formula, result.regions, result.cycle)
    if not ongoing:
        assert evaluate(stop_formula(parse(formula)), result.regions)
        if not has_next(parse(formula)):
            assert evaluate(parse(formula), result.regions)


def test_the_check_rejects_a_wrong_lasso() -> None:
    world = _world("office")
    a, b, *_ = _roles(world)
    formula = f"G F {a} & G F {b}"
    result = plan(world, formula)
    assert spot_accepts(formula, world, result.regions, result.cycle)
    without_b = tuple(r for r in result.cycle if r != b)
    assert not spot_accepts(formula, world, result.regions, without_b)
    assert not spot_accepts(formula, world, result.regions, ())


def test_an_infeasible_ongoing_task_says_why() -> None:
    hospital = _world("hospital")
    result = plan(hospital, "G F sterile_supply & G F lobby")
    assert not result.satisfiable and "operating_theatre" in result.reason
    office = _world("office")
    result = plan(office, "G F kitchen & G F lobby & G !corridor")
    assert not result.satisfiable and result.reason
    a, b, *_ = _roles(office)
    result = plan(office, f"G F {a} & G F {b} & G({a} -> X {b})")    # b is not next to a
    assert not result.satisfiable and result.reason
