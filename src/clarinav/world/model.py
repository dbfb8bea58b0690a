"""The world a robot moves in: places made of convex regions, the doors between them, a start, forbidden places.

A *place* is what people name and what an LTL atom stands for (the kitchen); a *region* is one convex part
of a place, the unit the planner works with. Most hand-written places are one region whose id is the place
id; an imported or non-convex place has several regions that touch where they connect. Its main part keeps
the place id, the others are `<place>__2`, `<place>__3`, ... so `world.region(place_id)` is always the main
part, and entering any part of a place is entering the place.

A `World` is immutable once built; `clarinav.world.loader` builds it from YAML (or a dict), and
`clarinav.world.validate` is the only place that validates. Geometry is delegated to shapely, which is made for exactly these polygon queries.

A region holds its vertices as plain floats; its shapely polygon and NumPy half-spaces are made on first use
and never pickled. So a world read back from the cache (`clarinav.world.cache`) is plain Python objects, and
a command that only reads the map (`clarinav world show`) imports neither NumPy nor shapely.
"""

from __future__ import annotations

import math
import re
from collections import deque
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from functools import cached_property
from typing import TYPE_CHECKING, Any, Literal

from clarinav.errors import InputError

if TYPE_CHECKING:
    import numpy as np
    from shapely.geometry import Polygon
    from shapely.geometry.base import BaseGeometry

PART_SEPARATOR = "__"
REGION_ID = re.compile(r"^[a-z][a-z0-9_]*$")   # what a region id may be (`memory.store` checks the same)
RegionKind = Literal["room", "free"]
AttributeValue = str | int | float | bool | tuple[str | int | float | bool, ...]
Point2 = tuple[float, float]


class _DerivedGeometry:
    """Drops the geometry objects cached on an instance when it is pickled: they are rebuilt on demand."""

    _DERIVED: tuple[str, ...] = ()

    def __getstate__(self) -> dict[str, Any]:
        return {key: value for key, value in self.__dict__.items() if key not in self._DERIVED}


@dataclass(frozen=True, eq=False)
class Region(_DerivedGeometry):
    """One convex region, a part of the place `place` (default: its own id, the LTL atom it stands for).

    `coords` are its vertices counter-clockwise, the first not repeated at the end. `name`, `aliases`,
    `kind` and `attributes` are the place's: what people say about it.
    """

    id: str
    name: str
    coords: tuple[Point2, ...]
    kind: RegionKind = "room"
    aliases: tuple[str, ...] = ()
    attributes: Mapping[str, AttributeValue] = field(default_factory=dict)
    place: str = ""

    _DERIVED = ("polygon", "vertices", "halfspaces")

    def __post_init__(self) -> None:
        if not self.place:
            object.__setattr__(self, "place", self.id)

    @classmethod
    def of_polygon(cls, polygon: Polygon, **fields: Any) -> Region:
        """The region of a counter-clockwise convex shapely polygon, which it keeps (no second copy made)."""
        region = cls(coords=tuple((float(x), float(y)) for x, y in polygon.exterior.coords[:-1]), **fields)
        region.__dict__["polygon"] = polygon
        return region

    @cached_property
    def polygon(self) -> Polygon:
        """The region as a shapely polygon (made on first use)."""
        from shapely.geometry import Polygon

        return Polygon(self.coords)

    @cached_property
    def vertices(self) -> np.ndarray:
        """Counter-clockwise vertices, shape (n, 2), the first not repeated at the end."""
        import numpy as np

        return np.asarray(self.coords, dtype=float)

    @cached_property
    def halfspaces(self) -> tuple[np.ndarray, np.ndarray]:
        """(A, b) with the region equal to {x : A x <= b}; rows are unit outward normals."""
        import numpy as np

        v = self.vertices
        edges = np.roll(v, -1, axis=0) - v
        normals = np.column_stack([edges[:, 1], -edges[:, 0]])
        normals /= np.linalg.norm(normals, axis=1, keepdims=True)
        return normals, np.einsum("ij,ij->i", normals, v)

    @cached_property
    def area(self) -> float:
        """The area in square metres (the shoelace formula; GEOS's ring area)."""
        (x0, _), count = self.coords[0], len(self.coords)
        total = sum((self.coords[i][0] - x0) * (self.coords[i - 1][1] - self.coords[(i + 1) % count][1])
                    for i in range(1, count))
        return abs(total) / 2.0

    @cached_property
    def center(self) -> Point2:
        """A representative interior point: the centroid (regions are convex), by GEOS's triangle fan from
        the first vertex, so it is the point shapely's `centroid` gives."""
        (bx, by), sx, sy, twice_area = self.coords[0], 0.0, 0.0, 0.0
        for (x1, y1), (x2, y2) in zip(self.coords[1:], self.coords[2:], strict=False):
            doubled = (x1 - bx) * (y2 - by) - (x2 - bx) * (y1 - by)
            sx += doubled * (bx + x1 + x2)
            sy += doubled * (by + y1 + y2)
            twice_area += doubled
        return (sx / 3.0 / twice_area, sy / 3.0 / twice_area)

    @property
    def labels(self) -> tuple[str, ...]:
        """Every phrase that names this region: its name, then its aliases."""
        return (self.name, *self.aliases)

    def contains(self, point: Iterable[float], tolerance: float = 1e-7) -> bool:
        """True when `point` lies in the closed region, up to `tolerance` metres."""
        import numpy as np

        a, b = self.halfspaces
        return bool(np.all(a @ np.asarray(tuple(point), dtype=float) <= b + tolerance))


