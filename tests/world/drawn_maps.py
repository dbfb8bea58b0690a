"""Indoor maps drawn with numpy for the importer tests: rooms, walls and doors, written as map_server files."""

from __future__ import annotations

from pathlib import Path

import numpy as np
from PIL import Image

RESOLUTION = 0.05
WALL = 0.1          # metres


class Drawing:
    """A width x height metre map, origin (ox, oy); everything starts unknown, rooms are carved free."""

    def __init__(self, width: float, height: float, origin: tuple[float, float] = (0.0, 0.0),
                 resolution: float = RESOLUTION) -> None:
        self.resolution = resolution
        self.origin = origin
        self.pixels = np.full((round(height / resolution), round(width / resolution)), 205, dtype=np.uint8)

    def _window(self, x0: float, y0: float, x1: float, y1: float) -> tuple[slice, slice]:
        ox, oy = self.origin
        h = self.pixels.shape[0]
        c0, c1 = round((x0 - ox) / self.resolution), round((x1 - ox) / self.resolution)
        r0, r1 = h - round((y1 - oy) / self.resolution), h - round((y0 - oy) / self.resolution)
        return slice(max(r0, 0), max(r1, 0)), slice(max(c0, 0), max(c1, 0))

    def fill(self, x0: float, y0: float, x1: float, y1: float, value: int) -> Drawing:
        self.pixels[self._window(x0, y0, x1, y1)] = value
        return self

    def room(self, x0: float, y0: float, x1: float, y1: float) -> Drawing:
        """Free floor inside, a wall all around (walls of neighbouring rooms coincide)."""
        self.fill(x0, y0, x1, y1, 0)
        return self.fill(x0 + WALL, y0 + WALL, x1 - WALL, y1 - WALL, 254)

    def free(self, x0: float, y0: float, x1: float, y1: float) -> Drawing:
        return self.fill(x0, y0, x1, y1, 254)

    def wall(self, x0: float, y0: float, x1: float, y1: float) -> Drawing:
        return self.fill(x0, y0, x1, y1, 0)

    def save(self, directory: Path, name: str, **overrides: object) -> Path:
        """Write name.pgm and name.yaml; `overrides` replace map YAML fields (None drops one)."""
        directory.mkdir(parents=True, exist_ok=True)
        Image.fromarray(self.pixels).save(directory / f"{name}.pgm")
        meta: dict[str, object] = {"image": f"{name}.pgm", "mode": "trinary", "resolution": self.resolution,
                                   "origin": [self.origin[0], self.origin[1], 0.0], "negate": 0,
                                   "occupied_thresh": 0.65, "free_thresh": 0.196}
        meta.update(overrides)
        lines = [f"{key}: {value}" for key, value in meta.items() if value is not None]
        path = directory / f"{name}.yaml"
        path.write_text("\n".join(lines) + "\n", encoding="utf-8")
        return path


def house() -> Drawing:
    """A 16 x 10 m flat: a corridor along y 4..6, an L-shaped living room, kitchen, bedroom, bathroom,
    a storeroom; 0.9 m doors."""
    d = Drawing(16.0, 10.0)
    d.room(0, 0, 16, 10)                       # outer wall, everything inside free
    d.wall(0, 4, 16, 4.1).wall(0, 5.9, 16, 6)  # corridor walls (y 4.1 .. 5.9)
    d.wall(6, 0, 6.1, 4).wall(11, 0, 11.1, 4)  # rooms below: living (0..6), kitchen (6..11), bath (11..16)
    d.wall(8, 6, 8.1, 10)                      # rooms above: bedroom (0..8), storeroom + L living (8..16)
    d.wall(12, 6, 12.1, 8).wall(12, 8, 16, 8.1)   # storeroom is 12..16 x 6..8 inside the upper right room
    d.free(2.5, 4, 3.4, 4.1)                   # door living -> corridor
    d.free(8.0, 4, 8.9, 4.1)                   # door kitchen -> corridor
    d.free(13, 4, 13.9, 4.1)                   # door bathroom -> corridor
    d.free(3, 5.9, 3.9, 6)                     # door bedroom -> corridor
    d.free(9, 5.9, 9.9, 6)                     # door study -> corridor
    d.free(12, 6.8, 12.1, 7.7)                 # door study -> storeroom
    d.free(0.0, 4.1, 0.1, 5.9)                 # the corridor's west end is open to the garden (unknown)
    d.wall(0.0, 4.1, 0.1, 5.9)
    return d


HOUSE_LABELS = """\
name: drawn_house
start: [1.0, 5.0]
places:
  - id: corridor
    name: corridor
    kind: free
    point: [7.0, 5.0]
  - id: living_room
    name: living room
    aliases: [lounge]
    point: [3.0, 2.0]
  - id: kitchen
    point: [8.5, 2.0]
    attributes: {floor: 0}
  - id: bathroom
    point: [13.5, 2.0]
  - id: bedroom
    point: [4.0, 8.0]
  - id: study
    name: study
    polygon: [[8.1, 6.0], [12.0, 6.0], [12.0, 8.0], [16.0, 8.0], [16.0, 10.0], [8.1, 10.0]]
  - id: storeroom
    point: [14.0, 7.0]
forbidden: [storeroom]
"""


def save_house(directory: Path) -> tuple[Path, Path]:
    """The drawn house map and its labels file in `directory`."""
    map_path = house().save(directory, "house")
    labels = directory / "house_labels.yaml"
    labels.write_text(HOUSE_LABELS, encoding="utf-8")
    return map_path, labels
