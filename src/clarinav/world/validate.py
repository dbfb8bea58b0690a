"""Validate world data and build the `World`: everything the rest of clarinav relies on is checked here.

Every error names the file, line and field it is about. A region entry is a place: one `shape` (a box,
or a polygon that is split into convex parts when it is not convex) or explicit convex `parts` (the first
is the main part). Checks: unknown keys, duplicate or malformed ids, degenerate or self-crossing polygons, regions outside the bounds, overlapping regions, connections
between regions that do not touch, a start outside every region or inside a forbidden one. Regions the
start cannot reach are reported as warnings, not errors, and so are connections inferred from shared
edges when the file lists none. Validation is near-linear in the size of the map: one bulk query of a
spatial index (shapely's STRtree) finds the pairs of regions that touch, whose overlaps and shared edges
are then computed in vectorised shapely calls, and reachability is one breadth-first search. Sizes are
capped by `clarinav.world.limits`: a world with too many regions, vertices, connections or characters
is refused with an error naming the limit.
"""

from __future__ import annotations

import math
import reprlib
from typing import Any

import numpy as np
import shapely
from shapely import STRtree
from shapely.geometry import LineString, MultiLineString, Point, Polygon
from shapely.geometry.base import BaseGeometry
from shapely.ops import linemerge

from clarinav.errors import InputError
from clarinav.world.convex import convex_parts
from clarinav.world.limits import LIMITS
from clarinav.world.model import PART_SEPARATOR, REGION_ID, Door, MapGrid, Region, World
from clarinav.world.yaml_source import Path, SourceMap

RESERVED_IDS = frozenset({"true", "false", "xor"})
WORLD_KEYS = {"name", "description", "bounds", "start", "regions", "connections", "forbidden", "map"}
REGION_KEYS = {"id", "name", "aliases", "kind", "shape", "attributes", "parts"}
MAP_KEYS = {"yaml", "resolution", "origin", "size", "robot_radius"}
KINDS = ("room", "free")
AREA_EPS = 1e-9
LENGTH_EPS = 1e-6


def build_world(data: Any, source_map: SourceMap, default_name: str | None) -> World:
    """Validate parsed world data (`source_map` locates its fields for error messages)."""
    return _Builder(data, source_map, default_name).build()


