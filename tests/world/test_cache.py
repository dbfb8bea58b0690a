"""The on-disk world cache: a second load of the same text is read back, anything else is built again."""

from __future__ import annotations

from pathlib import Path

import pytest

import clarinav.world.cache as cache
from clarinav.world import world_from_yaml

TEXT = ("name: cached\nregions:\n  - id: a\n    shape: {box: [[0, 0], [1, 1]]}\n"
        "  - id: b\n    shape: {box: [[1, 0], [2, 1]]}\n")


@pytest.fixture
def directory(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Path:
    monkeypatch.setenv(cache.CACHE_ENV, str(tmp_path))
    monkeypatch.setattr(cache, "MIN_CHARS", 0)
    return tmp_path / "worlds"


def test_a_world_is_built_once_and_read_back(directory: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    first = world_from_yaml(TEXT, "a.yaml")
    [entry] = directory.glob("*.pickle")
    monkeypatch.setattr("clarinav.world.validate._Builder.build", lambda self: pytest.fail("built again"))
    again = world_from_yaml(TEXT, "a.yaml")
    assert again.ids == first.ids and set(again.doors) == set(first.doors) and again.warnings == first.warnings
    assert entry.exists()


def test_other_text_or_source_is_built_again_and_a_broken_entry_is_replaced(directory: Path) -> None:
    world_from_yaml(TEXT, "a.yaml")
    world_from_yaml(TEXT, "b.yaml")
    assert world_from_yaml(TEXT.replace("cached", "other")).name == "other"
    assert len(list(directory.glob("*.pickle"))) == 3
    for entry in directory.glob("*.pickle"):
        entry.write_bytes(b"not a pickle")
    assert world_from_yaml(TEXT, "a.yaml").name == "cached"


def test_errors_are_not_cached(directory: Path) -> None:
    from clarinav.errors import InputError

    with pytest.raises(InputError):
        world_from_yaml(TEXT.replace("id: b", "id: a"), "a.yaml")
    assert not list(directory.glob("*.pickle"))
