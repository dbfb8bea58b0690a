"""`import_map`: a Nav2 occupancy-grid map plus a labels file become an ordinary clarinav world.

Steps: read the map (map_server rules); assign free cells to places (`segment`); keep the cells whose
centre is more than the robot radius plus one cell diagonal from every non-free cell, so that every
point of a kept cell is at least the robot radius from every occupied or unknown cell of the original
grid; pool cells into blocks of about `block` metres (a block is kept only if all its cells are; a block
straddling places goes to the forbidden one, then to a labelled one); cover each place's blocks with
rectangles (its convex parts, the largest first, which keeps the place id); drop open floor the start
cannot reach. The result is the data of a world file (`clarinav.world.validate` validates it).
"""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import yaml
from scipy import ndimage

from clarinav.errors import InputError
from clarinav.world.labels import Labels, load_labels
from clarinav.world.occupancy import OCCUPIED, OccupancyMap, load_map
from clarinav.world.rectangles import MIN_SIDE, Rectangle, rectangles
from clarinav.world.segment import FOUR, SegmentedPlace, segment

DEFAULT_ROBOT_RADIUS = 0.2
DEFAULT_DOOR_WIDTH = 1.1
DEFAULT_BLOCK = 0.1


@dataclass(frozen=True)
class ImportedWorld:
    """The world file's data and what it was made from (for plots and exports)."""

    data: dict[str, Any]
    grid: OccupancyMap
    regions: int


def import_map(map_path: str | Path, labels_path: str | Path, *, robot_radius: float | None = None,
               keepout_path: str | Path | None = None, door_width: float | None = None,
               block: float = DEFAULT_BLOCK, out_path: str | Path | None = None) -> ImportedWorld:
    """Import `map_path` with the places of `labels_path`; `out_path` is where the world will be
    written (the map's path is stored relative to it)."""
    grid = load_map(map_path)
    labels = load_labels(labels_path)
    keepout = None
    if keepout_path is not None:
        mask = load_map(keepout_path)
        if mask.data.shape != grid.data.shape or abs(mask.resolution - grid.resolution) > 1e-9 \
                or np.abs(np.subtract(mask.origin, grid.origin)).max() > 1e-6:
            raise InputError(f"keepout mask {keepout_path} is not on the map's grid ({mask.width} x {mask.height} "
                             f"at {mask.resolution:g} m from {list(mask.origin)}; the map is {grid.width} x "
                             f"{grid.height} at {grid.resolution:g} m from {list(grid.origin)})")
        keepout = mask.data == OCCUPIED
    radius = robot_radius if robot_radius is not None else (
        labels.robot_radius if labels.robot_radius is not None else DEFAULT_ROBOT_RADIUS)
    if radius < 0:
        raise InputError(f"--robot-radius must be non-negative, got {radius:g}")
    width = door_width or labels.door_width or DEFAULT_DOOR_WIDTH
    segmentation = segment(grid, labels, width, keepout)
    data = _world_data(grid, labels, segmentation.cells, segmentation.places, radius, block,
                       Path(map_path), Path(out_path) if out_path is not None else None)
    return ImportedWorld(data=data, grid=grid, regions=sum(len(r.get("parts", [0])) for r in data["regions"]))


def safe_cells(grid: OccupancyMap, robot_radius: float) -> np.ndarray:
    """Free cells every point of which is at least `robot_radius` from every non-free cell.

    Two cell centres `d` apart have points at least `d - sqrt(2) resolution` apart, so a centre clearance
    above `robot_radius + sqrt(2) resolution` suffices. The clearance is measured in the chessboard metric
    (a free square around the cell, never more than the Euclidean distance), which keeps the free space's
    boundary axis-aligned around wall ends and so the rectangles covering it few.
    """
    clearance = ndimage.distance_transform_cdt(grid.free, metric="chessboard") * grid.resolution
    return clearance > robot_radius + np.sqrt(2.0) * grid.resolution


