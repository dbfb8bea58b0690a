"""`clarinav plan --json` on new maps: every plan is checked independently of the planner."""

from __future__ import annotations

import itertools

import pytest
from shapely.geometry import Point

from clarinav.ltl import evaluate, parse
from clarinav.world import load_world

from .conftest import cli, world

TOLERANCE = 1e-4

FEASIBLE = [
    ("warehouse", "F(loading_dock_a & F loading_dock_b) & G !aisle_2"),
    ("warehouse", "F aisle_1 & F aisle_2 & F aisle_3"),
    ("warehouse", "F(packing_station & F(manager_office & F charging_bay))"),
    ("warehouse", "G(!loading_dock_a & !loading_dock_b) & F break_room"),
    ("warehouse", "F(aisle_3 & X main_aisle)"),
    ("university", "F(chemistry_lab & F physics_lab) & G !corridor | F cafeteria"),
    ("university", "!cafeteria U kim_office & F cafeteria"),
    ("university", "F lecture_hall_1 & F lecture_hall_2 & G !seminar_room"),
    ("university", "F (restroom_west | restroom_east)"),
    ("university", "F(physics_lab & F(chemistry_lab & F elevator_lobby))"),
    ("university", "G(corridor | elevator_lobby | supply_closet) & F supply_closet"),
    ("apartment", "F bathroom"),
    ("apartment", "F(kitchen & F(bedroom & F living_room))"),
    ("apartment", "!hallway U living_room"),
    ("apartment", "F study & G !kitchen & F bathroom"),
    ("apartment", "F(bedroom & F entryway)"),
]

INFEASIBLE = [
    ("warehouse", "F blast_freezer", ["blast_freezer"]),
    ("warehouse", "F cold_store", ["cold_store"]),
    ("warehouse", "!main_aisle U aisle_3", []),
    ("warehouse", "F aisle_1 & G !aisle_1", []),
    ("university", "F roof_access", ["roof_access"]),
    ("university", "F cafeteria & G !corridor", []),
    ("apartment", "F bathroom & G !study", []),
    ("apartment", "!study U bathroom", []),
    ("apartment", "F balcony", ["balcony"]),
    ("apartment", "G !entryway & F kitchen", ["entryway"]),
]


def advance(positions: set[int], point: Point, polygons: list) -> set[int]:
    """Indices of claimed regions the path can be in at `point`, moving only forward through the claimed
    order (a point on a door belongs to both sides, so one point may move several steps)."""
    reached = set()
    for position in positions:
        if polygons[position].contains(point):
            reached.add(position)
        following = position + 1
        while following < len(polygons) and polygons[following].contains(point):
            reached.add(following)
            following += 1
    return reached


def check_plan(world_name: str, formula: str, plan: dict) -> None:
    """The acceptance criteria of the planner, checked from the outside."""
    loaded = load_world(world(world_name))
    regions = plan["regions"]
    assert plan["satisfiable"] is True
    assert regions[0] == loaded.start_region
    assert evaluate(parse(formula), regions), f"plan {regions} violates {formula}"
    assert evaluate(parse(plan["ltl"]), regions)
    for a, b in itertools.pairwise(regions):
        assert a != b, f"{a} repeated back to back in {regions}"
        assert loaded.connected(a, b), f"{a} -> {b} is not a connection"
    assert not set(regions) & loaded.forbidden
    waypoints = plan["waypoints"]
    assert len(waypoints) >= 1
    assert tuple(waypoints[0]) == pytest.approx(loaded.start_point)
    polygons = [loaded.region(r).polygon.buffer(TOLERANCE) for r in regions]
    positions = {0}
    for x, y in waypoints:
        point = Point(x, y)
        for forbidden in loaded.forbidden:
            assert not loaded.region(forbidden).polygon.buffer(-TOLERANCE).contains(point)
        positions = advance(positions, point, polygons)
        assert positions, f"waypoint {(x, y)} is outside the regions the plan claims, in their order"
    assert len(regions) - 1 in positions, "the path never reaches the last claimed region"
    assert polygons[-1].contains(Point(*waypoints[-1]))
    assert plan["cost"] >= 0
    assert isinstance(plan["dfa_states"], int)


