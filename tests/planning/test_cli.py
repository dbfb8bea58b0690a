"""`clarinav plan`: exit codes 0 / 2 / 3, the JSON object's exact shape, the human summary, the plot."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from clarinav.cli.main import main

WORLDS = Path(__file__).resolve().parents[2] / "worlds"
PAPER = str(WORLDS / "paper.yaml")
HOSPITAL = str(WORLDS / "hospital.yaml")
KEYS = {"satisfiable", "ltl", "regions", "waypoints", "cost", "lower_bound", "planner", "dfa_states", "time_ms",
        "cycle", "cycle_waypoints", "cycle_cost"}


def _run(capsys, *argv: str) -> tuple[int, str, str]:
    code = main(list(argv))
    captured = capsys.readouterr()
    return code, captured.out, captured.err


def test_json_plan(capsys) -> None:
    code, out, _ = _run(capsys, "plan", "--world", PAPER, "--ltl", "F(red_room & F green_room) & G !blue_room",
                        "--json")
    assert code == 0
    lines = out.strip().splitlines()
    assert len(lines) == 1
    data = json.loads(lines[0])
    assert set(data) == KEYS
    assert data["satisfiable"] is True
    assert data["regions"][0] == "start_area" and "red_room" in data["regions"]
    assert data["regions"][-1] == "green_room" and "blue_room" not in data["regions"]
    assert all(len(p) == 2 for p in data["waypoints"]) and data["waypoints"][0] == [2.0, 1.5]
    assert data["cost"] > 0 and data["lower_bound"] is None and data["dfa_states"] >= 2
    assert "total" in data["time_ms"]


def test_json_gcs_reports_a_lower_bound(capsys) -> None:
    code, out, _ = _run(capsys, "plan", "-w", PAPER, "--ltl", "F green_room", "--method", "gcs", "--json")
    data = json.loads(out)
    assert code == 0 and set(data) == KEYS
    assert data["lower_bound"] is not None and data["lower_bound"] <= data["cost"] + 1e-6
    assert "GCS" in data["planner"]


def test_human_summary_and_plot(capsys, tmp_path: Path) -> None:
    output = tmp_path / "plan.png"
    code, out, _ = _run(capsys, "plan", "-w", PAPER, "--ltl", "F blue_room", "--no-smooth", "--plot", str(output))
    assert code == 0
    assert "start_area -> hall -> blue_room" in out and "polyline" in out
    assert output.stat().st_size > 1000


def test_infeasible_exit_3(capsys) -> None:
    code, out, err = _run(capsys, "plan", "-w", HOSPITAL, "--ltl", "F sterile_supply", "--json")
    assert code == 3
    data = json.loads(out)
    assert set(data) == {"satisfiable", "reason"} and data["satisfiable"] is False
    assert "operating_theatre" in data["reason"]
    code, out, err = _run(capsys, "plan", "-w", PAPER, "--ltl", "F red_room & G !red_room")
    assert code == 3 and out == ""
    assert len(err.strip().splitlines()) == 1 and "unsatisfiable" in err
    code, out, err = _run(capsys, "plan", "-w", HOSPITAL, "--ltl", "F sterile_supply")
    assert code == 3 and out == ""
    assert len(err.strip().splitlines()) == 1 and "operating_theatre" in err


@pytest.mark.parametrize("argv", [
    ["--world", "missing.yaml", "--ltl", "F a"],
    ["--world", PAPER, "--ltl", "F(red_room"],
    ["--world", PAPER, "--ltl", "F kitchen"],
    ["--world", PAPER, "--ltl", "F red_room", "--plot", "out.jpg"],
])
def test_bad_input_exit_2(capsys, argv: list[str]) -> None:
    code, out, err = _run(capsys, "plan", *argv)
    assert code == 2 and out == ""
    assert len(err.strip().splitlines()) == 1 and err.startswith("clarinav: error:")
    assert "Traceback" not in err


OFFICE = str(WORLDS / "office.yaml")


def test_json_lasso_for_an_ongoing_task(capsys) -> None:
    code, out, _ = _run(capsys, "plan", "-w", OFFICE, "--ltl", "G F kitchen & G F lab", "--json")
    data = json.loads(out)
    assert code == 0 and set(data) == KEYS
    assert {"kitchen", "lab"} <= set(data["cycle"]) and data["cycle"][-1] == data["regions"][-1]
    assert data["cycle_waypoints"][0] == data["cycle_waypoints"][-1] == data["waypoints"][-1]
    assert data["cycle_cost"] > 0


def test_json_task_that_ends_has_an_empty_cycle(capsys) -> None:
    code, out, _ = _run(capsys, "plan", "-w", OFFICE, "--ltl", "F kitchen", "--json")
    data = json.loads(out)
    assert code == 0 and data["cycle"] == [] and data["cycle_waypoints"] == [] and data["cycle_cost"] == 0
    assert data["regions"][-1] == "kitchen"


def test_human_summary_of_a_lasso_and_its_plot(capsys, tmp_path: Path) -> None:
    output = tmp_path / "loop.svg"
    code, out, _ = _run(capsys, "plan", "-w", OFFICE, "--ltl", "G F kitchen & G F lab", "--plot", str(output))
    assert code == 0 and "then forever:" in out and "per lap" in out
    assert "repeated forever" in output.read_text()


def test_infeasible_ongoing_task_exit_3(capsys) -> None:
    code, out, err = _run(capsys, "plan", "-w", HOSPITAL, "--ltl", "G F sterile_supply & G F lobby")
    assert code == 3 and out == ""
    assert len(err.strip().splitlines()) == 1 and "operating_theatre" in err


def test_start_flags(capsys) -> None:
    code, out, _ = _run(capsys, "plan", "-w", OFFICE, "--ltl", "F kitchen", "--start", "lab", "--json")
    data = json.loads(out)
    assert code == 0 and data["regions"][0] == "lab" and data["regions"][-1] == "kitchen"
    code, out, _ = _run(capsys, "plan", "-w", OFFICE, "--ltl", "F kitchen", "--start-point", "34,4", "--json")
    assert code == 0 and json.loads(out)["waypoints"][0] == [34.0, 4.0]
    code, out, err = _run(capsys, "plan", "-w", OFFICE, "--ltl", "F kitchen", "--start", "server_room")
    assert code == 2 and len(err.strip().splitlines()) == 1 and "forbidden" in err


def test_the_json_reads_back_into_a_plan() -> None:
    from clarinav.planning import Plan, plan
    from clarinav.world import load_world

    world = load_world(OFFICE)
    result = plan(world, "G F kitchen & G F lab")
    again = Plan.from_json(result.to_json())
    assert again.to_json() == result.to_json() and again.ongoing
    infeasible = plan(world, "F server_room")
    assert Plan.from_json(infeasible.to_json()).to_json() == infeasible.to_json()
