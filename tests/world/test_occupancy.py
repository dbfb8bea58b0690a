"""Reading Nav2 maps by the map_server rules, and the one-line errors for bad map files."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from drawn_maps import Drawing

from clarinav.errors import InputError
from clarinav.world.occupancy import FREE, OCCUPIED, UNKNOWN, load_map, save_map


def _strip(directory: Path, values: list[int], **meta: object) -> Path:
    drawing = Drawing(len(values) * 0.05, 0.1)
    drawing.pixels[:] = np.array(values, dtype=np.uint8)[None, :]
    return drawing.save(directory, "strip", **meta)


def test_trinary_thresholds_and_row_zero_at_the_top(tmp_path: Path) -> None:
    drawing = Drawing(0.1, 0.1)        # 2 x 2 cells
    drawing.pixels[:] = [[0, 254], [205, 254]]
    grid = load_map(drawing.save(tmp_path, "m"))
    assert grid.data.tolist() == [[OCCUPIED, FREE], [UNKNOWN, FREE]]
    assert grid.cell_of(0.025, 0.075) == (0, 0)          # top-left cell is the top of the map
    assert grid.cell_of(0.025, 0.025) == (1, 0)
    assert not grid.free[1, 0]                            # unknown is not free


def test_negate_flips_shades(tmp_path: Path) -> None:
    grid = load_map(_strip(tmp_path, [0, 254], negate=1))
    assert grid.data[0].tolist() == [FREE, OCCUPIED]


def test_scale_mode_keeps_in_between_values(tmp_path: Path) -> None:
    grid = load_map(_strip(tmp_path, [0, 128, 254], mode="scale"))
    occ = 1.0 - 128 / 255.0
    assert grid.data[0].tolist() == [OCCUPIED, round((occ - 0.196) / (0.65 - 0.196) * 100), FREE]


def test_raw_mode_reads_percentages(tmp_path: Path) -> None:
    grid = load_map(_strip(tmp_path, [0, 40, 100, 200], mode="raw"))
    assert grid.data[0].tolist() == [0, 40, 100, UNKNOWN]


def test_origin_and_resolution(tmp_path: Path) -> None:
    drawing = Drawing(1.0, 0.5, origin=(-2.0, 3.0), resolution=0.1)
    grid = load_map(drawing.save(tmp_path, "m"))
    assert grid.extent == pytest.approx((-2.0, -1.0, 3.0, 3.5))
    assert grid.cell_of(-1.95, 3.45) == (0, 0)


def test_save_map_round_trips(tmp_path: Path) -> None:
    mask = np.zeros((3, 4), dtype=bool)
    mask[0, 1] = mask[2, 3] = True
    grid = load_map(save_map(mask, tmp_path / "k.yaml", 0.05, (1.0, 2.0)))
    assert (grid.data == OCCUPIED).tolist() == mask.tolist()
    assert grid.origin == (1.0, 2.0)


@pytest.mark.parametrize(("meta", "field", "words"), [
    ({"image": "missing.pgm"}, "image", "not found"),
    ({"free_thresh": 0.7}, "free_thresh", "below occupied_thresh"),
    ({"occupied_thresh": 1.5}, "occupied_thresh", "between 0 and 1"),
    ({"origin": "[0.0, 0.0, 0.5]"}, "origin[2]", "yaw"),
    ({"resolution": 0}, "resolution", "positive"),
    ({"mode": "fancy"}, "mode", "trinary"),
    ({"resolution": None}, "resolution", "missing"),
])
def test_bad_map_files_name_file_and_field(tmp_path: Path, meta: dict, field: str, words: str) -> None:
    path = Drawing(0.5, 0.5).save(tmp_path, "bad", **meta)
    with pytest.raises(InputError) as info:
        load_map(path)
    message = str(info.value)
    assert str(path) in message and f"field '{field}'" in message and words in message


def test_missing_map_file(tmp_path: Path) -> None:
    with pytest.raises(InputError, match="map file not found"):
        load_map(tmp_path / "nope.yaml")
