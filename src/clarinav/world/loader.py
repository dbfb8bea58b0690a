"""Build a `World` from a file, YAML text or a dict: read it, look it up in the world cache, else validate it.

Validation (`clarinav.world.validate`: every error names the file, line and field) needs shapely, NumPy
and PyYAML, so it is imported only when a world is not in the cache: reading back a cached world costs
little more than unpickling it. The file size is capped by `clarinav.world.limits` before anything is read.
"""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path as FilePath
from typing import Any

from clarinav.errors import InputError
from clarinav.world.cache import cached_world
from clarinav.world.limits import LIMITS
from clarinav.world.model import World


def load_world(path: str | FilePath) -> World:
    """Load and validate a world YAML file."""
    file = str(path)
    try:
        if FilePath(path).stat().st_size > LIMITS.file_bytes:
            raise InputError(f"world file {file} is larger than the limit of {LIMITS.file_bytes} bytes")
        text = FilePath(path).read_text(encoding="utf-8")
    except FileNotFoundError:
        raise InputError(f"world file not found: {file}") from None
    except (OSError, UnicodeDecodeError) as exc:
        raise InputError(f"cannot read world file {file}: {exc}") from None
    return _from_text(text, file, FilePath(path).stem)


def world_from_yaml(text: str, source: str | None = None, default_name: str | None = "world") -> World:
    """Validate a world given as YAML text (for uploads); `source` names it in error messages. With
    `default_name=None` the text must give the world's `name`."""
    return _from_text(text, source, default_name)


def _from_text(text: str, source: str | None, default_name: str | None) -> World:
    def build() -> World:
        from clarinav.world.validate import build_world
        from clarinav.world.yaml_source import load_yaml

        data, source_map = load_yaml(text, file=source)
        return build_world(data, source_map, default_name)

    return cached_world(text, source, str(default_name), build)


def world_from_dict(data: Mapping[str, Any], source: str | None = None) -> World:
    """Validate a world given as plain data (the YAML contract's shape)."""
    from clarinav.world.validate import build_world
    from clarinav.world.yaml_source import SourceMap

    return build_world(dict(data), SourceMap(source, {}), "world")
