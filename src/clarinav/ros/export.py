"""`export_nav2`: a plan as files a Nav2 robot uses directly.

- `path.yaml`: the plan as a nav_msgs/Path (map frame, poses facing along the path) for `followPath`;
- `waypoints.yaml`: the same layout with a pose at each door between places and at the end, for
  `followWaypoints` / `goThroughPoses`;
- `cycle.yaml` (ongoing tasks): one lap of the loop, which `send_to_nav2.py` repeats;
- `keepout.yaml` + `keepout.pgm`: a keepout filter mask on the map's own grid;
- `send_to_nav2.py`: sends the path with nav2_simple_commander's BasicNavigator and reports progress;
- `plan.json`: what was planned (formula, places, flags), read by the script and by `clarinav robot send`;
- `plan.mcap` (optional): the path, waypoints and mask as a rosbag2 for RViz / Foxglove.

`nav2_zip` gives the same files as the bytes of a zip archive, for the HTTP API.
"""

from __future__ import annotations

import io
import json
import shutil
import tempfile
import zipfile
from dataclasses import dataclass
from itertools import pairwise
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np
import yaml

from clarinav.errors import InputError
from clarinav.planning.result import Plan
from clarinav.ros import messages
from clarinav.ros.keepout import grid_geometry, keepout_cells, kept_out_places
from clarinav.world import World
from clarinav.world.occupancy import OCCUPIED, save_map

if TYPE_CHECKING:
    from clarinav.ltl import Formula

SCRIPT = Path(__file__).with_name("nav2_script.py")
FILES = ("path.yaml", "waypoints.yaml", "keepout.yaml", "keepout.pgm", "send_to_nav2.py", "plan.json")


@dataclass(frozen=True)
class ExportedPlan:
    """Where the export went and what it holds."""

    directory: Path
    files: tuple[str, ...]
    poses: int
    waypoints: int
    kept_out: tuple[str, ...]
    repeat: bool


def export_nav2(world: World, plan: Plan, directory: str | Path, *, formula: Formula | None = None,
                mcap: bool = False) -> ExportedPlan:
    """Write the Nav2 files of a satisfiable `plan` on `world` into `directory` (created if missing).
    `formula` is what was planned; without it (a plan read back from storage) it is read from `plan.ltl`."""
    if not plan.satisfiable:
        raise InputError(f"there is no plan to export: {plan.reason}")
    directory = Path(directory)
    directory.mkdir(parents=True, exist_ok=True)
    path = messages.path_message(plan.waypoints)
    waypoints = messages.path_message(door_and_goal_points(world, plan))
    files = ["path.yaml", "waypoints.yaml"]
    _write_message(directory / "path.yaml", path, "the plan for Nav2's followPath (nav_msgs/Path, map frame)")
    _write_message(directory / "waypoints.yaml", waypoints,
                   "a pose at each door between places and at the end, for followWaypoints / goThroughPoses")
    cycle_points = tuple(getattr(plan, "cycle_waypoints", ()) or ())
    cycle = messages.path_message(cycle_points) if cycle_points else None
    if cycle is not None:
        _write_message(directory / "cycle.yaml", cycle, "one lap of the ongoing task's loop, repeated forever")
        files.append("cycle.yaml")
    kept = kept_out_places(world, plan.ltl if formula is None else formula, ongoing=cycle is not None)
    cells = keepout_cells(world, kept)
    resolution, origin, _, _ = grid_geometry(world)
    save_map(cells == OCCUPIED, directory / "keepout.yaml", resolution, origin, image_name="keepout.pgm")
    shutil.copyfile(SCRIPT, directory / "send_to_nav2.py")
    (directory / "send_to_nav2.py").chmod(0o755)
    summary = {
        "world": world.name,
        "ltl": plan.ltl,
        "frame_id": messages.FRAME,
        "places": _place_sequence(world, plan.regions),
        "cycle_places": _place_sequence(world, tuple(getattr(plan, "cycle", ()) or ())),
        "repeat": cycle is not None,
        "kept_out": sorted(kept),
        "cost_m": round(float(plan.cost or 0.0), 3),
        "poses": len(path.poses),
        "waypoints": len(waypoints.poses),
    }
    (directory / "plan.json").write_text(json.dumps(summary, indent=2) + "\n", encoding="utf-8")
    files += ["keepout.yaml", "keepout.pgm", "send_to_nav2.py", "plan.json"]
    if mcap:
        _write_mcap(directory / "plan.mcap", path, waypoints, cycle, cells, resolution, origin)
        files.append("plan.mcap")
    return ExportedPlan(directory=directory, files=tuple(files), poses=len(path.poses),
                        waypoints=len(waypoints.poses), kept_out=tuple(sorted(kept)), repeat=cycle is not None)


