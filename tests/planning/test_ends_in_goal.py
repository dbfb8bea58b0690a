"""A plan for a task that ends stops inside the last place it asks to reach, well inside it, and stays.

On every example world: every one-goal task `F g` for every reachable region g, seeded sequences of two
and three goals, and any-order visits (the plan ends in whichever goal it reached last). "Well inside":
the final waypoint is at least half the region's inscribed radius (its Chebyshev radius, computed here
by a linear program) from every wall, and every waypoint of the last visit lies in the goal.
"""

from __future__ import annotations

import random
from functools import cache
from pathlib import Path

import numpy as np
import pytest
from scipy.optimize import linprog

from clarinav.planning import plan
from clarinav.world import Region, World, load_world

from .conftest import check_plan, reachable_avoiding

WORLDS = sorted((Path(__file__).resolve().parents[2] / "worlds").glob("*.yaml"))


@cache
def _world(path: Path) -> World:
    return load_world(path)


def chebyshev_radius(region: Region) -> float:
    """max r such that a disc of radius r fits in {x : A x <= b} (rows of A are unit normals)."""
    a, b = region.halfspaces
    result = linprog(c=[0.0, 0.0, -1.0], A_ub=np.hstack([a, np.ones((len(a), 1))]), b_ub=b,
                     bounds=[(None, None), (None, None), (0, None)])
    assert result.success
    return float(result.x[2])


def depth(region: Region, point) -> float:
    a, b = region.halfspaces
    return float(np.min(b - a @ np.asarray(point, dtype=float)))


def assert_ends_inside(world: World, result, goal: str) -> None:
    assert result.satisfiable, result.reason
    assert not result.cycle
    assert result.regions[-1] == goal, (goal, result.regions)
    region = world.region(goal)
    assert depth(region, result.waypoints[-1]) >= 0.5 * chebyshev_radius(region) - 1e-6
    last_visit = len(result.regions) - 1
    for point, visit in zip(result.waypoints, result.waypoint_visits, strict=True):
        if visit == last_visit:
            assert region.contains(point)


def _goals(world: World) -> list[str]:
    free = reachable_avoiding(world, world.start_region, set())
    return [r for r in world.ids if r in free and r != world.start_region]


@pytest.mark.parametrize("path", WORLDS, ids=[p.stem for p in WORLDS])
def test_every_one_goal_plan_ends_well_inside_its_goal(path: Path) -> None:
    world = _world(path)
    for goal in _goals(world):
        formula = f"F {goal}"
        result = plan(world, formula)
        check_plan(world, formula, result)
        assert_ends_inside(world, result, goal)


@pytest.mark.parametrize("path", WORLDS, ids=[p.stem for p in WORLDS])
def test_sequences_end_in_their_last_step_and_any_order_in_the_last_reached(path: Path) -> None:
    world = _world(path)
    rng = random.Random(f"ends-{world.name}")
    goals = _goals(world)
    for length in (2, 3):
        for _ in range(3):
            chosen = rng.sample(goals, length)
            body = chosen[-1]
            for goal in reversed(chosen[:-1]):
                body = f"{goal} & F({body})"
            formula = f"F({body})"
            result = plan(world, formula)
            check_plan(world, formula, result)
            assert_ends_inside(world, result, chosen[-1])
            any_order = " & ".join(f"F {g}" for g in chosen)
            result = plan(world, any_order)
            check_plan(world, any_order, result)
            last = result.regions[-1]
            assert last in chosen and all(g in result.regions[:-1] for g in chosen if g != last)
            assert_ends_inside(world, result, last)


def test_office_meeting_room_a_no_longer_ends_in_the_corridor() -> None:
    world = _world(next(p for p in WORLDS if p.stem == "office"))
    result = plan(world, "F meeting_room_a")
    assert result.regions == ("lobby", "corridor", "meeting_room_a")
    assert_ends_inside(world, result, "meeting_room_a")


def test_the_end_rule_holds_for_the_polyline_and_gcs_too() -> None:
    world = _world(next(p for p in WORLDS if p.stem == "office"))
    for options in ({"smooth": False}, {"method": "gcs"}):
        result = plan(world, "F ben_office & F meeting_room_a", **options)
        assert result.regions[-1] in ("ben_office", "meeting_room_a")
        assert_ends_inside(world, result, result.regions[-1])
