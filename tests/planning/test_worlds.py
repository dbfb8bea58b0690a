"""Every example world and a spread of formula shapes: plans are correct, feasibility matches an oracle."""

from __future__ import annotations

import random
from functools import cache
from itertools import pairwise
from pathlib import Path

import numpy as np
import pytest

from clarinav.planning import plan
from clarinav.planning.ending import end_point
from clarinav.world import World, load_world

WORLDS = sorted((Path(__file__).resolve().parents[2] / "worlds").glob("*.yaml"))
KINDS = ("visit", "sequence", "avoid", "until", "either", "all_of", "sequence_avoid")


@cache
def _world(path: Path) -> World:
    return load_world(path)


def _targets(world: World) -> tuple[str, str, str, str]:
    """Three goal regions and one region to avoid, chosen by a seeded draw among allowed regions."""
    rng = random.Random(world.name)
    allowed = [r for r in world.ids if r not in world.forbidden and r != world.start_region]
    a, b, c = rng.sample(allowed, 3) if len(allowed) >= 3 else (allowed * 3)[:3]
    avoid = rng.choice([r for r in allowed if r not in (a, b)] or [c])
    return a, b, c, avoid


def _case(world: World, kind: str, reachable) -> tuple[str, bool]:
    a, b, c, d = _targets(world)
    start = world.start_region
    free = reachable(world, start, set())
    without_d = reachable(world, start, {d})
    if kind == "visit":
        return f"F {a}", a in free
    if kind == "sequence":
        return f"F({a} & F({b} & F {c}))", {a, b, c} <= free
    if kind == "avoid":
        return f"F {a} & G !{d}", a in without_d
    if kind == "until":
        return f"!{d} U {a}", a in without_d
    if kind == "either":
        return f"F {a} | F {b}", bool({a, b} & free)
    if kind == "all_of":
        return f"F {a} & F {b} & F {c}", {a, b, c} <= free
    return f"F({a} & F {b}) & G !{d}", {a, b} <= without_d


@pytest.mark.parametrize("path", WORLDS, ids=[p.stem for p in WORLDS])
@pytest.mark.parametrize("kind", KINDS)
def test_plans_on_example_worlds(path: Path, kind: str, assert_valid_plan, reachable) -> None:
    world = _world(path)
    formula, feasible = _case(world, kind, reachable)
    result = plan(world, formula)
    assert result.satisfiable == feasible, (formula, result.reason)
    if feasible:
        assert_valid_plan(world, formula, result)
        assert result.planner.startswith("discrete search + convex restriction")
        assert result.warnings == ()
    else:
        assert result.reason


@pytest.mark.parametrize("path", WORLDS, ids=[p.stem for p in WORLDS])
def test_polyline_plans_cost_exactly_the_door_midpoint_polyline(path: Path, assert_valid_plan, reachable) -> None:
    world = _world(path)
    formula, feasible = _case(world, "sequence", reachable)
    assert feasible
    rough = plan(world, formula, smooth=False)
    assert_valid_plan(world, formula, rough)
    doors = [world.door(x, y).midpoint for x, y in pairwise(rough.regions)]
    expected = [world.start_point, *doors, end_point(world, rough.regions[-1], (doors or [world.start_point])[-1])]
    assert np.allclose(rough.waypoints, expected)
    smooth = plan(world, formula)
    assert_valid_plan(world, formula, smooth)
