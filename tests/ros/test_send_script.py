"""send_to_nav2.py, run against stand-ins for rclpy and nav2_simple_commander: what it sends and prints."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

STUBS = Path(__file__).with_name("stubs")


def _run(directory: Path, tmp_path: Path, *args: str, result: str = "SUCCEEDED") -> tuple[int, str, list[dict]]:
    log = tmp_path / "nav2.log"
    log.unlink(missing_ok=True)
    env = {**os.environ, "PYTHONPATH": str(STUBS), "NAV2_STUB_LOG": str(log), "NAV2_STUB_RESULT": result}
    done = subprocess.run([sys.executable, str(directory / "send_to_nav2.py"), *args], env=env,
                          capture_output=True, text=True, timeout=60, check=False)
    sent = [json.loads(line) for line in log.read_text().splitlines()] if log.exists() else []
    return done.returncode, done.stdout + done.stderr, sent


def test_follow_path_sends_every_pose_and_reports_progress(exported, tmp_path: Path) -> None:
    _, _, out = exported
    code, output, sent = _run(out.directory, tmp_path)
    assert code == 0, output
    assert len(sent) == 1 and sent[0]["kind"] == "followPath" and sent[0]["active"]
    path = yaml.safe_load((out.directory / "path.yaml").read_text())
    assert sent[0]["frame_id"] == "map" and len(sent[0]["poses"]) == len(path["poses"])
    first = path["poses"][0]["pose"]
    assert sent[0]["poses"][0] == [first["position"]["x"], first["position"]["y"], first["orientation"]["z"],
                                   first["orientation"]["w"]]
    assert "m to go" in output and "SUCCEEDED" in output


@pytest.mark.parametrize(("mode", "kind", "progress"), [("waypoints", "followWaypoints", "at waypoint"),
                                                        ("through", "goThroughPoses", "m to go")])
def test_waypoint_modes(exported, tmp_path: Path, mode: str, kind: str, progress: str) -> None:
    _, _, out = exported
    code, output, sent = _run(out.directory, tmp_path, "--mode", mode)
    assert code == 0 and sent[0]["kind"] == kind and progress in output
    assert len(sent[0]["poses"]) == out.waypoints


def test_a_failed_task_exits_1(exported, tmp_path: Path) -> None:
    _, _, out = exported
    code, output, _ = _run(out.directory, tmp_path, result="FAILED")
    assert code == 1 and "FAILED" in output


def test_a_loop_runs_its_laps(exported, tmp_path: Path) -> None:
    from loops import LoopPlan

    from clarinav.ros import export_nav2

    world, result, _ = exported
    lap = tuple(result.waypoints[-3:]) + (result.waypoints[-3],)
    looped = LoopPlan(**{**result.__dict__, "cycle": result.regions[-2:], "cycle_waypoints": lap})
    out = export_nav2(world, looped, tmp_path / "loop")
    code, output, sent = _run(out.directory, tmp_path, "--laps", "2")
    assert code == 0, output
    assert [s["kind"] for s in sent] == ["followPath"] * 3 and "lap 2" in output
