"""The full GCS solve: its plans are valid, its bound is below every plan, and ours are close to it."""

from __future__ import annotations

import sys
from pathlib import Path

import pytest

from clarinav.planning import plan
from clarinav.world import load_world

pytest.importorskip("pydrake.geometry.optimization")

WORLDS = Path(__file__).resolve().parents[2] / "worlds"
# Small worlds where the relaxation solves in about a second; measured gaps are listed in docs/planning.md.
CASES = [
    ("paper", "F(red_room & F green_room) & G !blue_room"),
    ("paper", "F hall & F green_room & F red_room"),
    ("house", "F(garden & F kitchen)"),
    ("studio", "F balcony"),
    ("cleanup", "F(yellow_room & F green_room)"),
]


@pytest.mark.parametrize(("name", "formula"), CASES)
def test_discrete_plan_within_five_percent_of_the_gcs_lower_bound(name: str, formula: str,
                                                                   assert_valid_plan) -> None:
    world = load_world(WORLDS / f"{name}.yaml")
    ours = plan(world, formula)
    full = plan(world, formula, method="gcs")
    assert_valid_plan(world, formula, ours)
    assert_valid_plan(world, formula, full)
    assert full.lower_bound is not None and full.lower_bound > 0
    assert full.cost >= full.lower_bound * (1 - 1e-6)
    assert ours.cost >= full.lower_bound * (1 - 1e-6)
    assert ours.cost <= 1.05 * full.lower_bound, (ours.cost, full.lower_bound)
    assert full.cost <= ours.cost + 1e-6          # the discrete sequence is one of GCS's candidates
    assert {"gcs", "total"} <= set(full.time_ms)


def test_gcs_infeasible_is_reported_like_discrete() -> None:
    world = load_world(WORLDS / "paper.yaml")
    result = plan(world, "F red_room & G !hall", method="gcs")
    assert not result.satisfiable and "'hall'" in result.reason


def test_without_pydrake_the_polyline_is_returned_with_a_warning(monkeypatch, assert_valid_plan) -> None:
    world = load_world(WORLDS / "paper.yaml")
    monkeypatch.setitem(sys.modules, "pydrake.solvers", None)
    for method in ("discrete", "gcs"):
        result = plan(world, "F green_room", method=method)
        assert_valid_plan(world, "F green_room", result)
        assert "polyline" in result.planner and result.lower_bound is None
        assert any("pydrake" in w for w in result.warnings)
