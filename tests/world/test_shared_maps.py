"""The Nav2 example maps import with the label files in worlds/nav2, and plans on them keep clear of the
original grid's obstacles, visit the asked places and stay out of the forbidden ones (keepout masks too)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from grid_checks import clearance_on_grid, dense
from nav2_maps import shared_map

from clarinav.planning import plan
from clarinav.world import load_world
from clarinav.world.importer import import_map, world_yaml
from clarinav.world.occupancy import OCCUPIED, load_map

LABELS = Path(__file__).resolve().parents[2] / "worlds" / "nav2"
CASES = [
    ("depot", "depot_keepout", ("charging_corner", "loading_bay"), 0.2),
    ("warehouse", "warehouse_keepout", ("charging_area", "shipping_area"), 0.2),
    ("tb3_sandbox", None, ("east_end", "north_side"), 0.1),
]


@pytest.mark.parametrize(("name", "keepout", "goals", "radius"), CASES)
def test_shared_map_imports_and_plans_safely(tmp_path: Path, name: str, keepout: str | None,
                                             goals: tuple[str, str], radius: float) -> None:
    map_path = shared_map(name)
    mask_path = shared_map(keepout) if keepout else None
    out = tmp_path / f"{name}.yaml"
    out.write_text(world_yaml(import_map(map_path, LABELS / f"{name}.labels.yaml", keepout_path=mask_path,
                                         out_path=out).data))
    world = load_world(out)
    result = plan(world, f"F ({goals[0]} & F {goals[1]})")
    assert result.satisfiable, result.reason
    points = dense(list(result.waypoints))
    assert clearance_on_grid(map_path, points) >= radius
    places = [world.place_of(r) for r in result.regions]
    first = places.index(goals[0])
    assert goals[1] in places[first:]
    assert not set(places) & world.forbidden_places
    if mask_path is not None:
        mask = load_map(mask_path)
        cells = [mask.cell_of(x, y) for x, y in points]
        assert not any(mask.data[c] == OCCUPIED for c in cells if c is not None)
    assert np.isfinite(result.cost)
