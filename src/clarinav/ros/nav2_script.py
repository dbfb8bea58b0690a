#!/usr/bin/env python3
"""Send a clarinav plan to Nav2 (run on the robot, with ROS 2 and nav2_simple_commander installed).

    python3 send_to_nav2.py                  # followPath with path.yaml (keeps the planned geometry)
    python3 send_to_nav2.py --mode waypoints # followWaypoints through waypoints.yaml (doors and goal)
    python3 send_to_nav2.py --mode through   # goThroughPoses with waypoints.yaml (Nav2 plans between them)
    python3 send_to_nav2.py --laps 3         # an ongoing task's loop (cycle.yaml): 3 laps, default forever

Load keepout.yaml in Nav2's keepout filter (costmap_filter_info_server + a second map_server) so that
Nav2's own planner keeps out of the same places. Progress goes to stdout; exit 0 when Nav2 reports
success, 1 otherwise. Written by clarinav export; the files it reads sit next to it.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent


def read_poses(file: Path) -> tuple[str, list[dict]]:
    """(frame_id, poses) of a nav_msgs/Path written by clarinav (the layout `ros2 topic echo` prints)."""
    import yaml

    data = yaml.safe_load(file.read_text(encoding="utf-8"))
    return data["header"]["frame_id"], data["poses"]


def to_pose_stamped(entry: dict, frame_id: str, stamp):  # -> geometry_msgs.msg.PoseStamped
    from geometry_msgs.msg import PoseStamped

    pose = PoseStamped()
    pose.header.frame_id = frame_id
    pose.header.stamp = stamp
    position, orientation = entry["pose"]["position"], entry["pose"]["orientation"]
    pose.pose.position.x, pose.pose.position.y, pose.pose.position.z = (
        float(position["x"]), float(position["y"]), float(position["z"]))
    pose.pose.orientation.x, pose.pose.orientation.y = float(orientation["x"]), float(orientation["y"])
    pose.pose.orientation.z, pose.pose.orientation.w = float(orientation["z"]), float(orientation["w"])
    return pose


def run(navigator, mode: str, file: Path, label: str) -> bool:
    """Send one task and print its progress until Nav2 finishes it; True on success."""
    from nav2_simple_commander.robot_navigator import TaskResult

    frame_id, entries = read_poses(file)
    stamp = navigator.get_clock().now().to_msg()
    poses = [to_pose_stamped(entry, frame_id, stamp) for entry in entries]
    if mode == "path":
        from nav_msgs.msg import Path as PathMessage

        path = PathMessage()
        path.header.frame_id = frame_id
        path.header.stamp = stamp
        path.poses = poses
        navigator.followPath(path)
    elif mode == "waypoints":
        navigator.followWaypoints(poses)
    else:
        navigator.goThroughPoses(poses)
    print(f"{label}: sent {len(poses)} poses ({mode})", flush=True)
    last = 0.0
    while not navigator.isTaskComplete():
        feedback = navigator.getFeedback()
        now = time.monotonic()
        if feedback is not None and now - last >= 1.0:
            last = now
            if hasattr(feedback, "distance_to_goal"):
                print(f"{label}: {feedback.distance_to_goal:.2f} m to go", flush=True)
            elif hasattr(feedback, "current_waypoint"):
                print(f"{label}: at waypoint {feedback.current_waypoint + 1} of {len(poses)}", flush=True)
            elif hasattr(feedback, "distance_remaining"):
                print(f"{label}: {feedback.distance_remaining:.2f} m to go", flush=True)
        time.sleep(0.1)
    result = navigator.getResult()
    print(f"{label}: {getattr(result, 'name', result)}", flush=True)
    return result == TaskResult.SUCCEEDED


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description="Send the clarinav plan next to this script to Nav2.")
    parser.add_argument("--mode", choices=("path", "waypoints", "through"), default="path",
                        help="path: followPath (default); waypoints: followWaypoints; through: goThroughPoses")
    parser.add_argument("--laps", type=int, default=None,
                        help="laps of an ongoing task's loop (default: forever; 0 runs only the way there)")
    parser.add_argument("--no-wait", action="store_true", help="do not wait for Nav2 to become active")
    args = parser.parse_args(argv)
    summary = json.loads((HERE / "plan.json").read_text(encoding="utf-8"))

    import rclpy
    from nav2_simple_commander.robot_navigator import BasicNavigator

    rclpy.init()
    navigator = BasicNavigator()
    try:
        if not args.no_wait:
            navigator.waitUntilNav2Active()
        print(f"plan: {summary['ltl']} via {' -> '.join(summary['places'])}", flush=True)
        first = HERE / ("path.yaml" if args.mode == "path" else "waypoints.yaml")
        if not run(navigator, args.mode, first, "plan"):
            return 1
        if summary.get("repeat"):
            lap = 0
            while args.laps is None or lap < args.laps:
                lap += 1
                if not run(navigator, "path", HERE / "cycle.yaml", f"lap {lap}"):
                    return 1
        return 0
    finally:
        rclpy.shutdown()


if __name__ == "__main__":
    sys.exit(main())
