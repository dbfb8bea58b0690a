"""World loading: the example worlds load, and every kind of bad input names its file, line and field."""

from __future__ import annotations

import textwrap
from pathlib import Path

import pytest

from clarinav.errors import InputError
from clarinav.world import grid_world, load_world, world_from_dict, world_from_yaml

WORLDS = sorted((Path(__file__).resolve().parents[2] / "worlds").glob("*.yaml"))

VALID = textwrap.dedent("""\
    name: tiny
    bounds: [[0, 0], [10, 4]]
    start: a
    regions:
      - id: a
        shape: {box: [[0, 0], [4, 4]]}
      - id: hall
        kind: free
        shape: {box: [[4, 0], [6, 4]]}
      - id: b
        name: room b
        aliases: [bee]
        shape: {polygon: [[6, 0], [10, 0], [10, 4], [6, 4]]}
        attributes: {color: red}
    """)


def replace_line(text: str, old: str, new: str) -> str:
    assert old in text
    return text.replace(old, new, 1)


@pytest.mark.parametrize("path", WORLDS, ids=lambda p: p.stem)
def test_example_worlds_load_cleanly(path: Path) -> None:
    world = load_world(path)
    assert world.regions and world.start_region in world.ids
    assert world.start_region not in world.forbidden
    assert world.region(world.start_region).contains(world.start_point)
    for pair, door in world.doors.items():
        a, b = sorted(pair)
        assert world.region(a).contains(door.midpoint) and world.region(b).contains(door.midpoint)
        assert door.width > 0


def test_valid_world_adjacency_from_shared_edges() -> None:
    world = world_from_yaml(VALID, "tiny.yaml")
    assert world.neighbours("hall") == ("a", "b")
    assert not world.connected("a", "b")
    assert world.region("b").labels == ("room b", "bee")
    assert world.region("b").attributes["color"] == "red"
    assert world.door("a", "hall").midpoint == (4.0, 2.0)
    assert world.region_at((8, 1)).id == "b"
    assert world.region_at((20, 1)) is None


@pytest.mark.parametrize(
    ("old", "new", "expected", "line"),
    [
        ("name: tiny", "name: tiny\ncolour: red", "unknown key 'colour'", 2),
        ("  - id: b\n", "  - id: a\n", "duplicate region id 'a'", 10),
        ("  - id: b\n", "  - id: Bad-Id\n", "bad region id", 10),
        ("[[6, 0], [10, 0], [10, 4], [6, 4]]", "[[6, 0], [10, 4], [10, 0], [6, 4]]", "not convex", 13),
        ("[[6, 0], [10, 0], [10, 4], [6, 4]]", "[[6, 0], [8, 0], [10, 0]]", "degenerate", 13),
        ("{box: [[4, 0], [6, 4]]}", "{box: [[3, 0], [6, 4]]}", "overlaps region 'a'", 9),
        ("start: a", "start: [50, 50]", "outside every region", 3),
        ("start: a", "start: nowhere", "unknown start region", 3),
        ("kind: free", "kind: attic", "kind must be one of", 8),
        ("{box: [[0, 0], [4, 4]]}", "{box: [[0, 0], [14, 4]]}", "outside the bounds", 6),
        ("{box: [[0, 0], [4, 4]]}", "{box: [[4, 0], [0, 4]]}", "empty or inverted", 6),
    ],
)
def test_bad_worlds_name_line_and_field(old: str, new: str, expected: str, line: int) -> None:
    with pytest.raises(InputError) as info:
        world_from_yaml(replace_line(VALID, old, new), "tiny.yaml")
    message = str(info.value)
    assert expected in message
    assert message.startswith("tiny.yaml, line ")
    assert info.value.location.line == line
    assert info.value.location.field


def test_connections_must_touch_and_exist() -> None:
    with pytest.raises(InputError, match="do not share an edge"):
        world_from_yaml(VALID + "connections: [[a, b]]\n", "tiny.yaml")
    with pytest.raises(InputError, match="unknown region 'zz' in connection") as info:
        world_from_yaml(VALID + "connections: [[a, zz]]\n", "tiny.yaml")
    assert info.value.location.line == 15


