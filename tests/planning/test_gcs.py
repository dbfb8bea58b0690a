"""The full GCS solve: its plans are valid, its bound is below every plan, and ours are close to it."""

from __future__ import annotations

import random
import sys
from pathlib import Path

import numpy as np
import pytest

from clarinav.planning import plan
from clarinav.planning.bezier import bernstein, chord_weights, curve_length
from clarinav.world import grid_world, load_world

pytest.importorskip("pydrake.geometry.optimization")

WORLDS = Path(__file__).resolve().parents[2] / "worlds"


def _seeded_goal_formulas(path: Path) -> list[tuple[str, str]]:
    """Two goals per world (seeded by its file name): one visited alone, then both in order."""
    world = load_world(path)
    allowed = sorted(r for r in world.reachable() if r not in world.forbidden and r != world.start_region)
    a, b = random.Random(f"gap-{path.stem}").sample(allowed, 2)
    return [(path.stem, f"F {a}"), (path.stem, f"F({a} & F {b})")]


EVERY_WORLD = [case for path in sorted(WORLDS.glob("*.yaml")) for case in _seeded_goal_formulas(path)]
# Small worlds where the relaxation solves in about a second; measured gaps are listed in docs/planning.md.
CASES = [
    ("paper", "F(red_room & F green_room) & G !blue_room"),
    ("paper", "F hall & F green_room & F red_room"),
    ("house", "F(garden & F kitchen)"),
    ("studio", "F balcony"),
    ("cleanup", "F(yellow_room & F green_room)"),
]


@pytest.mark.parametrize(("name", "formula"), CASES + EVERY_WORLD)
def test_discrete_plan_within_five_percent_of_the_gcs_lower_bound(name: str, formula: str,
                                                                   assert_valid_plan) -> None:
    world = load_world(WORLDS / f"{name}.yaml")
    ours = plan(world, formula)
    full = plan(world, formula, method="gcs")
    assert_valid_plan(world, formula, ours)
    assert_valid_plan(world, formula, full)
    assert full.lower_bound is not None and full.lower_bound > 0
    assert full.lower_bound <= full.cost
    assert full.lower_bound <= ours.cost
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


def test_curve_length_matches_adaptive_quadrature_and_bounds_the_sampled_length() -> None:
    from scipy.integrate import quad

    rng = np.random.default_rng(7)
    for _ in range(50):
        control = rng.normal(size=(4, 2))
        steps = np.diff(control, axis=0)
        exact = quad(lambda t, steps=steps: float(np.linalg.norm(3 * bernstein(2, np.array([t]))[0] @ steps)),
                     0.0, 1.0, limit=200)[0]
        assert curve_length([control]) == pytest.approx(exact, rel=1e-3)
        assert curve_length([control]) >= np.linalg.norm(chord_weights() @ control, axis=1).sum()


@pytest.mark.parametrize(("rows", "columns", "formula"), [
    (2, 4, "F r0_c3"),                                  # a straight line: the plan meets the bound exactly
    (3, 3, "F(r2_c2 & F r1_c1)"),
    (2, 4, "F r1_c3 & F r0_c1 & G !r1_c0"),
    (3, 3, "!r0_c1 U r2_c1"),
])
def test_lower_bound_never_exceeds_either_plan_on_grids(rows: int, columns: int, formula: str) -> None:
    world = grid_world(rows, columns)
    ours = plan(world, formula)
    full = plan(world, formula, method="gcs")
    assert full.lower_bound is not None
    assert full.lower_bound <= full.cost and full.lower_bound <= ours.cost
    assert ours.cost <= 1.05 * full.lower_bound
