"""A stand-in for rclpy (which has no usable wheel here): just enough for send_to_nav2.py."""

STATE = {"initialised": False}


def init() -> None:
    STATE["initialised"] = True


def shutdown() -> None:
    STATE["initialised"] = False