class _Builder:
    def __init__(self, data: Any, source_map: SourceMap, default_name: str | None) -> None:
        self.data = data
        self.where = source_map
        self.default_name = default_name
        self.warnings: list[str] = []
        self._pairs: np.ndarray | None = None

    def fail(self, message: str, path: Path) -> InputError:
        return InputError(" ".join(message.split()), self.where.locate(path))

    def build(self) -> World:
        data = self.data
        if not isinstance(data, dict):
            raise self.fail("a world must be a YAML mapping with at least 'regions'", ())
        unknown = sorted(set(map(str, data)) - WORLD_KEYS)
        if unknown:
            raise self.fail(f"unknown key {_short(unknown[0])} (allowed: {', '.join(sorted(WORLD_KEYS))})",
                            (unknown[0],))
        if "name" not in data and self.default_name is None:
            raise self.fail("missing required key 'name': an uploaded world needs a 'name' (it is how sessions "
                            "and preferences refer to it)", ())
        name = self.text(data.get("name", self.default_name), ("name",))
        description = self.text(data.get("description", ""), ("description",), allow_empty=True,
                                limit=LIMITS.description_chars)
        regions = self.regions(data.get("regions"))
        bounds = self.bounds(data.get("bounds"), regions)
        self.check_overlaps(regions)
        by_id = {region.id: region for region in regions}
        doors = self.doors(data.get("connections"), regions, by_id)
        forbidden = self.forbidden(data.get("forbidden", []), by_id)
        start_region, start_point = self.start(data.get("start"), regions, forbidden)
        grid = self.grid(data["map"]) if "map" in data else None
        world = World(name=name, description=description, bounds=bounds, regions=tuple(regions),
                      doors=doors, start_region=start_region, start_point=start_point,
                      forbidden=forbidden, source=self.where.file, warnings=(), grid=grid)
        reachable = world.reachable()
        unreachable = [r.id for r in regions if r.id not in reachable and r.id not in forbidden]
        if unreachable:
            shown = ", ".join(unreachable[:10]) + (" ..." if len(unreachable) > 10 else "")
            self.warnings.append(f"{len(unreachable)} region(s) cannot be reached from the start: {shown}")
        object.__setattr__(world, "warnings", tuple(self.warnings))
        return world

    # -- scalar fields ---------------------------------------------------------------------------
    def text(self, value: Any, path: Path, allow_empty: bool = False, limit: int | None = None) -> str:
        if not isinstance(value, str) or (not allow_empty and not value.strip()):
            raise self.fail("expected a non-empty string", path)
        limit = LIMITS.name_chars if limit is None else limit
        if len(value.strip()) > limit:
            raise self.fail(f"text is longer than the limit of {limit} characters", path)
        return value.strip()

    def number_pair(self, value: Any, path: Path) -> tuple[float, float]:
        if (not isinstance(value, list) or len(value) != 2
                or not all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in value)):
            raise self.fail(f"expected a point [x, y], got {_short(value)}", path)
        x, y = float(value[0]), float(value[1])
        if not (math.isfinite(x) and math.isfinite(y)):
            raise self.fail("coordinates must be finite numbers", path)
        return (x, y)

    def box(self, value: Any, path: Path) -> tuple[tuple[float, float], tuple[float, float]]:
        if not isinstance(value, list) or len(value) != 2:
            raise self.fail("expected a box [[xmin, ymin], [xmax, ymax]]", path)
        low = self.number_pair(value[0], (*path, 0))
        high = self.number_pair(value[1], (*path, 1))
        if not (high[0] > low[0] and high[1] > low[1]):
            raise self.fail(f"box is empty or inverted: {low} to {high} (need xmax > xmin and ymax > ymin)",
                            path)
        return low, high

    # -- regions ---------------------------------------------------------------------------------
    def regions(self, value: Any) -> list[Region]:
        if value is None:
            raise self.fail("missing required key 'regions'", ())
        if not isinstance(value, list) or not value:
            raise self.fail("'regions' must be a non-empty list", ("regions",))
        if len(value) > LIMITS.regions:
            raise self.fail(f"{len(value)} regions is more than the limit of {LIMITS.regions}", ("regions",))
        regions: list[Region] = []
        seen: dict[str, int] = {}
        self.entry_of: dict[str, Path] = {}
        for index, item in enumerate(value):
            for region in self.region(item, ("regions", index)):
                if region.id in seen:
                    raise self.fail(f"duplicate region id '{region.id}' (first used by regions[{seen[region.id]}])",
                                    ("regions", index, "id"))
                seen[region.id] = index
                self.entry_of[region.id] = ("regions", index, "shape" if "shape" in item else "parts")
                regions.append(region)
        if len(regions) > LIMITS.regions:
            raise self.fail(f"{len(regions)} regions (convex parts) is more than the limit of {LIMITS.regions}",
                            ("regions",))
        return regions

    def region(self, item: Any, path: Path) -> list[Region]:
        """The convex regions of one place entry, its main part first (it keeps the place id)."""
        if not isinstance(item, dict):
            raise self.fail("each region must be a mapping with 'id' and 'shape'", path)
        unknown = sorted(set(map(str, item)) - REGION_KEYS)
        if unknown:
            raise self.fail(f"unknown key {_short(unknown[0])} (allowed: {', '.join(sorted(REGION_KEYS))})",
                            (*path, unknown[0]))
        if "id" not in item:
            raise self.fail("region is missing 'id'", path)
        region_id = item["id"]
        if (not isinstance(region_id, str) or not REGION_ID.match(region_id) or region_id in RESERVED_IDS
                or PART_SEPARATOR in region_id):
            raise self.fail(f"bad region id {_short(region_id)}: use lowercase snake_case ([a-z][a-z0-9_]*) "
                            f"without '{PART_SEPARATOR}', not 'true', 'false' or 'xor'", (*path, "id"))
        name = self.text(item.get("name", region_id.replace("_", " ")), (*path, "name"))
        aliases = item.get("aliases", [])
        if not isinstance(aliases, list) or not all(isinstance(a, str) and a.strip() for a in aliases):
            raise self.fail("'aliases' must be a list of non-empty strings", (*path, "aliases"))
        if len(aliases) > LIMITS.aliases:
            raise self.fail(f"{len(aliases)} aliases is more than the limit of {LIMITS.aliases}", (*path, "aliases"))
        for index, alias in enumerate(aliases):
            self.text(alias, (*path, "aliases", index))
        kind = item.get("kind", "room")
        if kind not in KINDS:
            raise self.fail(f"kind must be one of {', '.join(KINDS)}, got {_short(kind)}", (*path, "kind"))
        if ("shape" in item) == ("parts" in item):
            raise self.fail(f"region '{region_id}' needs exactly one of 'shape' or 'parts'", path)
        if "shape" in item:
            polygons = self.shape(item["shape"], (*path, "shape"), split=True)
        else:
            polygons = self.parts(item["parts"], (*path, "parts"))
        attributes = self.attributes(item.get("attributes", {}), (*path, "attributes"))
        ids = [region_id] + [f"{region_id}{PART_SEPARATOR}{k}" for k in range(2, len(polygons) + 1)]
        return [Region.of_polygon(polygon, id=part_id, name=name, kind=kind, place=region_id,
                                  aliases=tuple(a.strip() for a in aliases), attributes=attributes)
                for part_id, polygon in zip(ids, polygons, strict=True)]

    def parts(self, value: Any, path: Path) -> list[Polygon]:
        if not isinstance(value, list) or not value:
            raise self.fail("'parts' must be a non-empty list of convex shapes", path)
        if len(value) > LIMITS.regions:
            raise self.fail(f"{len(value)} parts is more than the limit of {LIMITS.regions}", path)
        polygons: list[Polygon] = []
        for index, spec in enumerate(value):
            polygons += self.shape(spec, (*path, index), split=False)
        return polygons

    def attributes(self, value: Any, path: Path) -> dict[str, Any]:
        if not isinstance(value, dict):
            raise self.fail("'attributes' must be a mapping of names to values", path)
        if len(value) > LIMITS.attributes:
            raise self.fail(f"{len(value)} attributes is more than the limit of {LIMITS.attributes}", path)
        scalar = (str, int, float, bool)
        result: dict[str, Any] = {}
        for key, item in value.items():
            if any(len(str(v)) > LIMITS.name_chars for v in (key, *(item if isinstance(item, list) else [item]))):
                raise self.fail(f"attribute text is longer than the limit of {LIMITS.name_chars} characters",
                                (*path, str(key)))
            if isinstance(item, list) and all(isinstance(v, scalar) for v in item):
                result[str(key)] = tuple(item)
            elif isinstance(item, scalar):
                result[str(key)] = item
            else:
                raise self.fail("attribute values must be strings, numbers, booleans or lists of them",
                                (*path, str(key)))
        return result

    def shape(self, value: Any, path: Path, split: bool) -> list[Polygon]:
        """One convex polygon, or with `split` the convex parts of a simple non-convex polygon. A part may
        also be written as a bare box [[xmin, ymin], [xmax, ymax]] or a bare vertex list."""
        if isinstance(value, list) and len(value) == 2 and all(isinstance(v, list) for v in value) \
                and all(len(v) == 2 and not isinstance(v[0], list) for v in value):
            value = {"box": value}
        elif isinstance(value, list):
            value = {"polygon": value}
        if not isinstance(value, dict) or len(value) != 1 or next(iter(value)) not in ("box", "polygon"):
            raise self.fail("shape must be {box: [[xmin, ymin], [xmax, ymax]]} or {polygon: [[x, y], ...]}",
                            path)
        kind, spec = next(iter(value.items()))
        if kind == "box":
            (x0, y0), (x1, y1) = self.box(spec, (*path, "box"))
            return [Polygon([(x0, y0), (x1, y0), (x1, y1), (x0, y1)])]
        try:
            return [self.convex_polygon(spec, (*path, "polygon"))]
        except InputError as error:
            if not split or "not convex" not in error.message:
                raise
        return self.split_polygon(spec, (*path, "polygon"))

    def split_polygon(self, spec: list[Any], path: Path) -> list[Polygon]:
        polygon = Polygon([self.number_pair(p, (*path, i)) for i, p in enumerate(spec)])
        if not polygon.is_valid:
            raise self.fail("polygon is not convex and its edges cross (give the vertices in order around it)", path)
        return [self.convex_polygon([list(c) for c in part.exterior.coords[:-1]], path)
                for part in convex_parts(polygon)]

    def convex_polygon(self, spec: Any, path: Path) -> Polygon:
        if not isinstance(spec, list) or len(spec) < 3:
            raise self.fail("a polygon needs at least 3 vertices", path)
        if len(spec) > LIMITS.vertices:
            raise self.fail(f"{len(spec)} vertices is more than the limit of {LIMITS.vertices}", path)
        # Plain floats, not numpy: polygons are small and numpy's per-call cost dominated loading.
        points = [self.number_pair(p, (*path, i)) for i, p in enumerate(spec)]
        (x0, y0), (xn, yn) = points[0], points[-1]
        if len(points) > 3 and abs(x0 - xn) <= 1e-8 + 1e-5 * abs(xn) and abs(y0 - yn) <= 1e-8 + 1e-5 * abs(yn):
            points = points[:-1]
        count = len(points)
        edges = [(points[(i + 1) % count][0] - x, points[(i + 1) % count][1] - y) for i, (x, y) in enumerate(points)]
        if any(math.hypot(ex, ey) < LENGTH_EPS for ex, ey in edges):
            raise self.fail("polygon has repeated consecutive vertices", path)
        following = edges[1:] + edges[:1]
        cross = [ax * by - ay * bx for (ax, ay), (bx, by) in zip(edges, following, strict=True)]
        scale = max(abs(v) for point in points for v in point) + 1.0
        straight = 1e-12 * scale * scale
        turns = [c for c in cross if abs(c) > straight]
        if len(turns) < 3:
            raise self.fail("polygon is degenerate (zero area)", path)
        kept = [points[(i + 1) % count] for i in range(count) if abs(cross[i]) > straight]
        polygon = Polygon(kept)
        if not (all(t > 0 for t in turns) or all(t < 0 for t in turns)) or not polygon.is_valid:
            raise self.fail("polygon is not convex (give it as a region's 'shape' to split it, not as a part)",
                            path)
        if polygon.area <= AREA_EPS:
            raise self.fail("polygon is degenerate (zero area)", path)
        winding = sum(math.atan2(c, ax * bx + ay * by)
                      for c, (ax, ay), (bx, by) in zip(cross, edges, following, strict=True))
        if abs(abs(winding) - 2 * math.pi) > 1e-6:
            raise self.fail("polygon is not convex: its boundary winds around more than once", path)
        return polygon if turns[0] > 0 else Polygon(kept[::-1])

    # -- relations between regions --------------------------------------------------------------
    def bounds(self, value: Any, regions: list[Region]) -> tuple[tuple[float, float], tuple[float, float]]:
        if value is None:
            xs = np.vstack([r.vertices for r in regions])
            return (float(xs[:, 0].min()), float(xs[:, 1].min())), (float(xs[:, 0].max()), float(xs[:, 1].max()))
        low, high = self.box(value, ("bounds",))
        frame = Polygon([low, (high[0], low[1]), high, (low[0], high[1])]).buffer(LENGTH_EPS)
        outside = np.flatnonzero(~shapely.contains(frame, np.array([r.polygon for r in regions], dtype=object)))
        if outside.size:
            index = int(outside[0])
            raise self.fail(f"region '{regions[index].place}' extends outside the bounds {list(low)} to "
                            f"{list(high)}", self.entry_of[regions[index].id])
        return low, high

    def touching_pairs(self, regions: list[Region]) -> np.ndarray:
        """Index pairs (i < j, sorted) of regions whose closed shapes meet: one bulk spatial-index query."""
        if self._pairs is None:
            tree = STRtree([r.polygon for r in regions])
            found = tree.query([r.polygon for r in regions], predicate="intersects").T
            found = found[found[:, 0] < found[:, 1]]
            self._pairs = found[np.lexsort((found[:, 1], found[:, 0]))]
        return self._pairs

    def check_overlaps(self, regions: list[Region]) -> None:
        pairs = self.touching_pairs(regions)
        polygons = np.array([r.polygon for r in regions], dtype=object)
        inside = shapely.relate_pattern(polygons[pairs[:, 0]], polygons[pairs[:, 1]], "T********")
        for index, other in pairs[inside]:
            region = regions[int(index)]
            overlap = region.polygon.intersection(regions[other].polygon).area
            if overlap > AREA_EPS * max(1.0, min(region.polygon.area, regions[other].polygon.area)):
                raise self.fail(f"region '{regions[other].place}' overlaps region '{region.place}' "
                                f"({overlap:.3g} m^2); regions must not overlap",
                                self.entry_of[regions[other].id])

    def doors(self, value: Any, regions: list[Region], by_id: dict[str, Region]) -> dict[frozenset[str], Door]:
        doors: dict[frozenset[str], Door] = {}
        if value is None:
            pairs = [(regions[int(i)], regions[int(j)]) for i, j in self.touching_pairs(regions)]
            for door in _doors(pairs):
                if door is not None:
                    doors[frozenset(door.regions)] = door
            between = [pair for pair in doors if len({by_id[r].place for r in pair}) == 2]
            if between and "map" not in self.data:
                count = len(between)
                shown = ", ".join("-".join(sorted(pair)) for pair in between[:5]) + (" ..." if count > 5 else "")
                self.warnings.append(f"no 'connections' given: {count} connection{'s' * (count != 1)} inferred from "
                                     f"shared edges ({shown}), so every shared edge is a doorway; list "
                                     "'connections' to say which are doors")
            return doors
        if not isinstance(value, list):
            raise self.fail("'connections' must be a list of [region, region] pairs", ("connections",))
        if len(value) > LIMITS.connections:
            raise self.fail(f"{len(value)} connections is more than the limit of {LIMITS.connections}",
                            ("connections",))
        pairs: list[tuple[Region, Region]] = []
        for index, pair in enumerate(value):
            path: Path = ("connections", index)
            if not isinstance(pair, list) or len(pair) != 2 or not all(isinstance(p, str) for p in pair):
                raise self.fail(f"a connection is a pair of region ids, got {_short(pair)}", path)
            for side, region_id in enumerate(pair):
                if region_id not in by_id:
                    raise self.fail(f"unknown region {_short(region_id)} in connection", (*path, side))
            if by_id[pair[0]].place == by_id[pair[1]].place:
                raise self.fail(f"region {_short(pair[0])} is connected to itself", path)
            pairs.append((by_id[pair[0]], by_id[pair[1]]))
        # A connection joins two places: every pair of their parts that shares an edge gets a door, and the
        # parts of one place always connect.
        wanted = {frozenset((a.place, b.place)): index for index, (a, b) in enumerate(pairs)}
        candidates = [(regions[int(i)], regions[int(j)]) for i, j in self.touching_pairs(regions)]
        candidates = [(a, b) for a, b in candidates
                      if a.place == b.place or frozenset((a.place, b.place)) in wanted]
        found: set[frozenset[str]] = set()
        for door in _doors(candidates):
            if door is not None:
                doors[frozenset(door.regions)] = door
                found.add(frozenset(by_id[r].place for r in door.regions))
        for places, index in wanted.items():
            if places not in found:
                a, b = pairs[index][0].id, pairs[index][1].id
                raise self.fail(f"regions '{a}' and '{b}' do not share an edge, so they cannot be connected",
                                ("connections", index))
        return doors

    def forbidden(self, value: Any, by_id: dict[str, Region]) -> frozenset[str]:
        if not isinstance(value, list) or not all(isinstance(v, str) for v in value):
            raise self.fail("'forbidden' must be a list of region ids", ("forbidden",))
        for index, region_id in enumerate(value):
            if region_id not in by_id:
                raise self.fail(f"unknown region {_short(region_id)} in forbidden", ("forbidden", index))
        places = {by_id[region_id].place for region_id in value}
        return frozenset(r.id for r in by_id.values() if r.place in places)

    def start(self, value: Any, regions: list[Region], forbidden: frozenset[str]) -> tuple[str, tuple[float, float]]:
        if value is None:
            first = next((r for r in regions if r.id not in forbidden), None)
            if first is None:
                raise self.fail("every region is forbidden, so the robot has nowhere to start", ("forbidden",))
            self.warnings.append(f"no 'start' given; starting in '{first.id}'")
            return first.id, first.center
        if isinstance(value, str):
            region = next((r for r in regions if r.id == value), None)
            if region is None:
                raise self.fail(f"unknown start region {_short(value)}", ("start",))
            point = region.center
        else:
            point = self.number_pair(value, ("start",))
            region = next((r for r in regions if r.contains(point)), None) if len(regions) < 64 else \
                next((regions[int(i)] for i in STRtree([r.polygon for r in regions]).query(
                    Point(point), predicate="intersects")), None)
            if region is None:
                raise self.fail(f"start {list(point)} is outside every region", ("start",))
        if region.id in forbidden:
            raise self.fail(f"the start region '{region.place}' is forbidden", ("start",))
        return region.id, point

    def grid(self, value: Any) -> MapGrid:
        """The `map` entry of an imported world: where its occupancy grid is and the grid's geometry."""
        if not isinstance(value, dict) or set(map(str, value)) != MAP_KEYS:
            raise self.fail(f"'map' must be a mapping with exactly {', '.join(sorted(MAP_KEYS))}", ("map",))
        size = value["size"]
        if (not isinstance(size, list) or len(size) != 2
                or not all(isinstance(v, int) and not isinstance(v, bool) and v > 0 for v in size)):
            raise self.fail("expected [width, height] in cells", ("map", "size"))
        resolution, radius = value["resolution"], value["robot_radius"]
        if not isinstance(resolution, (int, float)) or isinstance(resolution, bool) or not resolution > 0:
            raise self.fail("expected a positive number of metres per cell", ("map", "resolution"))
        if not isinstance(radius, (int, float)) or isinstance(radius, bool) or not radius >= 0:
            raise self.fail("expected a non-negative number of metres", ("map", "robot_radius"))
        return MapGrid(yaml=self.text(value["yaml"], ("map", "yaml"), limit=LIMITS.description_chars),
                       resolution=float(resolution), origin=self.number_pair(value["origin"], ("map", "origin")),
                       size=(int(size[0]), int(size[1])), robot_radius=float(radius))


