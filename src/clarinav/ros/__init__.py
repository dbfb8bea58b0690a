"""ROS 2 / Nav2 interop: a plan as Nav2 messages and files (path, waypoints, keepout mask, a sender script),
and live sending over rosbridge. Messages are built with the pure-Python `rosbags` type stores, so they
have exactly ROS 2's field layout without a ROS installation."""

from clarinav.ros.export import ExportedPlan, export_nav2, nav2_zip

__all__ = ["ExportedPlan", "export_nav2", "nav2_zip"]
