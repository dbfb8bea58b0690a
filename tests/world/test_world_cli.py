"""`clarinav world show|plot`: output, JSON shape and exit codes."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from clarinav.cli.main import main

PAPER = str(Path(__file__).resolve().parents[2] / "worlds" / "paper.yaml")


def test_show_prints_summary(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["world", "show", PAPER]) == 0
    out = capsys.readouterr().out
    assert "world paper: 5 regions, 4 connections" in out
    assert "red_room" in out and "start: start_area" in out


def test_show_json_round_trips(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["world", "show", PAPER, "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert {r["id"] for r in data["regions"]} == {"hall", "start_area", "red_room", "green_room", "blue_room"}
    assert ["hall", "red_room"] in data["connections"]


def test_plot_writes_png(tmp_path: Path) -> None:
    out = tmp_path / "map.png"
    assert main(["world", "plot", PAPER, "-o", str(out)]) == 0
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_bad_world_is_one_line_exit_2(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    bad = tmp_path / "bad.yaml"
    bad.write_text("regions:\n  - id: A\n    shape: {box: [[0, 0], [1, 1]]}\n")
    assert main(["world", "show", str(bad)]) == 2
    err = capsys.readouterr().err.strip()
    assert err.count("\n") == 0
    assert "line 2" in err and "bad region id" in err


def test_plot_rejects_unknown_format(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["world", "plot", PAPER, "-o", "map.gif"]) == 2
    assert ".png or .svg" in capsys.readouterr().err
