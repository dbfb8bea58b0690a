"""The world a robot moves in: convex regions, the doors between them, a start and forbidden regions.

A `World` is immutable once built; `clarinav.world.loader` builds it from YAML (or a dict) and is the only
place that validates. Geometry is delegated to shapely, which is made for exactly these polygon queries.
"""

from __future__ import annotations

from collections import deque
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from functools import cached_property
from typing import Any, Literal

import numpy as np
from shapely.geometry import Point, Polygon

from clarinav.errors import InputError

RegionKind = Literal["room", "free"]
AttributeValue = str | int | float | bool | tuple[str | int | float | bool, ...]
Point2 = tuple[float, float]


@dataclass(frozen=True, eq=False)
class Region:
    """One convex region. `id` is the atom used in LTL formulas; `name` and `aliases` are what people say."""

    id: str
    name: str
    polygon: Polygon
    kind: RegionKind = "room"
    aliases: tuple[str, ...] = ()
    attributes: Mapping[str, AttributeValue] = field(default_factory=dict)

    @cached_property
    def vertices(self) -> np.ndarray:
        """Counter-clockwise vertices, shape (n, 2), the first not repeated at the end."""
        return np.asarray(self.polygon.exterior.coords[:-1], dtype=float)

    @cached_property
    def halfspaces(self) -> tuple[np.ndarray, np.ndarray]:
        """(A, b) with the region equal to {x : A x <= b}; rows are unit outward normals."""
        v = self.vertices
        edges = np.roll(v, -1, axis=0) - v
        normals = np.column_stack([edges[:, 1], -edges[:, 0]])
        normals /= np.linalg.norm(normals, axis=1, keepdims=True)
        return normals, np.einsum("ij,ij->i", normals, v)

    @cached_property
    def center(self) -> Point2:
        """A representative interior point (the centroid: regions are convex)."""
        c = self.polygon.centroid
        return (float(c.x), float(c.y))

    @property
    def labels(self) -> tuple[str, ...]:
        """Every phrase that names this region: its name, then its aliases."""
        return (self.name, *self.aliases)

    def contains(self, point: Iterable[float], tolerance: float = 1e-7) -> bool:
        """True when `point` lies in the closed region, up to `tolerance` metres."""
        a, b = self.halfspaces
        return bool(np.all(a @ np.asarray(tuple(point), dtype=float) <= b + tolerance))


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
        return float(np.hypot(x2 - x1, y2 - y1))


@dataclass(frozen=True, eq=False)
class World:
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
        """Region ids in file order: the alphabet of this world's LTL formulas."""
        return tuple(region.id for region in self.regions)

    @property
    def rooms(self) -> tuple[Region, ...]:
        """Regions of kind 'room': the places instructions usually name as goals."""
        return tuple(region for region in self.regions if region.kind == "room")

    def has(self, region_id: str) -> bool:
        return region_id in self._by_id

    def region(self, region_id: str) -> Region:
        """The region with this id; InputError naming the known ids otherwise."""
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
        xy = tuple(float(v) for v in point)
        probe = Point(xy)
        for region in self.regions:
            if region.polygon.distance(probe) <= 1e-7:
                return region
        return None

    def reachable(self, source: str | None = None) -> frozenset[str]:
        """Regions the robot can reach from `source` (default: the start) without entering a forbidden one."""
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
        """The world as plain data in the YAML contract's shape (every region as a polygon)."""
        return {
            "name": self.name,
            "description": self.description,
            "bounds": [list(self.bounds[0]), list(self.bounds[1])],
            "start": self.start_region if self.start_point == self.region(self.start_region).center
            else list(self.start_point),
            "regions": [
                {
                    "id": r.id,
                    "name": r.name,
                    "aliases": list(r.aliases),
                    "kind": r.kind,
                    "shape": {"polygon": r.vertices.round(9).tolist()},
                    "attributes": {k: list(v) if isinstance(v, tuple) else v for k, v in r.attributes.items()},
                }
                for r in self.regions
            ],
            "connections": sorted(sorted(pair) for pair in self.doors),
            "forbidden": sorted(self.forbidden),
        }
