"""Shared checks for planning tests: what every returned plan must satisfy, whatever the planner."""

from __future__ import annotations

from collections import deque
from collections.abc import Callable
from itertools import pairwise

import numpy as np
import pytest

from clarinav.ltl import evaluate, parse
from clarinav.planning import Plan
from clarinav.world import World


def check_plan(world: World, formula: str, plan: Plan) -> None:
    """The plan satisfies the formula, moves between connected regions, avoids forbidden ones, and
    every waypoint lies in the region the plan claims for it."""
    assert plan.satisfiable, plan.reason
    regions = list(plan.regions)
    assert regions and regions[0] == world.start_region
    assert evaluate(parse(formula), regions), (formula, regions)
    for a, b in pairwise(regions):
        assert a != b and world.connected(a, b), (a, b)
    assert not set(regions) & world.forbidden
    assert len(plan.waypoints) == len(plan.waypoint_visits) >= 2
    assert np.allclose(plan.waypoints[0], world.start_point)
    visits = plan.waypoint_visits
    assert visits[0] == 0 and visits[-1] == len(regions) - 1
    assert all(0 <= later - earlier <= 1 for earlier, later in pairwise(visits))
    for point, visit in zip(plan.waypoints, visits, strict=True):
        assert world.region(regions[visit]).contains(point), (point, regions[visit])
    # consecutive waypoints share a region: the one claimed for the later (a junction is in both)
    for i in range(1, len(visits)):
        assert world.region(regions[visits[i]]).contains(plan.waypoints[i - 1])
    # cost is the arc length of the curve; the waypoints are samples of it, so their polyline is shorter
    points = np.asarray(plan.waypoints)
    sampled = float(np.linalg.norm(np.diff(points, axis=0), axis=1).sum())
    assert sampled * (1 - 1e-9) <= plan.cost <= sampled * 1.02 + 1e-9, (plan.cost, sampled)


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