@pytest.mark.parametrize(("world_name", "formula"), FEASIBLE)
def test_plan_satisfies_formula_and_map(world_name, formula):
    run = cli("plan", "--world", world(world_name), "--ltl", formula, "--json")
    assert run.code == 0, run.err
    check_plan(world_name, formula, run.json())


@pytest.mark.parametrize(("world_name", "formula"), FEASIBLE[:4])
def test_polyline_plan_satisfies_formula_and_map(world_name, formula):
    run = cli("plan", "--world", world(world_name), "--ltl", formula, "--json", "--no-smooth")
    assert run.code == 0, run.err
    check_plan(world_name, formula, run.json())


@pytest.mark.parametrize(("world_name", "formula"), [FEASIBLE[0], FEASIBLE[13]])
def test_gcs_plan_reports_a_lower_bound_not_above_its_cost(world_name, formula):
    pytest.importorskip("pydrake")
    run = cli("plan", "--world", world(world_name), "--ltl", formula, "--json", "--method", "gcs")
    assert run.code == 0, run.err
    plan = run.json()
    check_plan(world_name, formula, plan)
    assert plan["lower_bound"] is not None
    assert plan["lower_bound"] <= plan["cost"] * (1 + 1e-6)


@pytest.mark.parametrize(("world_name", "formula", "named"), INFEASIBLE)
def test_infeasible_is_exit_3_with_a_reason(world_name, formula, named):
    run = cli("plan", "--world", world(world_name), "--ltl", formula, "--json")
    assert run.code == 3, run.out
    answer = run.json()
    assert answer["satisfiable"] is False
    assert isinstance(answer["reason"], str) and len(answer["reason"]) > 10
    for word in named:
        assert word in answer["reason"]


@pytest.mark.parametrize(("formula", "words"), [
    ("F freezer", ["freezer"]),
    ("F (aisle_1 & ", []),
    ("F aisle_1)", ["column"]),
    ("F aisle_1 && G", []),
    ("F Aisle-1", []),
    ("", []),
])
def test_bad_formula_is_exit_2_one_line(formula, words):
    run = cli("plan", "--world", world("warehouse"), "--ltl", formula, "--json")
    assert run.code == 2
    errors = run.error_lines()
    assert len(errors) == 1, run.err
    for word in words:
        assert word in errors[0]
    assert run.out.strip() == "" or '"satisfiable"' not in run.out


def test_unknown_atom_names_the_atom_and_is_not_reported_as_infeasible():
    run = cli("plan", "--world", world("university"), "--ltl", "F gym & F cafeteria", "--json")
    assert run.code == 2
    assert "gym" in run.err


def test_plan_plot_is_written(tmp_path):
    out = tmp_path / "plan.png"
    run = cli("plan", "--world", world("apartment"), "--ltl", "F bathroom", "--plot", str(out))
    assert run.code == 0, run.err
    assert out.read_bytes().startswith(b"\x89PNG")


def test_already_satisfied_formula_is_a_plan_that_stays_put():
    run = cli("plan", "--world", world("apartment"), "--ltl", "F entryway", "--json")
    assert run.code == 0, run.err
    plan = run.json()
    assert plan["regions"] == ["entryway"]
    check_plan("apartment", "F entryway", plan)


def test_plan_is_shortest_in_the_obvious_case():
    """The bathroom lies behind the study: the only sensible route is entryway, hallway, study, bathroom."""
    run = cli("plan", "--world", world("apartment"), "--ltl", "F bathroom", "--json")
    assert run.json()["regions"] == ["entryway", "hallway", "study", "bathroom"]


def test_detour_around_forbidden_region():
    """From aisle 3 the cold store is adjacent, but the robot must use the main aisle to reach the office."""
    formula = "F(aisle_3 & F manager_office)"
    run = cli("plan", "--world", world("warehouse"), "--ltl", formula, "--json")
    plan = run.json()
    check_plan("warehouse", formula, plan)
    assert plan["regions"] == ["charging_bay", "main_aisle", "aisle_3", "main_aisle", "manager_office"]
