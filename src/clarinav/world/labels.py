"""The labels file of an imported map: which places a map has, what people call them, where the robot starts.

Shape (see docs/robot.md)::

    name: small_house
    start: [0.0, 2.5]            # map-frame metres, or a place id
    robot_radius: 0.2            # optional; --robot-radius overrides it
    door_width: 1.1              # optional: passages narrower than this (metres) bound grown places
    places:
      - id: kitchen
        name: kitchen
        aliases: [cooking area]
        attributes: {floor: 1}
        polygon: [[x, y], ...]   # its area in the map frame, may be non-convex; or
      - id: bedroom
        point: [x, y]            # a point inside it: the place grows from it up to the doors
    forbidden: [server_room]

Every error names the file, line and field.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
from shapely.geometry import Polygon

from clarinav.errors import InputError
from clarinav.world.model import PART_SEPARATOR
from clarinav.world.yaml_source import Path as FieldPath
from clarinav.world.yaml_source import SourceMap, load_yaml

PLACE_ID = re.compile(r"^[a-z][a-z0-9_]*$")
RESERVED = frozenset({"true", "false", "xor"})
LABEL_KEYS = {"name", "description", "start", "robot_radius", "door_width", "places", "forbidden"}
PLACE_KEYS = {"id", "name", "aliases", "kind", "attributes", "polygon", "point"}
KINDS = ("room", "free")


@dataclass(frozen=True)
class PlaceLabel:
    """One labelled place: its words, and either its area (`polygon`) or a `point` to grow it from."""

    id: str
    name: str
    kind: str = "room"
    aliases: tuple[str, ...] = ()
    attributes: dict[str, Any] = field(default_factory=dict)
    polygon: Polygon | None = None
    point: tuple[float, float] | None = None
    index: int = 0                       # position in the file's `places` list, for error messages


@dataclass(frozen=True)
class Labels:
    name: str
    places: tuple[PlaceLabel, ...]
    start: str | tuple[float, float] | None = None
    forbidden: tuple[str, ...] = ()
    description: str = ""
    robot_radius: float | None = None
    door_width: float | None = None
    where: SourceMap = field(default_factory=lambda: SourceMap(None, {}))

    def fail(self, message: str, path: FieldPath) -> InputError:
        """An InputError located at `path` of the labels file."""
        return InputError(message, self.where.locate(path))


def load_labels(path: str | Path) -> Labels:
    """Read and validate a labels file."""
    file = str(path)
    try:
        text = Path(path).read_text(encoding="utf-8")
    except FileNotFoundError:
        raise InputError(f"labels file not found: {file}") from None
    except (OSError, UnicodeDecodeError) as exc:
        raise InputError(f"cannot read labels file {file}: {exc}") from None
    data, where = load_yaml(text, file=file)
    return labels_from_data(data, where, default_name=Path(path).stem)


def labels_from_data(data: Any, where: SourceMap, default_name: str = "map") -> Labels:
    def fail(message: str, path: FieldPath) -> InputError:
        return InputError(message, where.locate(path))

    if not isinstance(data, dict):
        raise fail("a labels file must be a YAML mapping with at least 'places'", ())
    unknown = sorted(set(map(str, data)) - LABEL_KEYS)
    if unknown:
        raise fail(f"unknown key '{unknown[0]}' (allowed: {', '.join(sorted(LABEL_KEYS))})", (unknown[0],))
    name = data.get("name", default_name)
    if not isinstance(name, str) or not name.strip():
        raise fail("expected a non-empty string", ("name",))
    description = data.get("description", "")
    if not isinstance(description, str):
        raise fail("expected a string", ("description",))
    places_data = data.get("places")
    if not isinstance(places_data, list) or not places_data:
        raise fail("'places' must be a non-empty list of places", ("places",))
    places: list[PlaceLabel] = []
    seen: dict[str, int] = {}
    for index, item in enumerate(places_data):
        place = _place(item, ("places", index), fail, index)
        if place.id in seen:
            raise fail(f"duplicate place id '{place.id}' (first used by places[{seen[place.id]}])",
                       ("places", index, "id"))
        seen[place.id] = index
        places.append(place)
    forbidden = data.get("forbidden", [])
    if not isinstance(forbidden, list) or not all(isinstance(f, str) for f in forbidden):
        raise fail("'forbidden' must be a list of place ids", ("forbidden",))
    for index, place_id in enumerate(forbidden):
        if place_id not in seen:
            raise fail(f"unknown place '{place_id}' in forbidden (known: {', '.join(seen)})", ("forbidden", index))
    start = data.get("start")
    if isinstance(start, str):
        if start not in seen:
            raise fail(f"unknown start place '{start}' (known: {', '.join(seen)})", ("start",))
        if start in forbidden:
            raise fail(f"the start place '{start}' is forbidden", ("start",))
    elif start is not None:
        start = _pair(start, ("start",), fail)
    return Labels(name=name.strip(), places=tuple(places), start=start, forbidden=tuple(forbidden),
                  description=description.strip(),
                  robot_radius=_length(data.get("robot_radius"), ("robot_radius",), fail, allow_zero=True),
                  door_width=_length(data.get("door_width"), ("door_width",), fail), where=where)


def _place(item: Any, path: FieldPath, fail: Any, index: int) -> PlaceLabel:
    if not isinstance(item, dict):
        raise fail("each place must be a mapping with 'id' and 'polygon' or 'point'", path)
    unknown = sorted(set(map(str, item)) - PLACE_KEYS)
    if unknown:
        raise fail(f"unknown key '{unknown[0]}' (allowed: {', '.join(sorted(PLACE_KEYS))})", (*path, unknown[0]))
    place_id = item.get("id")
    if (not isinstance(place_id, str) or not PLACE_ID.match(place_id) or place_id in RESERVED
            or PART_SEPARATOR in place_id):
        raise fail(f"bad place id {place_id!r}: use lowercase snake_case ([a-z][a-z0-9_]*) without "
                   f"'{PART_SEPARATOR}', not 'true', 'false' or 'xor'", (*path, "id"))
    name = item.get("name", place_id.replace("_", " "))
    if not isinstance(name, str) or not name.strip():
        raise fail("expected a non-empty string", (*path, "name"))
    aliases = item.get("aliases", [])
    if not isinstance(aliases, list) or not all(isinstance(a, str) and a.strip() for a in aliases):
        raise fail("'aliases' must be a list of non-empty strings", (*path, "aliases"))
    kind = item.get("kind", "room")
    if kind not in KINDS:
        raise fail(f"kind must be one of {', '.join(KINDS)}, got {kind!r}", (*path, "kind"))
    attributes = item.get("attributes", {})
    if not isinstance(attributes, dict):
        raise fail("'attributes' must be a mapping of names to values", (*path, "attributes"))
    scalar = (str, int, float, bool)
    for key, value in attributes.items():
        if not (isinstance(value, scalar) or (isinstance(value, list) and all(isinstance(v, scalar) for v in value))):
            raise fail("attribute values must be strings, numbers, booleans or lists of them",
                       (*path, "attributes", str(key)))
    if ("polygon" in item) == ("point" in item):
        raise fail(f"place '{place_id}' needs exactly one of 'polygon' (its area) or 'point' (a point inside it)",
                   path)
    polygon = point = None
    if "point" in item:
        point = _pair(item["point"], (*path, "point"), fail)
    else:
        spec = item["polygon"]
        if not isinstance(spec, list) or len(spec) < 3:
            raise fail("a polygon needs at least 3 vertices [[x, y], ...]", (*path, "polygon"))
        polygon = Polygon([_pair(p, (*path, "polygon", i), fail) for i, p in enumerate(spec)])
        if not polygon.is_valid or polygon.area <= 0:
            raise fail("polygon is degenerate or its edges cross (give the vertices in order around it)",
                       (*path, "polygon"))
    return PlaceLabel(id=place_id, name=name.strip(), kind=kind, aliases=tuple(a.strip() for a in aliases),
                      attributes=dict(attributes), polygon=polygon, point=point, index=index)


def _pair(value: Any, path: FieldPath, fail: Any) -> tuple[float, float]:
    if (not isinstance(value, list) or len(value) != 2
            or not all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in value)
            or not all(np.isfinite(v) for v in value)):
        raise fail(f"expected a map-frame point [x, y] in metres, got {value!r}", path)
    return float(value[0]), float(value[1])


def _length(value: Any, path: FieldPath, fail: Any, allow_zero: bool = False) -> float | None:
    if value is None:
        return None
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not np.isfinite(value) \
            or value < 0 or (value == 0 and not allow_zero):
        raise fail(f"expected a {'non-negative' if allow_zero else 'positive'} length in metres, got {value!r}",
                   path)
    return float(value)