@dataclass(frozen=True, eq=False)
class Place(_DerivedGeometry):
    """What people name and an LTL atom stands for: one or more convex regions, the main one first."""

    id: str
    name: str
    kind: RegionKind
    aliases: tuple[str, ...]
    attributes: Mapping[str, AttributeValue]
    parts: tuple[Region, ...]

    _DERIVED = ("polygon",)

    @property
    def labels(self) -> tuple[str, ...]:
        """Every phrase that names this place: its name, then its aliases."""
        return (self.name, *self.aliases)

    @property
    def main(self) -> Region:
        """The part whose id is the place id: the largest, where a goal in this place is reached."""
        return self.parts[0]

    @property
    def part_ids(self) -> tuple[str, ...]:
        return tuple(part.id for part in self.parts)

    @cached_property
    def polygon(self) -> BaseGeometry:
        """The whole place (a union of its parts, possibly non-convex)."""
        if len(self.parts) == 1:
            return self.parts[0].polygon
        from shapely.ops import unary_union

        return unary_union([part.polygon for part in self.parts])

    @property
    def center(self) -> Point2:
        """A point well inside the place: the centre of its main part."""
        return self.main.center

    def contains(self, point: Iterable[float], tolerance: float = 1e-7) -> bool:
        coords = tuple(point)
        return any(part.contains(coords, tolerance) for part in self.parts)


@dataclass(frozen=True)
class MapGrid:
    """The occupancy grid a world was imported from: its map_server YAML and the grid's geometry."""

    yaml: str                       # path of the map YAML (absolute, or relative to the world file)
    resolution: float               # metres per cell
    origin: Point2                  # map-frame position of the lower-left corner of the lower-left cell
    size: tuple[int, int]           # (width, height) in cells
    robot_radius: float = 0.0


@dataclass(frozen=True)
class Door:
    """The shared boundary of two connected regions, through which the robot passes."""

    regions: tuple[str, str]
    segment: tuple[Point2, Point2]

    @property
    def midpoint(self) -> Point2:
        (x1, y1), (x2, y2) = self.segment
        return ((x1 + x2) / 2.0, (y1 + y2) / 2.0)

    @property
    def width(self) -> float:
        (x1, y1), (x2, y2) = self.segment
        return math.hypot(x2 - x1, y2 - y1)


