"""Which cells of an occupancy grid belong to which place: labelled areas, rooms grown to their doors, the rest.

Doors are found as narrow passages: a morphological opening of the free space by a disc of the door
width (cells within half a door width of a cell that is more than half a door width from every
non-free cell) keeps rooms and wide corridors and drops doorways and other narrow gaps. A room labelled
by a point is the wide component around the point (shared out by nearest point when several points fall
in one component); narrow bits that touch one place only (corners, alcoves) join it; narrow bits between
a labelled room and anything else are doorways; the remaining wide components are open floor. All of it
is scipy.ndimage (Euclidean distance transforms, connected components) on the whole grid at once.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import shapely
from scipy import ndimage

from clarinav.errors import InputError
from clarinav.world.labels import Labels, PlaceLabel
from clarinav.world.occupancy import OccupancyMap

FOUR = ndimage.generate_binary_structure(2, 1)


@dataclass(frozen=True)
class SegmentedPlace:
    """A place on the grid: the label it came from (None for doorways and open floor) and its kind."""

    id: str
    name: str
    kind: str
    label: PlaceLabel | None = None
    forbidden: bool = False
    attributes: dict | None = None


@dataclass(frozen=True)
class Segmentation:
    """`cells[row, col]` = 1 + index into `places` (0 for cells in no place: not free)."""

    cells: np.ndarray
    places: tuple[SegmentedPlace, ...]


def segment(grid: OccupancyMap, labels: Labels, door_width: float, keepout: np.ndarray | None = None) -> Segmentation:
    """Assign every free cell of `grid` to a place (see the module docstring)."""
    free = grid.free
    cells = np.zeros(free.shape, dtype=np.int32)
    places: list[SegmentedPlace] = []

    def add(place: SegmentedPlace) -> int:
        places.append(place)
        return len(places)

    xs, ys = grid.cell_centres()
    for label in labels.places:
        if label.polygon is None:
            continue
        for other in labels.places[: label.index]:
            if other.polygon is not None and label.polygon.intersection(other.polygon).area > grid.resolution ** 2:
                raise labels.fail(f"place '{label.id}' overlaps place '{other.id}'; places must not overlap",
                                  ("places", label.index, "polygon"))
        inside = _rasterise(label.polygon, xs, ys) & free
        inside &= cells == 0
        if not inside.any():
            raise labels.fail(f"place '{label.id}' has no free cell of the map inside its polygon",
                              ("places", label.index, "polygon"))
        cells[inside] = add(SegmentedPlace(label.id, label.name, label.kind, label,
                                           forbidden=label.id in labels.forbidden))
    if keepout is not None:
        zones, count = ndimage.label(keepout & free, structure=FOUR)
        for zone in range(1, count + 1):
            cells[zones == zone] = add(SegmentedPlace(f"keepout_{zone}", f"keepout zone {zone}", "free",
                                                      forbidden=True, attributes={"keepout": True}))
    seeds = [label for label in labels.places if label.point is not None]
    for label in seeds:
        cell = grid.cell_of(*label.point)
        path = ("places", label.index, "point")
        if cell is None:
            raise labels.fail(f"point {list(label.point)} of place '{label.id}' is outside the map", path)
        if not free[cell]:
            state = "unknown" if grid.data[cell] < 0 else "an obstacle"
            raise labels.fail(f"point {list(label.point)} of place '{label.id}' is in {state} on the map, "
                              "not in free space", path)
        if cells[cell]:
            raise labels.fail(f"point {list(label.point)} of place '{label.id}' lies inside place "
                              f"'{places[cells[cell] - 1].id}'; places must not overlap", path)

    available = free & (cells == 0)
    rooms, narrow, doorways = _partition(available, door_width / 2.0 / grid.resolution)
    cells[doorways > 0] = -doorways[doorways > 0]

    claimed: dict[tuple[str, int], list[PlaceLabel]] = {}
    for label in seeds:
        cell = grid.cell_of(*label.point)
        if rooms[cell]:
            key = ("wide", int(rooms[cell]))
        elif narrow[cell]:
            key = ("narrow", int(narrow[cell]))
        else:
            key = ("door", int(-cells[cell]))
        claimed.setdefault(key, []).append(label)
    for (layer, component), owners in claimed.items():
        layers = {"wide": rooms, "narrow": narrow}
        mask = (layers[layer] == component) if layer in layers else (cells == -component)
        shares = [mask] if len(owners) == 1 else _nearest_shares(grid, mask, owners)
        for owner, share in zip(owners, shares, strict=True):
            cells[share] = add(SegmentedPlace(owner.id, owner.name, owner.kind, owner,
                                              forbidden=owner.id in labels.forbidden))
        leftover = mask & (cells <= 0)
        if layer in layers:
            layers[layer][mask] = 0
            layers[layer][leftover] = component

    unclaimed = np.unique(rooms[rooms > 0])
    lookup = np.zeros(int(rooms.max(initial=0)) + 1, dtype=np.int32)
    for number, component in enumerate(unclaimed, start=1):
        lookup[component] = add(SegmentedPlace(f"free_{number}", f"open floor {number}", "free"))
    cells[rooms > 0] = lookup[rooms[rooms > 0]]
    _name_doorways(cells, places, add)
    _join_narrow(cells, narrow, places, add)
    for label in labels.places:
        index = next((i for i, p in enumerate(places) if p.label is label), None)
        if index is None or not (cells == index + 1).any():
            raise labels.fail(f"place '{label.id}' has no free cell", ("places", label.index))
    return Segmentation(cells=cells, places=tuple(places))


def _partition(available: np.ndarray, half: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(rooms, narrow, doorways): integer component maps over `available` cells.

    Cores are cells with no obstacle within a square of half-size `half` cells; their components are
    separated exactly at passages narrower than a door. Each cell within `half` of a core belongs to the
    room of its nearest core (the square around that core is free, so the two see each other); where two
    rooms meet, the cells within `half` of the meeting line form a doorway; cells near no core (corners,
    narrow corridors) are narrow. Chessboard distances keep the boundaries axis-aligned, which keeps the
    rectangles covering them few.
    """
    clearance = ndimage.distance_transform_cdt(available, metric="chessboard")
    cores = clearance > half
    empty = np.zeros(available.shape, dtype=np.int32)
    if not cores.any():
        narrow, _ = ndimage.label(available, structure=FOUR)
        return empty, narrow, empty
    core_labels, _ = ndimage.label(cores, structure=FOUR)
    distance, (rows, cols) = ndimage.distance_transform_cdt(~cores, metric="chessboard", return_indices=True)
    wide = available & (distance <= half)
    rooms = np.where(wide, core_labels[rows, cols], 0)
    meeting = np.zeros(available.shape, dtype=bool)
    for a, b in ((rooms[:-1, :], rooms[1:, :]), (rooms[:, :-1], rooms[:, 1:])):
        differ = (a > 0) & (b > 0) & (a != b)
        if a.shape[0] < rooms.shape[0]:
            meeting[:-1, :] |= differ
            meeting[1:, :] |= differ
        else:
            meeting[:, :-1] |= differ
            meeting[:, 1:] |= differ
    doorways = empty
    if meeting.any():
        near = ndimage.distance_transform_cdt(~meeting, metric="chessboard") <= half
        zones, _ = ndimage.label(wide & near, structure=FOUR)
        touched = np.unique(zones[meeting & (zones > 0)])
        doorways = np.where(np.isin(zones, touched) & (zones > 0), np.searchsorted(touched, zones) + 1, 0)
        rooms = np.where(doorways > 0, 0, rooms)
    narrow, _ = ndimage.label(available & ~wide, structure=FOUR)
    return rooms, narrow, doorways.astype(np.int32)


