"""Regions keep plain vertices: their shapely and NumPy geometry is made on demand, equals what it was made
from, and never travels in the world cache, so reading a cached map imports neither library."""

from __future__ import annotations

import json
import math
import os
import pickle
import subprocess
import sys
from pathlib import Path

import numpy as np
import yaml
from hypothesis import given, settings
from hypothesis import strategies as st
from shapely.geometry import Polygon
from shapely.geometry.polygon import orient

from clarinav.world import grid_world, load_world
from clarinav.world.model import Region

WORLDS = Path(__file__).resolve().parents[2] / "worlds"
HEAVY = ("numpy", "shapely", "yaml", "scipy", "pydrake", "matplotlib", "sklearn")


@settings(max_examples=200, deadline=None)
@given(st.lists(st.floats(0.0, 2 * math.pi), min_size=3, max_size=12, unique=True),
       st.floats(-1e3, 1e3), st.floats(-1e3, 1e3), st.floats(1e-2, 1e2))
def test_centre_and_area_are_shapelys(angles: list[float], cx: float, cy: float, radius: float) -> None:
    polygon = orient(Polygon([(cx + radius * math.cos(a), cy + radius * math.sin(a)) for a in sorted(angles)]))
    vertices = polygon.exterior.coords[:-1]
    if not polygon.is_valid or polygon.area < 1e-6 or len(set(vertices)) < len(vertices):
        return  # a ring that repeats a vertex (angles 0 and 2 pi) is no polygon a world file holds
    region = Region(id="a", name="a", coords=tuple(polygon.exterior.coords[:-1]))
    assert region.center == (polygon.centroid.x, polygon.centroid.y)
    assert region.area == polygon.area
    assert region.polygon.equals_exact(polygon, 0.0)


def test_the_map_wide_halfspaces_are_each_regions_own() -> None:
    for world in [load_world(path) for path in sorted(WORLDS.glob("*.yaml"))] + [grid_world(3, 4)]:
        normals, offsets = world.halfspace_table
        for index, region in enumerate(world.regions):
            fresh = Region(id=region.id, name=region.name, coords=region.coords)
            a, b = fresh.halfspaces
            count = len(region.coords)
            assert np.array_equal(normals[index, :count], a) and np.array_equal(offsets[index, :count], b)
            assert np.all(offsets[index, count:] >= 1e300) and not np.any(normals[index, count:])
            assert np.array_equal(region.halfspaces[0], a) and np.array_equal(region.halfspaces[1], b)


def test_a_pickled_world_holds_no_geometry_objects() -> None:
    world = load_world(WORLDS / "house.yaml")
    world.halfspace_table, world.places[0].polygon, world.regions[0].vertices   # noqa: B018 - fill the caches
    again = pickle.loads(pickle.dumps(world))
    assert all(not ({"polygon", "vertices", "halfspaces"} & set(vars(region))) for region in again.regions)
    assert "halfspace_table" not in vars(again) and all("polygon" not in vars(place) for place in again.places)
    assert again.to_dict() == world.to_dict()
    assert again.region(world.ids[1]).polygon.equals_exact(world.region(world.ids[1]).polygon, 0.0)


def test_world_show_of_a_cached_world_imports_no_geometry_or_planning_library(tmp_path: Path) -> None:
    data = grid_world(20, 20).to_dict()
    path = tmp_path / "grid.yaml"
    path.write_text(yaml.safe_dump(data, sort_keys=False), encoding="utf-8")
    assert path.stat().st_size > 32_768   # large enough for the world cache
    probe = ("import sys, contextlib, io\nfrom clarinav.cli.main import main\n"
             "with contextlib.redirect_stdout(io.StringIO()):\n"
             f"    main(['world', 'show', {str(path)!r}])\n"
             f"print(__import__('json').dumps([m for m in {HEAVY!r} if m in sys.modules]))\n")
    env = {**os.environ, "CLARINAV_CACHE_DIR": str(tmp_path / "cache")}
    runs = [subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True, env=env, check=True)
            for _ in range(2)]
    assert "numpy" in json.loads(runs[0].stdout)        # first sight: validated (shapely, NumPy, PyYAML)
    assert json.loads(runs[1].stdout) == []             # cached: none of them
