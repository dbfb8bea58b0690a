"""ROS 2 / Nav2 occupancy-grid maps: read and write them by the exact `map_server` rules.

A map is a YAML file (`image` relative to it, `resolution`, `origin` [x, y, yaw] of the lower-left pixel,
`negate`, `occupied_thresh`, `free_thresh`, `mode` trinary|scale|raw) and an image whose row 0 is the top
of the map. Pixels become cell values as in nav2_map_server's `loadMapFromFile`: 0 free, 100 occupied,
-1 unknown, 1..99 for scale mode's in-between shades. Pillow decodes the image; the pixel rules are
map_server's and are written out here because no Python library implements them.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property
from pathlib import Path

import numpy as np
import yaml
from PIL import Image

from clarinav.errors import InputError, Location

FREE = 0
OCCUPIED = 100
UNKNOWN = -1
MODES = ("trinary", "scale", "raw")
REQUIRED_KEYS = ("image", "resolution", "origin", "occupied_thresh", "free_thresh")
KNOWN_KEYS = {*REQUIRED_KEYS, "negate", "mode"}


@dataclass(frozen=True, eq=False)
class OccupancyMap:
    """An occupancy grid: `data[row, col]` with row 0 at the top of the image (the map's far +y side)."""

    data: np.ndarray            # int8 cell values (0 free, 100 occupied, -1 unknown, 1..99 scale)
    resolution: float           # metres per cell
    origin: tuple[float, float]  # map-frame position of the lower-left corner of the lower-left cell
    yaml_path: Path | None = None
    free_thresh: float = 0.25
    occupied_thresh: float = 0.65

    @property
    def height(self) -> int:
        return int(self.data.shape[0])

    @property
    def width(self) -> int:
        return int(self.data.shape[1])

    @cached_property
    def free(self) -> np.ndarray:
        """Cells the robot may stand in: known and free. Unknown cells are not free."""
        return self.data == FREE

    @property
    def extent(self) -> tuple[float, float, float, float]:
        """(xmin, xmax, ymin, ymax) of the whole grid in the map frame."""
        x0, y0 = self.origin
        return (x0, x0 + self.width * self.resolution, y0, y0 + self.height * self.resolution)

    def cell_of(self, x: float, y: float) -> tuple[int, int] | None:
        """(row, col) of the cell containing map-frame point (x, y), or None outside the grid."""
        col = int(np.floor((x - self.origin[0]) / self.resolution))
        row = self.height - 1 - int(np.floor((y - self.origin[1]) / self.resolution))
        if 0 <= row < self.height and 0 <= col < self.width:
            return row, col
        return None

    def cell_centres(self) -> tuple[np.ndarray, np.ndarray]:
        """Map-frame x of each column's centre and y of each row's centre."""
        xs = self.origin[0] + (np.arange(self.width) + 0.5) * self.resolution
        ys = self.origin[1] + (self.height - np.arange(self.height) - 0.5) * self.resolution
        return xs, ys


def load_map(path: str | Path) -> OccupancyMap:
    """Read a map_server YAML and its image; InputError naming the file and field on any problem."""
    path = Path(path)
    where = str(path)
    try:
        meta = yaml.safe_load(path.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise InputError(f"map file not found: {where}") from None
    except (OSError, UnicodeDecodeError, yaml.YAMLError) as exc:
        raise InputError(f"cannot read map file {where}: {' '.join(str(exc).split())}") from None
    if not isinstance(meta, dict):
        raise InputError("a map file must be a YAML mapping (image, resolution, origin, ...)", Location(where))
    for key in REQUIRED_KEYS:
        if key not in meta:
            raise InputError(f"missing required key '{key}'", Location(where, field=key))
    unknown = sorted(set(map(str, meta)) - KNOWN_KEYS)
    if unknown:
        raise InputError(f"unknown key '{unknown[0]}' (allowed: {', '.join(sorted(KNOWN_KEYS))})",
                         Location(where, field=unknown[0]))
    resolution = _number(meta["resolution"], where, "resolution")
    if resolution <= 0:
        raise InputError(f"resolution must be positive metres per pixel, got {resolution:g}",
                         Location(where, field="resolution"))
    origin = meta["origin"]
    if not isinstance(origin, list) or len(origin) != 3:
        raise InputError("origin must be [x, y, yaw]", Location(where, field="origin"))
    x0, y0, yaw = (_number(v, where, f"origin[{i}]") for i, v in enumerate(origin))
    if abs(yaw) > 1e-9:
        raise InputError(f"origin yaw {yaw:g} is not supported: re-save the map with yaw 0 (a rotated map "
                         "frame cannot be imported)", Location(where, field="origin[2]"))
    free_thresh = _number(meta["free_thresh"], where, "free_thresh")
    occupied_thresh = _number(meta["occupied_thresh"], where, "occupied_thresh")
    for name, value in (("free_thresh", free_thresh), ("occupied_thresh", occupied_thresh)):
        if not 0.0 <= value <= 1.0:
            raise InputError(f"{name} must be between 0 and 1, got {value:g}", Location(where, field=name))
    if free_thresh >= occupied_thresh:
        raise InputError(f"free_thresh ({free_thresh:g}) must be below occupied_thresh ({occupied_thresh:g})",
                         Location(where, field="free_thresh"))
    negate = meta.get("negate", 0)
    if negate not in (0, 1, True, False):
        raise InputError(f"negate must be 0 or 1, got {negate!r}", Location(where, field="negate"))
    mode = meta.get("mode", "trinary")
    if mode not in MODES:
        raise InputError(f"mode must be one of {', '.join(MODES)}, got {mode!r}", Location(where, field="mode"))
    image = meta["image"]
    if not isinstance(image, str) or not image.strip():
        raise InputError("image must be a file name", Location(where, field="image"))
    image_path = Path(image) if Path(image).is_absolute() else path.parent / image
    data = _cells(_read_image(image_path, where), bool(negate), free_thresh, occupied_thresh, mode)
    return OccupancyMap(data=data, resolution=resolution, origin=(x0, y0), yaml_path=path,
                        free_thresh=free_thresh, occupied_thresh=occupied_thresh)


def _number(value: object, where: str, field: str) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not np.isfinite(value):
        raise InputError(f"expected a number, got {value!r}", Location(where, field=field))
    return float(value)


def _read_image(image_path: Path, where: str) -> tuple[np.ndarray, np.ndarray | None]:
    """(shade in [0, 1] averaged over colour channels, alpha in [0, 1] or None), row 0 at the top."""
    try:
        with Image.open(image_path) as img:
            img.load()
            bands = img.getbands()
            alpha = None
            if img.mode in ("I;16", "I;16B", "I", "F"):
                raw = np.asarray(img, dtype=np.float64)
                top = 65535.0 if raw.max(initial=0) > 255 else 255.0
                return raw / top, None
            if "A" in bands:
                alpha = np.asarray(img.getchannel("A"), dtype=np.float64) / 255.0
            colour = img.convert("RGB") if img.mode not in ("L", "LA", "1") else img.convert("L")
            pixels = np.asarray(colour, dtype=np.float64) / 255.0
    except FileNotFoundError:
        raise InputError(f"map image not found: {image_path}", Location(where, field="image")) from None
    except OSError as exc:
        raise InputError(f"cannot read map image {image_path}: {exc}", Location(where, field="image")) from None
    shade = pixels.mean(axis=2) if pixels.ndim == 3 else pixels
    return shade, alpha


def _cells(image: tuple[np.ndarray, np.ndarray | None], negate: bool, free_thresh: float,
           occupied_thresh: float, mode: str) -> np.ndarray:
    """map_server's per-pixel rule (nav2_map_server/src/map_io.cpp, loadMapFromFile)."""
    shade, alpha = image
    if mode == "trinary" and alpha is not None:
        # map_server averages (1 - alpha) in with the three colour channels in trinary mode.
        shade = (3.0 * shade + (1.0 - alpha)) / 4.0
    if mode == "raw":
        percent = np.round(shade * 255.0)
        return np.where((percent >= 0) & (percent <= 100), percent, UNKNOWN).astype(np.int8)
    occ = shade if negate else 1.0 - shade
    cells = np.full(shade.shape, UNKNOWN, dtype=np.int8)
    cells[occ < free_thresh] = FREE
    if mode == "scale":
        between = (occ >= free_thresh) & (occ <= occupied_thresh)
        cells[between] = np.rint((occ[between] - free_thresh) / (occupied_thresh - free_thresh) * 100.0)
    cells[occ > occupied_thresh] = OCCUPIED
    if mode == "scale" and alpha is not None:
        cells[alpha < 1.0] = UNKNOWN
    return cells


def save_map(grid: np.ndarray, yaml_path: str | Path, resolution: float, origin: tuple[float, float],
             image_name: str | None = None) -> Path:
    """Write a trinary map (`grid` True = occupied, row 0 at the top) as PGM + map_server YAML."""
    yaml_path = Path(yaml_path)
    image_name = image_name or yaml_path.with_suffix(".pgm").name
    pixels = np.where(grid, 0, 254).astype(np.uint8)
    Image.fromarray(pixels).save(yaml_path.parent / image_name)
    meta = {"image": image_name, "mode": "trinary", "resolution": float(resolution),
            "origin": [float(origin[0]), float(origin[1]), 0.0], "negate": 0,
            "occupied_thresh": 0.65, "free_thresh": 0.25}
    yaml_path.write_text(yaml.safe_dump(meta, sort_keys=False), encoding="utf-8")
    return yaml_path
