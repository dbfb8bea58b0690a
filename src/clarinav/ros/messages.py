"""ROS 2 messages for a plan, built with `rosbags`' ROS 2 type store, and their YAML form.

The YAML is the layout `ros2 topic echo` prints (field names and order from the message definitions);
`to_plain` turns any rosbags message into that nested mapping and `from_plain` back, so what is written is
exactly what a ROS 2 node would send.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Sequence
from typing import Any

import numpy as np
from rosbags.typesys import Stores, get_typestore

TYPESTORE = get_typestore(Stores.ROS2_HUMBLE)
FRAME = "map"
PATH = "nav_msgs/msg/Path"
POSE_STAMPED = "geometry_msgs/msg/PoseStamped"
OCCUPANCY_GRID = "nav_msgs/msg/OccupancyGrid"


def _type(name: str) -> Any:
    return TYPESTORE.types[name]


def header(frame_id: str = FRAME, sec: int = 0, nanosec: int = 0) -> Any:
    return _type("std_msgs/msg/Header")(stamp=_type("builtin_interfaces/msg/Time")(sec=sec, nanosec=nanosec),
                                        frame_id=frame_id)


def yaw_quaternion(yaw: float) -> Any:
    """The unit quaternion of a rotation by `yaw` about z."""
    return _type("geometry_msgs/msg/Quaternion")(x=0.0, y=0.0, z=math.sin(yaw / 2.0), w=math.cos(yaw / 2.0))


def headings(points: np.ndarray) -> np.ndarray:
    """Yaw at each point, facing the next distinct point (the last faces as the one before it)."""
    count = len(points)
    yaw = np.zeros(count)
    last = 0.0
    for i in range(count - 1, -1, -1):
        ahead = next((points[j] for j in range(i + 1, count) if np.linalg.norm(points[j] - points[i]) > 1e-6),
                     None)
        if ahead is None:
            behind = next((points[j] for j in range(i - 1, -1, -1)
                           if np.linalg.norm(points[i] - points[j]) > 1e-6), None)
            if behind is not None:
                last = math.atan2(points[i][1] - behind[1], points[i][0] - behind[0])
            yaw[i] = last
        else:
            yaw[i] = math.atan2(ahead[1] - points[i][1], ahead[0] - points[i][0])
    return yaw


def pose_stamped(x: float, y: float, yaw: float, frame_id: str = FRAME) -> Any:
    point = _type("geometry_msgs/msg/Point")(x=float(x), y=float(y), z=0.0)
    pose = _type("geometry_msgs/msg/Pose")(position=point, orientation=yaw_quaternion(float(yaw)))
    return _type(POSE_STAMPED)(header=header(frame_id), pose=pose)


def path_message(points: Sequence[Sequence[float]], frame_id: str = FRAME) -> Any:
    """A nav_msgs/Path through `points` (repeats dropped), each pose facing along the path."""
    kept: list[np.ndarray] = []
    for point in points:
        p = np.asarray(point, dtype=float)[:2]
        if not kept or np.linalg.norm(p - kept[-1]) > 1e-6:
            kept.append(p)
    array = np.array(kept).reshape(-1, 2)
    yaw = headings(array)
    return _type(PATH)(header=header(frame_id),
                       poses=[pose_stamped(x, y, a, frame_id) for (x, y), a in zip(array, yaw, strict=True)])


def occupancy_grid(cells: np.ndarray, resolution: float, origin: tuple[float, float],
                   frame_id: str = FRAME) -> Any:
    """A nav_msgs/OccupancyGrid of `cells` (int8, row 0 at the top as in map images; ROS rows go up)."""
    height, width = cells.shape
    origin_pose = _type("geometry_msgs/msg/Pose")(
        position=_type("geometry_msgs/msg/Point")(x=float(origin[0]), y=float(origin[1]), z=0.0),
        orientation=yaw_quaternion(0.0))
    info = _type("nav_msgs/msg/MapMetaData")(map_load_time=_type("builtin_interfaces/msg/Time")(sec=0, nanosec=0),
                                             resolution=float(resolution), width=width, height=height,
                                             origin=origin_pose)
    data = np.ascontiguousarray(cells[::-1].reshape(-1), dtype=np.int8)
    return _type(OCCUPANCY_GRID)(header=header(frame_id), info=info, data=data)


def to_plain(message: Any) -> Any:
    """A rosbags message as nested plain data in field order (what `ros2 topic echo` prints)."""
    if dataclasses.is_dataclass(message):
        return {f.name: to_plain(getattr(message, f.name)) for f in dataclasses.fields(message)
                if f.name != "__msgtype__"}
    if isinstance(message, np.ndarray):
        return message.tolist()
    if isinstance(message, (list, tuple)):
        return [to_plain(item) for item in message]
    if isinstance(message, np.generic):
        return message.item()
    return message


def from_plain(data: Any, typename: str) -> Any:
    """Rebuild a rosbags message of `typename` from `to_plain`'s form (checks every field is there)."""
    cls = _type(typename)
    values = {}
    for name, (kind, spec) in TYPESTORE.fielddefs[typename][1]:
        raw = data[name]
        values[name] = _field(raw, kind, spec)
    return cls(**values)


def _field(raw: Any, kind: int, spec: Any) -> Any:
    from rosbags.interfaces import Nodetype

    if kind == Nodetype.BASE:
        return raw
    if kind == Nodetype.NAME:
        return from_plain(raw, spec)
    inner, _ = spec
    inner_kind, inner_spec = inner
    if inner_kind == Nodetype.BASE and inner_spec[0] != "string":
        return np.array(raw, dtype=_NUMPY[inner_spec[0]])
    return [_field(item, inner_kind, inner_spec) for item in raw]


_NUMPY = {"int8": np.int8, "uint8": np.uint8, "int16": np.int16, "uint16": np.uint16, "int32": np.int32,
          "uint32": np.uint32, "int64": np.int64, "uint64": np.uint64, "float32": np.float32,
          "float64": np.float64, "bool": np.bool_, "byte": np.uint8, "char": np.uint8, "octet": np.uint8}


def serialise(message: Any) -> bytes:
    """CDR bytes, as a ROS 2 middleware would put them on the wire."""
    return bytes(TYPESTORE.serialize_cdr(message, message.__msgtype__))


def deserialise(data: bytes, typename: str) -> Any:
    return TYPESTORE.deserialize_cdr(data, typename)
