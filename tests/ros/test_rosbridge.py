"""`clarinav robot send DIR --rosbridge ws://...` against a local fake rosbridge server."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

pytest.importorskip("roslibpy")
pytest.importorskip("autobahn")

from fake_rosbridge import FakeRosbridge  # noqa: E402


def _send(directory: Path, url: str, *args: str) -> subprocess.CompletedProcess:
    command = [sys.executable, "-m", "clarinav.cli.main", "robot", "send", str(directory), "--rosbridge", url,
               "--timeout", "20", *args]
    return subprocess.run(command, capture_output=True, text=True, timeout=90, env=os.environ.copy(), check=False)


def test_follow_path_goal_and_progress(exported) -> None:
    _, _, out = exported
    with FakeRosbridge() as bridge:
        done = _send(out.directory, bridge.url)
    assert done.returncode == 0, done.stderr
    assert len(bridge.goals) == 1
    goal = bridge.goals[0]
    assert goal["action"] == "/follow_path" and goal["action_type"] == "nav2_msgs/action/FollowPath"
    path = yaml.safe_load((out.directory / "path.yaml").read_text())
    assert goal["args"]["path"] == path
    assert "2.50 m to go" in done.stdout and "SUCCEEDED" in done.stdout


def test_waypoints_mode(exported) -> None:
    _, _, out = exported
    with FakeRosbridge() as bridge:
        done = _send(out.directory, bridge.url, "--mode", "waypoints")
    assert done.returncode == 0, done.stderr
    assert bridge.goals[0]["action"] == "/follow_waypoints"
    assert len(bridge.goals[0]["args"]["poses"]) == out.waypoints
    assert "at waypoint 2" in done.stdout


def test_a_failed_goal_exits_3(exported) -> None:
    _, _, out = exported
    with FakeRosbridge(status=6) as bridge:
        done = _send(out.directory, bridge.url)
    assert done.returncode == 3
    assert len(done.stderr.strip().splitlines()) == 1 and "did not complete" in done.stderr


def test_no_bridge_exits_3_and_bad_url_exits_2(exported) -> None:
    _, _, out = exported
    assert _send(out.directory, "http://robot:9090").returncode == 2
    with FakeRosbridge() as bridge:
        url = bridge.url
    done = _send(out.directory, url)
    assert done.returncode == 3 and "cannot reach rosbridge" in done.stderr
