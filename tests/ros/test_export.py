"""The Nav2 export: messages valid for ROS 2 (built, serialised and read back with rosbags' type store),
poses facing along the path, and a keepout mask on the map's grid that marks the places kept out of."""

from __future__ import annotations

import io
import json
import math
import zipfile

import numpy as np
import yaml
from rosbags.highlevel import AnyReader

from loops import LoopPlan
from clarinav.ros import export_nav2, nav2_zip
from clarinav.ros import messages
from clarinav.world.occupancy import OCCUPIED, load_map


def _read(directory, name):
    return yaml.safe_load((directory / name).read_text())


def test_path_is_a_ros2_path_message(exported) -> None:
    _, result, out = exported
    data = _read(out.directory, "path.yaml")
    assert data["header"] == {"stamp": {"sec": 0, "nanosec": 0}, "frame_id": "map"}
    message = messages.from_plain(data, messages.PATH)
    again = messages.deserialise(messages.serialise(message), messages.PATH)
    assert messages.to_plain(again) == data
    points = np.array([[p["pose"]["position"]["x"], p["pose"]["position"]["y"]] for p in data["poses"]])
    assert np.allclose(points[0], result.waypoints[0]) and np.allclose(points[-1], result.waypoints[-1])
    for i, pose in enumerate(data["poses"]):
        q = pose["pose"]["orientation"]
        assert math.isclose(q["x"] ** 2 + q["y"] ** 2 + q["z"] ** 2 + q["w"] ** 2, 1.0, rel_tol=1e-9)
        assert q["x"] == q["y"] == 0.0 and pose["header"]["frame_id"] == "map"
        if i + 1 < len(points):
            heading = math.atan2(*(points[i + 1] - points[i])[::-1])
            yaw = 2 * math.atan2(q["z"], q["w"])
            assert abs(math.remainder(yaw - heading, 2 * math.pi)) < 1e-6


def test_waypoints_are_at_doors_and_the_goal(exported) -> None:
    world, result, out = exported
    data = _read(out.directory, "waypoints.yaml")
    messages.from_plain(data, messages.PATH)
    poses = [(p["pose"]["position"]["x"], p["pose"]["position"]["y"]) for p in data["poses"]]
    assert poses[0] == result.waypoints[0] and poses[-1] == result.waypoints[-1]
    doors = {world.door(a, b).midpoint for a, b in zip(result.regions, result.regions[1:], strict=False)
             if world.place_of(a) != world.place_of(b)}
    assert doors <= set(poses)
    bedroom = world.place("bedroom")
    assert any(bedroom.contains(p) and min(abs(p[1] - d[1]) for d in doors) > 0.25 for p in poses)


def test_keepout_mask_is_on_the_map_grid_and_marks_kept_out_places(house, exported) -> None:
    map_path, world = house
    _, result, out = exported
    assert set(out.kept_out) == {"bathroom", "storeroom"}       # formula's G !bathroom, the labels' forbidden
    grid, mask = load_map(map_path), load_map(out.directory / "keepout.yaml")
    assert mask.data.shape == grid.data.shape and mask.resolution == grid.resolution
    assert mask.origin == grid.origin
    for place in ("bathroom", "storeroom"):
        for part in world.place(place).parts:
            x0, y0, x1, y1 = part.polygon.bounds
            for x, y in ((x0 + 0.03, y0 + 0.03), ((x0 + x1) / 2, (y0 + y1) / 2), (x1 - 0.03, y1 - 0.03)):
                assert mask.data[mask.cell_of(x, y)] == OCCUPIED
    for x, y in result.waypoints:
        assert mask.data[mask.cell_of(x, y)] != OCCUPIED
    kitchen = world.place("kitchen").center
    assert mask.data[mask.cell_of(*kitchen)] != OCCUPIED


def test_mcap_holds_the_messages(exported) -> None:
    _, _, out = exported
    with AnyReader([out.directory / "plan.mcap"]) as reader:
        topics = {c.topic: reader.deserialize(raw, c.msgtype) for c, _, raw in reader.messages()}
    assert set(topics) == {"/plan", "/plan_waypoints", "/keepout_mask"}
    assert len(topics["/plan"].poses) == out.poses
    grid = topics["/keepout_mask"]
    mask = load_map(out.directory / "keepout.yaml")
    assert (grid.info.width, grid.info.height) == (mask.width, mask.height)
    assert np.array_equal(np.asarray(grid.data).reshape(mask.height, mask.width)[::-1], mask.data)


def test_summary_and_zip(exported) -> None:
    world, result, out = exported
    summary = json.loads((out.directory / "plan.json").read_text())
    assert summary["places"][0] == world.place_of(world.start_region) and summary["repeat"] is False
    archive = zipfile.ZipFile(io.BytesIO(nav2_zip(world, result)))
    assert {"nav2/path.yaml", "nav2/keepout.pgm", "nav2/send_to_nav2.py"} <= set(archive.namelist())


def test_an_ongoing_task_exports_its_cycle_with_a_repeat_flag(exported, tmp_path) -> None:
    world, result, _ = exported
    lap = tuple(result.waypoints[-3:]) + (result.waypoints[-3],)
    looped = LoopPlan(**{**result.__dict__, "cycle": result.regions[-2:], "cycle_waypoints": lap})
    out = export_nav2(world, looped, tmp_path / "loop")
    assert out.repeat and "cycle.yaml" in out.files
    assert json.loads((tmp_path / "loop" / "plan.json").read_text())["repeat"] is True
    assert len(_read(tmp_path / "loop", "cycle.yaml")["poses"]) >= 2


def test_an_ongoing_task_masks_its_always_avoided_places(exported, tmp_path) -> None:
    world, result, _ = exported
    lap = tuple(result.waypoints[-3:]) + (result.waypoints[-3],)
    looped = LoopPlan(**{**result.__dict__, "ltl": "G F kitchen & G F bedroom & G !(bathroom | study)",
                         "cycle": result.regions[-2:], "cycle_waypoints": lap})
    out = export_nav2(world, looped, tmp_path / "patrol")
    assert set(out.kept_out) == {"bathroom", "study", "storeroom"}
