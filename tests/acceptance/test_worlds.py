"""`clarinav world show/plot` on new maps, and the loader's error messages on broken ones."""

from __future__ import annotations

import json

import pytest

from clarinav.world import load_world

from .conftest import BROKEN, cli, world

NEW_WORLDS = ["warehouse", "university", "apartment"]


@pytest.mark.parametrize("name", NEW_WORLDS)
def test_show_summarises_every_region(name):
    run = cli("world", "show", world(name))
    assert run.code == 0, run.err
    loaded = load_world(world(name))
    for region in loaded.regions:
        assert region.id in run.out
    for forbidden in loaded.forbidden:
        assert forbidden in run.out


@pytest.mark.parametrize("name", NEW_WORLDS)
def test_show_json_is_one_object_with_the_regions(name):
    run = cli("world", "show", "--json", world(name))
    assert run.code == 0, run.err
    lines = [line for line in run.out.splitlines() if line.strip()]
    assert len(lines) == 1
    data = json.loads(lines[0])
    text = json.dumps(data)
    for region in load_world(world(name)).regions:
        assert region.id in text


@pytest.mark.parametrize("name", NEW_WORLDS)
@pytest.mark.parametrize("suffix", ["png", "svg"])
def test_plot_writes_an_image(name, suffix, tmp_path):
    out = tmp_path / f"{name}.{suffix}"
    run = cli("world", "plot", world(name), "-o", str(out))
    assert run.code == 0, run.err
    data = out.read_bytes()
    assert len(data) > 1000
    if suffix == "png":
        assert data.startswith(b"\x89PNG")
    else:
        assert b"<svg" in data[:2000]


def test_unreachable_region_is_a_warning_not_an_error():
    loaded = load_world(world("warehouse"))
    assert any("blast_freezer" in w for w in loaded.warnings)
    run = cli("world", "show", world("warehouse"))
    assert run.code == 0


def test_polygon_region_and_connections_load_as_written():
    apartment = load_world(world("apartment"))
    assert apartment.connected("study", "bathroom")
    assert not apartment.connected("hallway", "bathroom")
    assert apartment.region_at((1.5, 7.0)).id == "kitchen"
    assert apartment.region("kitchen").polygon.area == pytest.approx(17.5)
    assert apartment.forbidden == frozenset({"balcony"})
    assert apartment.start_region == "entryway"


# file, line the error must name, field (or words) it must name
BROKEN_CASES = [
    ("overlap.yaml", 6, "regions[1].shape"),
    ("unknown_key.yaml", 7, "colour"),
    ("bad_id.yaml", 5, "regions[1].id"),
    ("nonconvex.yaml", 6, "regions[1].shape"),
    ("far_connection.yaml", 11, "connections[1]"),
    ("start_outside.yaml", 2, "start"),
    ("duplicate_id.yaml", 7, "regions[2].id"),
    ("unknown_forbidden.yaml", 7, "forbidden"),
    ("bad_yaml.yaml", None, "YAML"),
    ("degenerate.yaml", 6, "regions[1].shape"),
    ("bad_kind.yaml", 6, "regions[1].kind"),
]


@pytest.mark.parametrize(("file", "line", "field"), BROKEN_CASES)
@pytest.mark.parametrize("command", [("world", "show"), ("world", "plot")])
def test_broken_world_is_one_line_naming_file_line_and_field(file, line, field, command, tmp_path):
    path = str(BROKEN / file)
    args = [*command, path] + (["-o", str(tmp_path / "x.png")] if command[1] == "plot" else [])
    run = cli(*args)
    assert run.code == 2
    errors = run.error_lines()
    assert len(errors) == 1, run.err
    assert file in errors[0]
    assert field in errors[0]
    if line is not None:
        assert f"line {line}" in errors[0]
    assert "Traceback" not in run.err


@pytest.mark.parametrize("command", ["plan", "analyze", "translate"])
def test_every_command_reports_a_broken_world_the_same_way(command):
    path = str(BROKEN / "overlap.yaml")
    extra = {"plan": ["--ltl", "F dock"], "analyze": ["go to the dock"], "translate": ["go to the dock"]}
    run = cli(command, "--world", path, *extra[command])
    assert run.code == 2
    errors = run.error_lines()
    assert len(errors) == 1, run.err
    assert "overlap.yaml" in errors[0] and "line 6" in errors[0]


def test_missing_world_file_is_exit_2():
    run = cli("world", "show", str(BROKEN / "no_such_world.yaml"))
    assert run.code == 2
    assert "no_such_world.yaml" in run.err
