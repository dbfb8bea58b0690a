"""Shared checks for planning tests: what every returned plan must satisfy, whatever the planner."""

from __future__ import annotations

from collections import deque
from collections.abc import Callable
from itertools import pairwise

import numpy as np
import pytest

from clarinav.ltl import evaluate, parse
from clarinav.ltl.omega import stop_formula
from clarinav.planning import Plan
from clarinav.world import World


def check_plan(world: World, formula: str, plan: Plan, start: str | None = None) -> None:
    """The plan satisfies the formula (a task that ends: its trace followed by staying in the last region,
    decided by LTLf on the trace for `stop_formula`, which is the formula itself without X), moves
    between connected regions, avoids forbidden ones, and every waypoint lies in the region the plan
    claims for it."""
    assert plan.satisfiable, plan.reason
    assert not plan.cycle
    regions = list(plan.regions)
    assert regions and regions[0] == (start or world.start_region)
    assert evaluate(stop_formula(parse(formula)), regions), (formula, regions)
    check_geometry(world, plan, start_point=world.start_point if start is None else None)


def check_geometry(world: World, plan: Plan, start_point=None) -> None:
    """Moves between connected regions, no forbidden region, waypoints in the regions claimed for them,
    `cost` the arc length of the sampled curve; for a lasso the same for one lap, which closes."""
    regions = list(plan.regions)
    for a, b in pairwise(regions):
        assert a != b and world.connected(a, b), (a, b)
    assert not set(regions) & world.forbidden
    if start_point is not None:
        assert np.allclose(plan.waypoints[0], start_point)
    _check_curve(world, regions, plan.waypoints, plan.waypoint_visits, plan.cost)
    if plan.cycle:
        cycle = list(plan.cycle)
        assert cycle[-1] == regions[-1] and world.connected(regions[-1], cycle[0])
        for a, b in pairwise(cycle):
            assert a != b and world.connected(a, b), (a, b)
        assert not set(cycle) & world.forbidden
        assert np.allclose(plan.cycle_waypoints[0], plan.waypoints[-1])
        assert np.allclose(plan.cycle_waypoints[-1], plan.waypoints[-1])
        _check_curve(world, cycle, plan.cycle_waypoints, plan.cycle_waypoint_visits, plan.cycle_cost)


def _check_curve(world: World, regions: list[str], waypoints, visits, cost: float) -> None:
    assert len(waypoints) == len(visits) >= 2
    assert visits[0] == 0 and visits[-1] == len(regions) - 1
    assert all(0 <= later - earlier <= 1 for earlier, later in pairwise(visits))
    for point, visit in zip(waypoints, visits, strict=True):
        assert world.region(regions[visit]).contains(point), (point, regions[visit])
    # consecutive waypoints share a region: the one claimed for the later (a junction is in both)
    for i in range(1, len(visits)):
        assert world.region(regions[visits[i]]).contains(waypoints[i - 1])
    # cost is the arc length of the curve; the waypoints are samples of it, so their polyline is shorter
    points = np.asarray(waypoints)
    sampled = float(np.linalg.norm(np.diff(points, axis=0), axis=1).sum())
    assert sampled * (1 - 1e-9) - 1e-9 <= cost <= sampled * 1.02 + 1e-9, (cost, sampled)


def reachable_avoiding(world: World, source: str, avoid: set[str]) -> set[str]:
    """Regions reachable from `source` without entering forbidden regions or `avoid` (independent BFS)."""
    if source in avoid or source in world.forbidden:
        return set()
    seen = {source}
    queue = deque([source])
    while queue:
        for other in world.neighbours(queue.popleft()):
            if other not in seen and other not in avoid and other not in world.forbidden:
                seen.add(other)
                queue.append(other)
    return seen


@pytest.fixture
def assert_valid_plan() -> Callable[[World, str, Plan], None]:
    return check_plan


@pytest.fixture
def reachable() -> Callable[[World, str, set[str]], set[str]]:
    return reachable_avoiding
