"""Fixtures for the importer tests: the drawn house (map + labels) and the shared Nav2 maps."""

from __future__ import annotations

import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).parent))

from drawn_maps import save_house  # noqa: E402



@pytest.fixture(scope="session")
def house_files(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, Path]:
    return save_house(tmp_path_factory.mktemp("house"))


@pytest.fixture(scope="session")
def house_world(house_files: tuple[Path, Path], tmp_path_factory: pytest.TempPathFactory):
    from clarinav.world import load_world
    from clarinav.world.importer import import_map, world_yaml

    map_path, labels = house_files
    out = map_path.parent / "house_world.yaml"
    out.write_text(world_yaml(import_map(map_path, labels, out_path=out).data), encoding="utf-8")
    return load_world(out)