def _name_doorways(cells: np.ndarray, places: list[SegmentedPlace], add) -> None:
    """Doorway zones (negative cells) not claimed by a labelled point become doorway places."""
    for number, zone in enumerate(np.unique(cells[cells < 0])[::-1], start=1):
        mask = cells == zone
        cells[mask] = add(SegmentedPlace(f"door_{number}", f"doorway {number}", "free"))


def _rasterise(polygon: shapely.Geometry, xs: np.ndarray, ys: np.ndarray) -> np.ndarray:
    """Cells whose centre lies in `polygon` (rows of `ys`, columns of `xs`)."""
    x0, y0, x1, y1 = polygon.bounds
    cols = np.nonzero((xs >= x0) & (xs <= x1))[0]
    rows = np.nonzero((ys >= y0) & (ys <= y1))[0]
    mask = np.zeros((len(ys), len(xs)), dtype=bool)
    if len(cols) and len(rows):
        gx, gy = np.meshgrid(xs[cols], ys[rows])
        mask[np.ix_(rows, cols)] = shapely.contains_xy(polygon, gx, gy)
    return mask


def _nearest_shares(grid: OccupancyMap, mask: np.ndarray, owners: list[PlaceLabel]) -> list[np.ndarray]:
    """Split a component among several labelled points by axis-aligned cuts (a k-d split: across the
    axis on which the points spread most, midway between the two middle ones, recursively); each point
    keeps the connected piece around it, the rest stays unassigned. Straight cuts, unlike a Voronoi
    split, leave no staircase of slivers for the rectangles to follow."""
    centres = [grid.cell_of(*owner.point) for owner in owners]
    owner_of = np.zeros(mask.shape, dtype=np.int32)

    def split(indices: list[int], rows: slice, cols: slice) -> None:
        if len(indices) == 1:
            owner_of[rows, cols] = indices[0] + 1
            return
        spread = [max(centres[i][a] for i in indices) - min(centres[i][a] for i in indices) for a in (0, 1)]
        half = len(indices) // 2
        for axis in sorted((0, 1), key=lambda a: -spread[a]):
            ordered = sorted(indices, key=lambda i: (centres[i][axis], centres[i][1 - axis]))
            low, high = centres[ordered[half - 1]][axis], centres[ordered[half]][axis]
            if low < high:
                break
        else:
            first, second = (owners[i] for i in ordered[half - 1: half + 1])
            raise InputError(f"places '{first.id}' and '{second.id}' are labelled by points in the same map cell")
        cut = (low + high + 1) // 2
        if axis == 0:
            split(ordered[:half], slice(rows.start, cut), cols)
            split(ordered[half:], slice(cut, rows.stop), cols)
        else:
            split(ordered[:half], rows, slice(cols.start, cut))
            split(ordered[half:], rows, slice(cut, cols.stop))

    split(list(range(len(owners))), slice(0, mask.shape[0]), slice(0, mask.shape[1]))
    shares = []
    for k, centre in enumerate(centres, start=1):
        pieces, _ = ndimage.label(mask & (owner_of == k), structure=FOUR)
        shares.append((pieces == pieces[centre]) & (pieces > 0))
    return shares


