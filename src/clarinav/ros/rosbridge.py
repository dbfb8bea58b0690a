"""Send an exported plan to a live robot over rosbridge (the `clarinav[ros]` extra: roslibpy).

The robot runs `rosbridge_server` (ws://HOST:9090); we send Nav2's FollowPath action (or FollowWaypoints /
NavigateThroughPoses) with the exported poses as the goal, print its feedback, and for an ongoing task
follow `cycle.yaml` lap after lap. roslibpy speaks the rosbridge protocol; this module only maps the files
to goals and the feedback to lines of progress.
"""

from __future__ import annotations

import json
import threading
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any
from urllib.parse import urlparse

import yaml

from clarinav.errors import InfeasibleError, InputError

ACTIONS = {
    "path": ("/follow_path", "nav2_msgs/action/FollowPath"),
    "waypoints": ("/follow_waypoints", "nav2_msgs/action/FollowWaypoints"),
    "through": ("/navigate_through_poses", "nav2_msgs/action/NavigateThroughPoses"),
}
SUCCEEDED = 4


@dataclass(frozen=True)
class SentTask:
    label: str
    status: int
    feedback: int


def goal_for(mode: str, directory: Path, file: str) -> dict[str, Any]:
    """The action goal for `mode` from an exported Path file (FollowPath takes the path; the others poses)."""
    data = yaml.safe_load((directory / file).read_text(encoding="utf-8"))
    if mode == "path":
        return {"path": data, "controller_id": "", "goal_checker_id": ""}
    if mode == "waypoints":
        return {"poses": data["poses"]}
    return {"poses": data["poses"], "behavior_tree": ""}


def _progress(feedback: dict[str, Any]) -> str:
    if "distance_to_goal" in feedback:
        return f"{float(feedback['distance_to_goal']):.2f} m to go"
    if "current_waypoint" in feedback:
        return f"at waypoint {int(feedback['current_waypoint']) + 1}"
    if "distance_remaining" in feedback:
        return f"{float(feedback['distance_remaining']):.2f} m to go"
    return json.dumps(feedback)[:80]


def send_over_rosbridge(directory: str | Path, url: str, *, mode: str = "path", laps: int | None = None,
                        timeout: float = 600.0, say: Callable[[str], None] = print) -> list[SentTask]:
    """Send the plan exported in `directory` to the robot at rosbridge `url` (ws://HOST:PORT)."""
    try:
        import roslibpy
    except ImportError:
        raise InputError("live sending needs roslibpy: pip install 'clarinav[ros]'") from None
    directory = Path(directory)
    if not (directory / "plan.json").exists():
        raise InputError(f"{directory} holds no exported plan (plan.json missing): run "
                         "'clarinav plan ... --export nav2 DIR' first")
    if mode not in ACTIONS:
        raise InputError(f"unknown mode '{mode}' (use one of: {', '.join(ACTIONS)})")
    parsed = urlparse(url)
    if parsed.scheme not in ("ws", "wss") or not parsed.hostname:
        raise InputError(f"--rosbridge must look like ws://HOST:9090, got '{url}'")
    summary = json.loads((directory / "plan.json").read_text(encoding="utf-8"))
    ros = roslibpy.Ros(host=parsed.hostname, port=parsed.port or 9090, is_secure=parsed.scheme == "wss")
    try:
        ros.run(timeout=10)
    except Exception as exc:  # roslibpy raises its own timeout error type
        raise InfeasibleError(f"cannot reach rosbridge at {url}: {exc}") from None
    sent: list[SentTask] = []
    try:
        say(f"connected to {url}; plan: {summary['ltl']}")
        tasks = [("plan", mode, "path.yaml" if mode == "path" else "waypoints.yaml")]
        for label, task_mode, file in tasks:
            sent.append(_one(roslibpy, ros, label, task_mode, directory, file, timeout, say))
        if summary.get("repeat"):
            lap = 0
            while (laps is None or lap < laps) and sent[-1].status == SUCCEEDED:
                lap += 1
                sent.append(_one(roslibpy, ros, f"lap {lap}", "path", directory, "cycle.yaml", timeout, say))
    finally:
        ros.terminate()
    failed = next((task for task in sent if task.status != SUCCEEDED), None)
    if failed is not None:
        raise InfeasibleError(f"Nav2 did not complete {failed.label}: goal status {failed.status}")
    return sent


def _one(roslibpy: Any, ros: Any, label: str, mode: str, directory: Path, file: str, timeout: float,
         say: Callable[[str], None]) -> SentTask:
    name, action_type = ACTIONS[mode]
    client = roslibpy.ActionClient(ros, name, action_type)
    done = threading.Event()
    outcome: dict[str, Any] = {"status": 0, "feedback": 0}

    def on_result(result: Any) -> None:
        status = result["status"]
        outcome["status"] = int(getattr(status, "value", status))
        done.set()

    def on_feedback(feedback: Any) -> None:
        outcome["feedback"] += 1
        say(f"{label}: {_progress(dict(feedback))}")

    def on_error(error: Any) -> None:
        status = error.get("status") if isinstance(error, dict) else None
        outcome["status"] = int(getattr(status, "value", status or 6))
        done.set()

    client.send_goal(roslibpy.Goal(goal_for(mode, directory, file)), on_result, on_feedback, on_error)
    say(f"{label}: sent {name} ({action_type})")
    if not done.wait(timeout):
        raise InfeasibleError(f"no result from {name} within {timeout:g} s")
    status = outcome["status"]
    say(f"{label}: " + ("SUCCEEDED" if status == SUCCEEDED else f"status {status}"))
    return SentTask(label=label, status=status, feedback=outcome["feedback"])
