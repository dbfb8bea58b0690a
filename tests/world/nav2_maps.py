"""Where the shared Nav2 example maps are (../shared/maps next to the repository); tests skip without them."""

from __future__ import annotations

from pathlib import Path

import pytest

SHARED_MAPS = Path(__file__).resolve().parents[2] / ".." / "shared" / "maps"


def shared_map(name: str) -> Path:
    path = SHARED_MAPS / f"{name}.yaml"
    if not path.exists():
        pytest.skip(f"the shared Nav2 maps are not here ({path}); docs/robot.md says how to fetch them")
    return path
