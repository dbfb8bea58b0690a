"""A plan on the drawn house, exported for Nav2 once per session."""

from __future__ import annotations

import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "world"))
sys.path.insert(0, str(Path(__file__).resolve().parent))

from drawn_maps import save_house  # noqa: E402

FORMULA = "F (kitchen & F bedroom) & G !bathroom"


@pytest.fixture(scope="session")
def house(tmp_path_factory: pytest.TempPathFactory):
    from clarinav.world import load_world
    from clarinav.world.importer import import_map, world_yaml

    map_path, labels = save_house(tmp_path_factory.mktemp("house"))
    out = map_path.parent / "world.yaml"
    out.write_text(world_yaml(import_map(map_path, labels, out_path=out).data), encoding="utf-8")
    return map_path, load_world(out)


@pytest.fixture(scope="session")
def exported(house, tmp_path_factory: pytest.TempPathFactory):
    from clarinav.planning import plan
    from clarinav.ros import export_nav2

    _, world = house
    result = plan(world, FORMULA)
    assert result.satisfiable
    directory = tmp_path_factory.mktemp("nav2")
    return world, result, export_nav2(world, result, directory, mcap=True)
