"""The convex restriction is remembered per world and region sequence, bounded, and never shared across worlds."""

from __future__ import annotations

from pathlib import Path

from clarinav.planning import planner
from clarinav.world import load_world

WORLDS = Path(__file__).resolve().parents[2] / "worlds"


def test_a_repeated_route_is_solved_once_and_gives_the_same_curve(monkeypatch) -> None:
    world = load_world(WORLDS / "paper.yaml")
    solves = []
    real = planner._solve_smooth_curve
    monkeypatch.setattr(planner, "_solve_smooth_curve", lambda w, r: solves.append(r) or real(w, r))
    route = ("start_area", "hall", "red_room")
    first = planner.smooth_curve(world, route)
    again = planner.smooth_curve(world, list(route))
    assert first is not None and again == first
    assert solves == [route]
    other_copy = load_world(WORLDS / "paper.yaml")
    assert planner.smooth_curve(other_copy, route) == first
    assert solves == [route, route]


def test_the_memory_is_bounded(monkeypatch) -> None:
    world = load_world(WORLDS / "paper.yaml")
    monkeypatch.setattr(planner, "SMOOTHED_PER_WORLD", 2)
    monkeypatch.setattr(planner, "_solve_smooth_curve", lambda w, r: ((((0.0, 0.0),), (0,)), float(len(r))))
    for route in [("start_area",), ("start_area", "hall"), ("start_area", "hall", "red_room")]:
        planner.smooth_curve(world, route)
    assert list(planner._smoothed[world]) == [("start_area", "hall"), ("start_area", "hall", "red_room")]