def _short(value: Any) -> str:
    """A value quoted in an error message, cut to a readable length."""
    return reprlib.repr(value)


def _doors(pairs: list[tuple[Region, Region]]) -> list[Door | None]:
    """`_door` of each pair, vectorised: two convex regions that touch without overlapping meet in one
    segment, which one bulk shapely intersection finds; other results (slivers within the overlap
    tolerance) take the general path."""
    if not pairs:
        return []
    shared = shapely.intersection(np.array([a.polygon for a, _ in pairs], dtype=object),
                                  np.array([b.polygon for _, b in pairs], dtype=object))
    kinds = shapely.get_type_id(shared)
    lines = np.flatnonzero(kinds == shapely.GeometryType.LINESTRING)
    coords, owner = shapely.get_coordinates(shared[lines], return_index=True)
    starts = np.searchsorted(owner, np.arange(len(lines)))
    ends = np.searchsorted(owner, np.arange(len(lines)), side="right") - 1
    segments = np.hstack([coords[starts], coords[ends]]) if len(lines) else np.empty((0, 4))
    long_enough = np.hypot(segments[:, 2] - segments[:, 0], segments[:, 3] - segments[:, 1]) > LENGTH_EPS
    result: list[Door | None] = [None] * len(pairs)
    for index, segment, keep in zip(lines.tolist(), segments.tolist(), long_enough.tolist(), strict=True):
        if keep:
            ids = sorted((pairs[index][0].id, pairs[index][1].id))
            result[index] = Door(regions=(ids[0], ids[1]), segment=((segment[0], segment[1]),
                                                                    (segment[2], segment[3])))
    others = (kinds != shapely.GeometryType.LINESTRING) & (kinds != shapely.GeometryType.POINT) \
        & ~shapely.is_empty(shared)
    for index in np.flatnonzero(others).tolist():
        result[index] = _door(*pairs[index])
    return result


def _door(a: Region, b: Region) -> Door | None:
    """The longest straight piece of the boundary two regions share, if it has positive length."""
    shared: BaseGeometry = a.polygon.boundary.intersection(b.polygon.boundary)
    pieces: list[LineString] = []
    if isinstance(shared, LineString):
        pieces = [shared]
    elif isinstance(shared, MultiLineString):
        merged = linemerge(shared)
        pieces = [merged] if isinstance(merged, LineString) else list(merged.geoms)
    elif hasattr(shared, "geoms"):
        pieces = [g for g in shared.geoms if isinstance(g, LineString)]
    pieces = [p for p in pieces if p.length > LENGTH_EPS]
    if not pieces:
        return None
    longest = max(pieces, key=lambda p: p.length)
    coords = list(longest.coords)
    first, last = coords[0], coords[-1]
    ids = tuple(sorted((a.id, b.id)))
    return Door(regions=(ids[0], ids[1]), segment=((float(first[0]), float(first[1])),
                                                   (float(last[0]), float(last[1]))))