def test_forbidden_start_and_unreachable_warning() -> None:
    with pytest.raises(InputError, match="start region 'a' is forbidden"):
        world_from_yaml(VALID + "forbidden: [a]\n", "tiny.yaml")
    world = world_from_yaml(VALID + "forbidden: [hall]\n", "tiny.yaml")
    assert any("cannot be reached" in w and "b" in w for w in world.warnings)


def test_yaml_syntax_error_has_position(tmp_path: Path) -> None:
    path = tmp_path / "broken.yaml"
    path.write_text("name: x\nregions: [\n")
    with pytest.raises(InputError) as info:
        load_world(path)
    assert "invalid YAML" in str(info.value) and info.value.location.line is not None


def test_missing_file_and_not_a_mapping(tmp_path: Path) -> None:
    with pytest.raises(InputError, match="not found"):
        load_world(tmp_path / "none.yaml")
    with pytest.raises(InputError, match="mapping"):
        world_from_yaml("- just\n- a list\n")


def test_round_trip_through_dict() -> None:
    world = world_from_yaml(VALID, "tiny.yaml")
    again = world_from_dict(world.to_dict())
    assert again.ids == world.ids
    assert set(again.doors) == set(world.doors)
    assert again.start_region == world.start_region


def test_grid_world_is_connected_four_ways() -> None:
    world = grid_world(3, 4)
    assert len(world.regions) == 12
    assert world.neighbours("r1_c1") == ("r0_c1", "r1_c0", "r1_c2", "r2_c1")
    assert len(world.reachable()) == 12


def test_a_non_convex_shape_becomes_one_place_of_convex_parts() -> None:
    world = world_from_yaml("""
name: l_shape
start: hall
regions:
  - id: hall
    shape: {box: [[0, 0], [2, 2]]}
  - id: lounge
    name: lounge
    aliases: [sitting room]
    shape: {polygon: [[2, 0], [6, 0], [6, 1], [3, 1], [3, 4], [2, 4]]}
forbidden: []
""", "l.yaml")
    lounge = world.place("lounge")
    assert len(lounge.parts) == 2 and lounge.main.id == "lounge"
    assert {r.id for r in lounge.parts} == {"lounge", "lounge__2"}
    assert all(r.place == "lounge" and r.name == "lounge" and r.aliases == ("sitting room",) for r in lounge.parts)
    assert lounge.polygon.area == pytest.approx(7.0)
    assert world.atoms == ("hall", "lounge")
    assert [p.id for p in world.places] == ["hall", "lounge"]
    assert world.connected("lounge", "lounge__2")
    assert world_from_dict(world.to_dict()).atoms == world.atoms


def test_explicit_parts_and_place_level_forbidden_and_connections() -> None:
    world = world_from_yaml("""
name: parts
start: a
regions:
  - id: a
    shape: {box: [[0, 0], [1, 1]]}
  - id: b
    parts: [{box: [[1, 0], [3, 1]]}, [[1, 1], [2, 3]]]
  - id: c
    shape: {box: [[2, 1], [3, 3]]}
connections: [[a, b]]
forbidden: [b]
""", "parts.yaml")
    assert world.region("b__2").place == "b"
    assert world.forbidden == {"b", "b__2"} and world.forbidden_places == {"b"}
    assert world.connected("b", "b__2")               # parts of one place always connect
    assert not world.connected("b__2", "c")           # connections are listed: c is not connected to b
    assert world.place("b__2") is world.place("b")


def test_a_part_must_be_convex() -> None:
    with pytest.raises(InputError, match="not convex"):
        world_from_yaml("""
name: bad
regions:
  - id: a
    parts: [{polygon: [[0, 0], [4, 0], [4, 1], [1, 1], [1, 4], [0, 4]]}]
""", "bad.yaml")


def test_planning_on_parts_reaches_the_place_in_any_part() -> None:
    from clarinav.planning import plan

    world = world_from_yaml("""
name: ring
start: a
regions:
  - id: a
    shape: {box: [[0, 0], [1, 1]]}
  - id: b
    parts: [{box: [[1, 0], [4, 1]]}, {box: [[3, 1], [4, 3]]}]
  - id: c
    shape: {box: [[0, 1], [3, 3]]}
""", "ring.yaml")
    result = plan(world, "F c & G !b")
    assert result.satisfiable and "b" not in result.regions and "b__2" not in result.regions
    result = plan(world, "F b")
    assert result.satisfiable and "b" in {world.place_of(r) for r in result.regions}