def nav2_zip(world: World, plan: Plan, *, mcap: bool = False) -> bytes:
    """The files of `export_nav2` as a zip archive (for download from the HTTP API or the web page)."""
    with tempfile.TemporaryDirectory(prefix="clarinav-nav2-") as tmp:
        exported = export_nav2(world, plan, tmp, mcap=mcap)
        buffer = io.BytesIO()
        with zipfile.ZipFile(buffer, "w", compression=zipfile.ZIP_DEFLATED) as archive:
            for name in exported.files:
                archive.write(Path(tmp) / name, arcname=f"nav2/{name}")
        return buffer.getvalue()


def door_and_goal_points(world: World, plan: Plan, depth: float = 0.25) -> list[tuple[float, float]]:
    """The start; for each visit of a place, the door it enters by and (when it leaves again) the path's
    point deepest inside, the farthest from both its doors, if that is `depth` metres in; the end.
    Without the deepest points a visit in and out of a dead-end room would be two poses at its door."""
    regions, waypoints = plan.regions, [tuple(map(float, w)) for w in plan.waypoints]
    visits = plan.waypoint_visits or ()
    runs: list[tuple[int, int]] = []
    for index, region in enumerate(regions):
        if runs and world.place_of(regions[runs[-1][1]]) == world.place_of(region):
            runs[-1] = (runs[-1][0], index)
        else:
            runs.append((index, index))
    points = [waypoints[0]]
    for k, (first, last) in enumerate(runs):
        entry = points[-1] if k == 0 else world.door(regions[first - 1], regions[first]).midpoint
        if k > 0:
            points.append(entry)
        if k + 1 == len(runs) or len(visits) != len(waypoints):
            continue
        leave = world.door(regions[last], regions[last + 1]).midpoint
        inside = np.array([w for w, v in zip(waypoints, visits, strict=True) if first <= v <= last]).reshape(-1, 2)
        if len(inside):
            margin = np.minimum(np.linalg.norm(inside - entry, axis=1), np.linalg.norm(inside - leave, axis=1))
            if margin.max() >= depth:
                points.append(tuple(map(float, inside[int(np.argmax(margin))])))
    points.append(waypoints[-1])
    return points


def _place_sequence(world: World, regions: tuple[str, ...]) -> list[str]:
    places: list[str] = []
    for region in regions:
        place = world.place_of(region)
        if not places or places[-1] != place:
            places.append(place)
    return places


def _write_message(file: Path, message: Any, comment: str) -> None:
    text = yaml.safe_dump(messages.to_plain(message), sort_keys=False, default_flow_style=False)
    file.write_text(f"# {comment}\n# written by clarinav; load with yaml and fill a {message.__msgtype__}\n"
                    + text, encoding="utf-8")


def _write_mcap(file: Path, path: Any, waypoints: Any, cycle: Any | None, cells: np.ndarray,
                resolution: float, origin: tuple[float, float]) -> None:
    """A rosbag2 (MCAP storage) with /plan, /plan_waypoints, /plan_cycle and /keepout_mask at t = 0."""
    from rosbags.rosbag2 import StoragePlugin, Writer

    grid = messages.occupancy_grid(cells, resolution, origin)
    topics = [("/plan", path), ("/plan_waypoints", waypoints), ("/keepout_mask", grid)]
    if cycle is not None:
        topics.append(("/plan_cycle", cycle))
    with tempfile.TemporaryDirectory(prefix="clarinav-bag-") as tmp:
        bag = Path(tmp) / "bag"
        with Writer(bag, version=8, storage_plugin=StoragePlugin.MCAP) as writer:
            for topic, message in topics:
                connection = writer.add_connection(topic, message.__msgtype__, typestore=messages.TYPESTORE)
                writer.write(connection, 0, messages.serialise(message))
        written = next(bag.glob("*.mcap"))
        shutil.copyfile(written, file)