def _join_narrow(cells: np.ndarray, narrow: np.ndarray, places: list[SegmentedPlace], add) -> None:
    """Narrow components touching one place join it; between a labelled place and another they become a
    doorway; otherwise they join their largest neighbouring open floor (or stay open floor alone)."""
    count = int(narrow.max(initial=0))
    if count == 0:
        return
    pairs = []
    for a, b in ((narrow[:-1, :], cells[1:, :]), (narrow[1:, :], cells[:-1, :]),
                 (narrow[:, :-1], cells[:, 1:]), (narrow[:, 1:], cells[:, :-1])):
        touch = (a > 0) & (b > 0)
        pairs.append(np.stack([a[touch], b[touch]], axis=1))
    touching = np.unique(np.concatenate(pairs), axis=0)
    neighbours: dict[int, list[int]] = {}
    for component, place in touching:
        neighbours.setdefault(int(component), []).append(int(place))
    sizes = np.bincount(cells.ravel(), minlength=len(places) + 1)
    objects = ndimage.find_objects(narrow)
    doorways = sum(p.id.startswith("door_") and p.label is None for p in places)
    open_floor = sum(p.id.startswith("free_") and p.label is None for p in places)
    for component in range(1, count + 1):
        window = objects[component - 1]
        if window is None:
            continue
        mask = narrow[window] == component
        around = neighbours.get(component, [])
        labelled = [p for p in around if places[p - 1].label is not None]
        if len(around) == 1:
            target = around[0]
        elif labelled and len(around) >= 2:
            doorways += 1
            target = add(SegmentedPlace(f"door_{doorways}", f"doorway {doorways}", "free"))
        elif around:
            target = max(around, key=lambda p: sizes[p])
        else:
            open_floor += 1
            target = add(SegmentedPlace(f"free_{open_floor}", f"open floor {open_floor}", "free"))
        cells[window][mask] = target