def _world_data(grid: OccupancyMap, labels: Labels, cells: np.ndarray, places: tuple[SegmentedPlace, ...],
                radius: float, block: float, map_path: Path, out_path: Path | None) -> dict[str, Any]:
    step = max(1, int(round(block / grid.resolution)))
    safe = safe_cells(grid, radius)
    rank = np.array([-1] + [3 if p.forbidden else 2 if p.label is not None else 1 if p.id.startswith("door_")
                            else 0 for p in places])
    count = len(places) + 1
    ranked = np.where(cells > 0, rank[cells] * count + cells, -1)
    rows, cols = -(-grid.height // step), -(-grid.width // step)
    padded_safe = np.zeros((rows * step, cols * step), dtype=bool)
    padded_safe[: grid.height, : grid.width] = safe
    padded_rank = np.full((rows * step, cols * step), -1, dtype=np.int64)
    padded_rank[: grid.height, : grid.width] = ranked
    kept = padded_safe.reshape(rows, step, cols, step).all(axis=(1, 3))
    best = padded_rank.reshape(rows, step, cols, step).max(axis=(1, 3))
    blocks = np.where(kept & (best >= 0), best % count, 0)
    inflation = radius + np.sqrt(2.0) * grid.resolution
    blocks = _absorb_slivers(blocks, places, int(np.ceil(2.0 * inflation / (step * grid.resolution))) + 1)

    size = step * grid.resolution
    x0, top = grid.origin[0], grid.origin[1] + grid.height * grid.resolution

    def corner(row: int, col: int) -> tuple[float, float]:
        return (round(x0 + col * size, 6), round(top - row * size, 6))

    start_block = _start_block(labels, blocks, places, corner, size, x0, top)
    reachable_blocks, _ = ndimage.label(blocks > 0, structure=FOUR)
    start_component = reachable_blocks[start_block] if start_block is not None else 0

    parts: dict[int, list[tuple[float, list[list[float]]]]] = {}
    for label, r0, r1, c0, c1 in _without_rims(rectangles(blocks), blocks.shape):
        place = places[label - 1]
        if place.label is None and start_component and reachable_blocks[r0, c0] != start_component:
            continue
        (ax, ay), (bx, by) = corner(r1, c0), corner(r0, c1)
        parts.setdefault(label, []).append(((r1 - r0) * (c1 - c0), [[ax, ay], [bx, by]]))

    taken = {p.label.id for p in places if p.label is not None}
    regions = []
    for index, place in enumerate(places, start=1):
        if index not in parts:
            if place.label is not None:
                where = ("places", place.label.index)
                raise labels.fail(f"place '{place.id}' has no free cell at least the robot radius ({radius:g} m) "
                                  "from obstacles", where)
            continue
        ordered = [box for _, box in sorted(parts[index], key=lambda item: -item[0])]
        entry: dict[str, Any] = {"id": _unique(place.id, place.label is not None, taken), "name": place.name,
                                 "kind": place.kind}
        if place.label is not None:
            entry["aliases"] = list(place.label.aliases)
            entry["attributes"] = dict(place.label.attributes)
        elif place.attributes:
            entry["attributes"] = dict(place.attributes)
        entry["parts"] = ordered
        regions.append(entry)
    forbidden = [r["id"] for r, p in zip(regions, (p for i, p in enumerate(places, 1) if i in parts), strict=True)
                 if p.forbidden]
    start = _start_value(labels, regions)
    map_ref = map_path.resolve()
    if out_path is not None:
        try:
            map_ref = map_ref.relative_to(out_path.resolve().parent)
        except ValueError:
            pass
    known_rows, known_cols = np.nonzero(grid.data >= 0)
    margin = 2
    r0, r1 = max(known_rows.min() - margin, 0), min(known_rows.max() + 1 + margin, grid.height)
    c0, c1 = max(known_cols.min() - margin, 0), min(known_cols.max() + 1 + margin, grid.width)
    res = grid.resolution
    low = [round(float(grid.origin[0] + c0 * res), 6), round(float(grid.origin[1] + (grid.height - r1) * res), 6)]
    high = [round(float(grid.origin[0] + c1 * res), 6), round(float(grid.origin[1] + (grid.height - r0) * res), 6)]
    return {
        "name": labels.name,
        "description": labels.description or f"imported from the Nav2 map {map_path.name}",
        "bounds": [low, high],             # the known part of the map
        "start": start,
        "map": {"yaml": str(map_ref), "resolution": grid.resolution, "origin": list(grid.origin),
                "size": [grid.width, grid.height], "robot_radius": radius},
        "regions": regions,
        "forbidden": forbidden,
    }


def _without_rims(found: list[Rectangle], shape: tuple[int, int]) -> list[Rectangle]:
    """The rectangles without the thin rims left along ragged boundaries (narrower than `MIN_SIDE`
    blocks), except those that connect others (removing one must leave its neighbours connected) and a
    place's last part. Rims are space the robot can do without; as parts they would be slivers a plan
    could reach a place in, and hundreds of extra regions."""
    owner = np.full(shape, -1, dtype=np.int64)
    for index, (_, r0, r1, c0, c1) in enumerate(found):
        owner[r0:r1, c0:c1] = index
    neighbours: dict[int, set[int]] = {i: set() for i in range(len(found))}
    for a, b in ((owner[:-1, :], owner[1:, :]), (owner[:, :-1], owner[:, 1:])):
        touch = (a >= 0) & (b >= 0) & (a != b)
        for i, j in np.unique(np.stack([a[touch], b[touch]], axis=1), axis=0).tolist():
            neighbours[i].add(j)
            neighbours[j].add(i)
    count = np.bincount([label for label, *_ in found], minlength=max((f[0] for f in found), default=0) + 1)
    rims = sorted((i for i, (_, r0, r1, c0, c1) in enumerate(found) if min(r1 - r0, c1 - c0) < MIN_SIDE),
                  key=lambda i: (found[i][2] - found[i][1]) * (found[i][4] - found[i][3]))
    dropped: set[int] = set()
    for rim in rims:
        label = found[rim][0]
        around = neighbours[rim] - dropped
        if count[label] <= 1 or not _connected_without(neighbours, dropped | {rim}, around):
            continue
        dropped.add(rim)
        count[label] -= 1
    return [rect for i, rect in enumerate(found) if i not in dropped]


def _connected_without(neighbours: dict[int, set[int]], removed: set[int], targets: set[int]) -> bool:
    """True when all of `targets` lie in one component of the graph without the `removed` nodes."""
    if len(targets) <= 1:
        return True
    first = next(iter(targets))
    seen, queue = {first}, deque([first])
    remaining = set(targets) - {first}
    while queue and remaining:
        for other in neighbours[queue.popleft()]:
            if other not in seen and other not in removed:
                seen.add(other)
                remaining.discard(other)
                queue.append(other)
    return not remaining


def _absorb_slivers(blocks: np.ndarray, places: tuple[SegmentedPlace, ...], width: int) -> np.ndarray:
    """Thin bits of a place (gone after an opening by a `width`-block square) next to another place go to
    that place: to a doorway within `width` blocks first, else (for places whose extent the labels do not
    fix by a polygon) to the nearest grown place or open floor within `width` blocks.

    In a door's opening the robot has a little free space on the room side (the wall's inflation does
    not reach it), and a cut between two grown places can leave a strip beside a pillar; left where they
    are they would be small parts where a plan told to go to the place could stop without being in it.
    A forbidden place keeps all its blocks and never receives any.
    """
    doorway = np.array([False] + [p.id.startswith("door_") and p.label is None for p in places])
    movable = np.array([False] + [not p.forbidden and (p.label is None or p.label.polygon is None)
                                  for p in places])
    keeps = np.array([True] + [p.forbidden for p in places])
    square = np.ones((width, width), dtype=bool)
    result = blocks.copy()
    for index, window in enumerate(ndimage.find_objects(blocks), start=1):
        if window is None or doorway[index] or keeps[index]:
            continue
        padded = tuple(slice(max(w.start - width, 0), w.stop + width) for w in window)
        local = blocks[padded]
        mine = local == index
        thin = mine & ~ndimage.binary_opening(mine, structure=square)
        if not thin.any():
            continue
        receivers = [doorway[local]]
        if movable[index]:
            receivers.append(movable[local] & ~doorway[local] & ~mine)
        for receiver in receivers:
            if not receiver.any():
                continue
            distance, (rows, cols) = ndimage.distance_transform_cdt(~receiver, metric="chessboard",
                                                                    return_indices=True)
            take = thin & (distance <= width)
            result[padded][take] = local[rows[take], cols[take]]
            thin &= ~take
    return result


def _unique(place_id: str, labelled: bool, taken: set[str]) -> str:
    """Generated ids (open floor, doorways, keepout zones) never clash with a labelled place's id."""
    if labelled:
        return place_id
    candidate, k = place_id, 1
    while candidate in taken:
        k += 1
        candidate = f"{place_id}_{k}"
    taken.add(candidate)
    return candidate


def _start_block(labels: Labels, blocks: np.ndarray, places, corner, size: float, x0: float,
                 top: float) -> tuple[int, int] | None:
    if isinstance(labels.start, tuple):
        x, y = labels.start
        row, col = int(np.floor((top - y) / size)), int(np.floor((x - x0) / size))
        if not (0 <= row < blocks.shape[0] and 0 <= col < blocks.shape[1]) or blocks[row, col] == 0:
            raise labels.fail(f"start {list(labels.start)} is not in free space at least the robot radius from "
                              "obstacles", ("start",))
        if places[blocks[row, col] - 1].forbidden:
            raise labels.fail(f"start {list(labels.start)} is in the forbidden place "
                              f"'{places[blocks[row, col] - 1].id}'", ("start",))
        return row, col
    wanted = labels.start or next((p.id for p in labels.places if p.id not in labels.forbidden), None)
    for index, place in enumerate(places, start=1):
        if place.id == wanted:
            found = np.argwhere(blocks == index)
            return (int(found[0][0]), int(found[0][1])) if len(found) else None
    return None


def _start_value(labels: Labels, regions: list[dict[str, Any]]) -> str | list[float]:
    if isinstance(labels.start, tuple):
        return list(labels.start)
    if labels.start is not None:
        return labels.start
    candidates = [r["id"] for r in regions if r["id"] not in labels.forbidden and r.get("kind") == "room"]
    return candidates[0] if candidates else regions[0]["id"]


def world_yaml(data: dict[str, Any]) -> str:
    """The world as YAML: one line per part, so large imported maps stay readable and quick to parse."""
    header = {k: v for k, v in data.items() if k not in ("regions", "forbidden")}
    lines = [yaml.safe_dump(header, sort_keys=False, default_flow_style=None, width=1000).rstrip(), "regions:"]
    for region in data["regions"]:
        lines.append(f"  - id: {region['id']}")
        for key in ("name", "kind", "aliases", "attributes"):
            if key in region:
                value = yaml.safe_dump(region[key], default_flow_style=True, width=1000).strip()
                value = value[:-4].strip() if value.endswith("\n...") or value.endswith("...") else value
                lines.append(f"    {key}: {value}")
        lines.append("    parts:")
        lines += [f"      - [[{a[0]:g}, {a[1]:g}], [{b[0]:g}, {b[1]:g}]]" for a, b in region["parts"]]
    lines.append(f"forbidden: [{', '.join(data['forbidden'])}]")
    return "\n".join(lines) + "\n"
