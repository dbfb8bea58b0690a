"""Stand-ins for geometry_msgs messages: plain attribute holders with ROS 2's field names."""

from types import SimpleNamespace


class PoseStamped:
    def __init__(self) -> None:
        self.header = SimpleNamespace(frame_id="", stamp=None)
        self.pose = SimpleNamespace(position=SimpleNamespace(x=0.0, y=0.0, z=0.0),
                                    orientation=SimpleNamespace(x=0.0, y=0.0, z=0.0, w=1.0))
