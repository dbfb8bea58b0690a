"""A stand-in for nav_msgs/Path."""

from types import SimpleNamespace


class Path:
    def __init__(self) -> None:
        self.header = SimpleNamespace(frame_id="", stamp=None)
        self.poses = []