@dataclass(frozen=True, eq=False)
class World(_DerivedGeometry):
    """A validated map. Build it with `load_world` or `world_from_dict`, not directly."""

    name: str
    bounds: tuple[Point2, Point2]
    regions: tuple[Region, ...]
    doors: Mapping[frozenset[str], Door]
    start_region: str
    start_point: Point2
    forbidden: frozenset[str] = frozenset()
    description: str = ""
    source: str | None = None
    warnings: tuple[str, ...] = ()
    grid: MapGrid | None = None

    _DERIVED = ("halfspace_table",)

    @cached_property
    def halfspace_table(self) -> tuple[np.ndarray, np.ndarray]:
        """Every region's half-spaces in one padded pair: normals (R, m, 2) and offsets (R, m), where m is
        the most vertices of any region and the padding rows read 0 . x <= 1e300.

        Computed for all regions with the same number of vertices at once, by the same operations as
        `Region.halfspaces`, whose cache each region's rows then fill: on a map of thousands of regions
        the per-region NumPy calls cost more than the planning that needs them.
        """
        import numpy as np

        rows = max(len(region.coords) for region in self.regions)
        normals = np.zeros((len(self.regions), rows, 2))
        offsets = np.full((len(self.regions), rows), 1e300)
        by_count: dict[int, list[int]] = {}
        for index, region in enumerate(self.regions):
            by_count.setdefault(len(region.coords), []).append(index)
        for count, indices in by_count.items():
            v = np.array([self.regions[i].coords for i in indices], dtype=float)       # (G, count, 2)
            edges = np.roll(v, -1, axis=1) - v
            group = np.stack([edges[..., 1], -edges[..., 0]], axis=-1)
            group /= np.linalg.norm(group, axis=2, keepdims=True)
            normals[indices, :count] = group
            offsets[indices, :count] = np.einsum("gij,gij->gi", group, v)
        for index, region in enumerate(self.regions):
            if "halfspaces" not in region.__dict__:
                count = len(region.coords)
                region.__dict__["halfspaces"] = (normals[index, :count], offsets[index, :count])
        return normals, offsets

    @cached_property
    def places(self) -> tuple[Place, ...]:
        """One entry per place (per LTL atom), in file order: what the language side names and asks about."""
        grouped: dict[str, list[Region]] = {}
        for region in self.regions:
            grouped.setdefault(region.place, []).append(region)
        places = []
        for place_id, parts in grouped.items():
            parts.sort(key=lambda part: part.id != place_id)
            head = parts[0]
            places.append(Place(id=place_id, name=head.name, kind=head.kind, aliases=head.aliases,
                                attributes=head.attributes, parts=tuple(parts)))
        return tuple(places)

    @cached_property
    def _places_by_id(self) -> dict[str, Place]:
        return {place.id: place for place in self.places}

    @property
    def atoms(self) -> tuple[str, ...]:
        """Place ids in file order: the alphabet of this world's LTL formulas."""
        return tuple(place.id for place in self.places)

    def place(self, place_id: str) -> Place:
        """The place with this id (a region id names its place); InputError naming the known ids otherwise."""
        found = self._places_by_id.get(place_id)
        if found is None and place_id in self._by_id:
            found = self._places_by_id[self._by_id[place_id].place]
        if found is None:
            known = ", ".join(self.atoms)
            raise InputError(f"unknown place '{place_id}' in world '{self.name}' (known: {known})")
        return found

    def place_of(self, region_id: str) -> str:
        """The place (LTL atom) the region `region_id` is a part of."""
        return self.region(region_id).place

    @property
    def forbidden_places(self) -> frozenset[str]:
        return frozenset(self.region(r).place for r in self.forbidden)

    @cached_property
    def _by_id(self) -> dict[str, Region]:
        return {region.id: region for region in self.regions}

    @cached_property
    def _adjacency(self) -> dict[str, tuple[str, ...]]:
        neighbours: dict[str, list[str]] = {region.id: [] for region in self.regions}
        for pair in self.doors:
            a, b = sorted(pair)
            neighbours[a].append(b)
            neighbours[b].append(a)
        return {key: tuple(sorted(value)) for key, value in neighbours.items()}

    @property
    def ids(self) -> tuple[str, ...]:
        """Region ids in file order: the convex units the planner moves through (see `atoms` for places)."""
        return tuple(region.id for region in self.regions)

    @property
    def rooms(self) -> tuple[Place, ...]:
        """Places of kind 'room': the places instructions usually name as goals."""
        return tuple(place for place in self.places if place.kind == "room")

    def has(self, region_id: str) -> bool:
        """True for a place id (the id of its main part) and for the id of any part."""
        return region_id in self._by_id

    def region(self, region_id: str) -> Region:
        """The region with this id (a place id gives the place's main part); InputError otherwise."""
        try:
            return self._by_id[region_id]
        except KeyError:
            known = ", ".join(self.ids)
            raise InputError(f"unknown region '{region_id}' in world '{self.name}' (known: {known})") from None

    def neighbours(self, region_id: str) -> tuple[str, ...]:
        """Regions reachable from `region_id` in one move, forbidden ones included."""
        self.region(region_id)
        return self._adjacency[region_id]

    def connected(self, a: str, b: str) -> bool:
        return frozenset((a, b)) in self.doors

    def door(self, a: str, b: str) -> Door:
        try:
            return self.doors[frozenset((a, b))]
        except KeyError:
            raise InputError(f"regions '{a}' and '{b}' are not connected") from None

    def region_at(self, point: Iterable[float]) -> Region | None:
        """The region containing `point` (the first in file order on a shared boundary), or None."""
        from shapely.geometry import Point

        xy = tuple(float(v) for v in point)
        probe = Point(xy)
        for region in self.regions:
            if region.polygon.distance(probe) <= 1e-7:
                return region
        return None

    def reachable(self, source: str | None = None) -> frozenset[str]:
        """Regions the robot can reach from `source` (default: the start) without entering a forbidden one.

        A place is reachable when its main part is (its id is in the result)."""
        origin = source or self.start_region
        seen = {origin}
        queue = deque([origin])
        while queue:
            current = queue.popleft()
            for other in self._adjacency[current]:
                if other not in seen and other not in self.forbidden:
                    seen.add(other)
                    queue.append(other)
        return frozenset(seen)

    def to_dict(self) -> dict[str, Any]:
        """The world as plain data in the YAML contract's shape (one entry per place; parts as polygons)."""
        data: dict[str, Any] = {
            "name": self.name,
            "description": self.description,
            "bounds": [list(self.bounds[0]), list(self.bounds[1])],
            "start": self.start_region if self.start_point == self.region(self.start_region).center
            else list(self.start_point),
            "regions": [_place_dict(place) for place in self.places],
            "connections": sorted(map(list, {tuple(sorted({self.place_of(r) for r in pair}))
                                             for pair in self.doors} - {(p,) for p in self.atoms})),
            "forbidden": sorted(self.forbidden_places),
        }
        if self.grid is not None:
            grid = self.grid
            data["map"] = {"yaml": grid.yaml, "resolution": grid.resolution, "origin": list(grid.origin),
                           "size": list(grid.size), "robot_radius": grid.robot_radius}
        return data


def _place_dict(place: Place) -> dict[str, Any]:
    entry: dict[str, Any] = {
        "id": place.id,
        "name": place.name,
        "aliases": list(place.aliases),
        "kind": place.kind,
    }
    shapes = [{"polygon": [[round(x, 9), round(y, 9)] for x, y in part.coords]} for part in place.parts]
    if len(shapes) == 1:
        entry["shape"] = shapes[0]
    else:
        entry["parts"] = shapes
    entry["attributes"] = {k: list(v) if isinstance(v, tuple) else v for k, v in place.attributes.items()}
    return entry
