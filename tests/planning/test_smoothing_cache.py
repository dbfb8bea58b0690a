"""The convex restriction is remembered per world, start and region sequence, bounded, and never shared
across worlds."""

from __future__ import annotations

from pathlib import Path

from clarinav.planning import planner
from clarinav.planning.entry_graph import Start
from clarinav.world import load_world

WORLDS = Path(__file__).resolve().parents[2] / "worlds"


def test_a_repeated_route_is_solved_once_and_gives_the_same_curve(monkeypatch) -> None:
    world = load_world(WORLDS / "paper.yaml")
    solves = []
    real = planner._solve_smooth_curve
    monkeypatch.setattr(planner, "_solve_smooth_curve", lambda w, s, r, c: solves.append(r) or real(w, s, r, c))
    route = ("start_area", "hall", "red_room")
    first = planner.smooth_curve(world, route)
    again = planner.smooth_curve(world, list(route))
    assert first is not None and again == first
    assert solves == [route]
    other_copy = load_world(WORLDS / "paper.yaml")
    assert planner.smooth_curve(other_copy, route) == first
    assert solves == [route, route]
    elsewhere = Start("start_area", (1.0, 1.0))
    moved = planner.smooth_curve(world, route, elsewhere)
    assert moved is not None and moved != first and moved[0][0][0] == (1.0, 1.0)
    assert solves == [route, route, route]


def test_the_memory_is_bounded(monkeypatch) -> None:
    world = load_world(WORLDS / "paper.yaml")
    monkeypatch.setattr(planner, "SMOOTHED_PER_WORLD", 2)
    monkeypatch.setattr(planner, "_solve_smooth_curve",
                        lambda w, s, r, c: ((((0.0, 0.0),), (0,)), float(len(r)), ((), ()), 0.0))
    for route in [("start_area",), ("start_area", "hall"), ("start_area", "hall", "red_room")]:
        planner.smooth_curve(world, route)
    start = Start.of(world)
    assert planner._smoothed.keys(world) == [(start, ("start_area", "hall"), ()),
                                              (start, ("start_area", "hall", "red_room"), ())]
