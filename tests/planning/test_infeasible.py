"""Impossible requests get `satisfiable: false` and a reason naming the culprit; bad input is an InputError."""

from __future__ import annotations

from pathlib import Path

import pytest

from clarinav.errors import InputError
from clarinav.ltl import LTLSyntaxError
from clarinav.planning import plan
from clarinav.world import grid_world, load_world

WORLDS = Path(__file__).resolve().parents[2] / "worlds"


@pytest.fixture(scope="module")
def hospital():
    return load_world(WORLDS / "hospital.yaml")


@pytest.fixture(scope="module")
def paper():
    return load_world(WORLDS / "paper.yaml")


def test_goal_behind_a_forbidden_region_names_both(hospital) -> None:
    result = plan(hospital, "F sterile_supply")
    assert not result.satisfiable and result.regions == () and result.waypoints == ()
    assert "sterile_supply" in result.reason and "operating_theatre" in result.reason
    assert result.to_json() == {"satisfiable": False, "reason": result.reason}


def test_formula_that_needs_a_forbidden_region(hospital) -> None:
    result = plan(hospital, "F(pharmacy & F operating_theatre)")
    assert not result.satisfiable
    assert "forbidden" in result.reason and "operating_theatre" in result.reason


@pytest.mark.parametrize("formula", ["F red_room & G !red_room", "F(red_room & green_room)", "false"])
def test_unsatisfiable_formula(paper, formula: str) -> None:
    result = plan(paper, formula)
    assert not result.satisfiable
    assert "unsatisfiable on any trace" in result.reason


def test_formula_forbids_the_only_way(paper) -> None:
    result = plan(paper, "F red_room & G !hall")
    assert not result.satisfiable
    assert "'hall'" in result.reason and "red_room" in result.reason


def test_formula_violated_in_the_start_region(paper) -> None:
    result = plan(paper, "G !start_area & F green_room")
    assert not result.satisfiable
    assert "start" in result.reason and "start_area" in result.reason


def test_until_blocked_before_the_goal(paper) -> None:
    result = plan(paper, "!hall U green_room")
    assert not result.satisfiable
    assert "'hall'" in result.reason


def test_a_forbidden_wall_cuts_the_grid() -> None:
    grid = grid_world(3, 3, forbidden=("r0_c1", "r1_c1", "r2_c1"))
    result = plan(grid, "F r1_c2")
    assert not result.satisfiable
    assert "r1_c2" in result.reason and "forbidden" in result.reason


def test_unknown_atom_lists_close_matches(hospital) -> None:
    with pytest.raises(InputError) as error:
        plan(hospital, "F pharmacyy & G !operating_room")
    message = str(error.value)
    assert "'operating_room'" in message or "'pharmacyy'" in message
    assert "pharmacy" in message or "operating_theatre" in message


def test_unknown_atom_found_by_region_name(hospital) -> None:
    with pytest.raises(InputError, match="operating_theatre"):
        plan(hospital, "F operating_room")


def test_bad_formula_and_bad_method(paper) -> None:
    with pytest.raises(LTLSyntaxError):
        plan(paper, "F(red_room &")
    with pytest.raises(InputError, match="method"):
        plan(paper, "F red_room", method="astar")
