"""A stand-in BasicNavigator: records every task it is sent (to $NAV2_STUB_LOG as JSON lines) and finishes
each after a few feedback messages; the result is $NAV2_STUB_RESULT (default SUCCEEDED)."""

import enum
import json
import os
from types import SimpleNamespace


class TaskResult(enum.Enum):
    UNKNOWN = 0
    SUCCEEDED = 1
    CANCELED = 2
    FAILED = 3


class _Clock:
    def now(self):
        return SimpleNamespace(to_msg=lambda: {"sec": 1, "nanosec": 0})


class BasicNavigator:
    def __init__(self) -> None:
        self.active = False
        self.steps = 0
        self.kind = None
        self.count = 0

    def get_clock(self):
        return _Clock()

    def waitUntilNav2Active(self, navigator="bt_navigator", localizer="amcl"):
        self.active = True

    def _record(self, kind, poses, frame_id):
        self.kind, self.count, self.steps = kind, len(poses), 3
        entry = {"kind": kind, "frame_id": frame_id, "active": self.active,
                 "poses": [[p.pose.position.x, p.pose.position.y, p.pose.orientation.z, p.pose.orientation.w]
                           for p in poses]}
        with open(os.environ["NAV2_STUB_LOG"], "a", encoding="utf-8") as log:
            log.write(json.dumps(entry) + "\n")

    def followPath(self, path, controller_id="", goal_checker_id=""):
        self._record("followPath", path.poses, path.header.frame_id)

    def followWaypoints(self, poses):
        self._record("followWaypoints", poses, poses[0].header.frame_id)

    def goThroughPoses(self, poses, behavior_tree=""):
        self._record("goThroughPoses", poses, poses[0].header.frame_id)

    def isTaskComplete(self):
        self.steps -= 1
        return self.steps < 0

    def getFeedback(self):
        if self.kind == "followPath":
            return SimpleNamespace(distance_to_goal=float(self.steps), speed=0.5)
        if self.kind == "followWaypoints":
            return SimpleNamespace(current_waypoint=max(self.count - 1 - self.steps, 0))
        return SimpleNamespace(distance_remaining=float(self.steps), number_of_poses_remaining=self.steps)

    def getResult(self):
        return TaskResult[os.environ.get("NAV2_STUB_RESULT", "SUCCEEDED")]
