"""Importing a drawn indoor map: rooms grown to their doors, doorways, convex parts, and plans on the result
checked against the original grid (clearance) and the drawn rooms (order, forbidden)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from clarinav.cli.main import main
from clarinav.errors import InputError
from clarinav.planning import plan
from grid_checks import clearance_on_grid, dense

ROBOT_RADIUS = 0.2
ROOMS = {                     # the drawn rooms' inner floor, map frame
    "living_room": (0.1, 0.1, 6.0, 4.0),
    "kitchen": (6.1, 0.1, 11.0, 4.0),
    "bathroom": (11.1, 0.1, 15.9, 4.0),
    "corridor": (0.1, 4.1, 15.9, 5.9),
    "bedroom": (0.1, 6.0, 8.0, 9.9),
    "storeroom": (12.1, 6.1, 15.9, 8.0),
}


def inside(room: str, points: np.ndarray) -> np.ndarray:
    x0, y0, x1, y1 = ROOMS[room]
    return (points[:, 0] > x0) & (points[:, 0] < x1) & (points[:, 1] > y0) & (points[:, 1] < y1)


def test_rooms_grow_to_their_doors(house_world) -> None:
    places = {p.id: p for p in house_world.places}
    for room, (x0, y0, x1, y1) in ROOMS.items():
        for part in places[room].parts:
            bx0, by0, bx1, by1 = part.polygon.bounds
            assert bx0 >= x0 - 1e-9 and by0 >= y0 - 1e-9 and bx1 <= x1 + 1e-9 and by1 <= y1 + 1e-9, room
    doorways = [p for p in house_world.places if p.id.startswith("door_")]
    assert len(doorways) == 6                       # five doors onto the corridor, one study -> storeroom
    assert all(p.kind == "free" for p in doorways)
    assert house_world.forbidden_places == {"storeroom"}
    assert places["living_room"].aliases == ("lounge",)
    assert places["kitchen"].attributes == {"floor": 0}
    assert len(places["study"].parts) >= 2           # the labelled L-shaped polygon is split
    # a room's main part is the room, not a sliver by its door
    kitchen = places["kitchen"].main.polygon
    assert kitchen.area > 0.8 * (4.9 - 2 * 0.27) * (3.9 - 2 * 0.27)


def test_plan_keeps_clear_visits_in_order_and_avoids_forbidden(house_files, house_world) -> None:
    result = plan(house_world, "F (kitchen & F (bedroom & F study)) & G !storeroom")
    assert result.satisfiable
    points = dense(list(result.waypoints))
    assert clearance_on_grid(house_files[0], points) >= ROBOT_RADIUS
    kitchen = np.flatnonzero(inside("kitchen", points))
    bedroom = np.flatnonzero(inside("bedroom", points))
    assert kitchen.size and bedroom.size and bedroom.max() > kitchen.min()
    assert not inside("storeroom", points).any()


def test_avoiding_a_place_avoids_all_its_parts(house_world) -> None:
    result = plan(house_world, "F bathroom & G !corridor | F bathroom & G !study")
    assert result.satisfiable
    assert not any(house_world.place_of(r) == "study" for r in result.regions)


def test_cli_import_then_plan(house_files, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    map_path, labels = house_files
    out = tmp_path / "w.yaml"
    assert main(["world", "import", str(map_path), "--labels", str(labels), "--out", str(out)]) == 0
    assert "storeroom" in capsys.readouterr().out
    assert main(["plan", "-w", str(out), "--ltl", "F bedroom", "--json"]) == 0
    capsys.readouterr()
    assert main(["plan", "-w", str(out), "--ltl", "F storeroom"]) == 3
    assert "storeroom" in capsys.readouterr().err


def test_robot_radius_changes_the_free_space(house_files, tmp_path: Path) -> None:
    from clarinav.world import load_world
    from clarinav.world.importer import import_map, world_yaml

    map_path, labels = house_files
    areas = []
    for radius in (0.1, 0.3):
        out = tmp_path / f"r{radius}.yaml"
        out.write_text(world_yaml(import_map(map_path, labels, robot_radius=radius, out_path=out).data))
        areas.append(load_world(out).place("kitchen").polygon.area)
    assert areas[0] > areas[1]
    out = tmp_path / "wide_robot.yaml"
    out.write_text(world_yaml(import_map(map_path, labels, robot_radius=0.6, out_path=out).data))
    assert "cannot be reached" in " ".join(load_world(out).warnings)   # 0.9 m doors: nothing fits through
    with pytest.raises(InputError, match="at least the robot radius"):
        import_map(map_path, labels, robot_radius=2.0)


BAD_LABELS = [
    ("point: [8.5, 2.0]", "point: [6.05, 2.0]", "places[2].point", "obstacle"),
    ("point: [8.5, 2.0]", "point: [40.0, 2.0]", "places[2].point", "outside the map"),
    ("forbidden: [storeroom]", "forbidden: [attic]", "forbidden[0]", "unknown place 'attic'"),
    ("point: [8.5, 2.0]", "polygon: [[9, 6.5], [10, 6.5], [10, 7.5], [9, 7.5]]", "places[5].polygon",
     "overlaps place 'kitchen'"),
    ("point: [8.5, 2.0]", "polygon: [[6.0, 0.0], [6.1, 0.0], [6.1, 4.0], [6.0, 4.0]]", "places[2].polygon",
     "no free cell"),
    ("point: [8.5, 2.0]", "point: [9.5, 7.0]", "places[2].point", "inside place 'study'"),
    ("id: kitchen", "id: Kitchen", "places[2].id", "bad place id"),
]


@pytest.mark.parametrize(("old", "new", "field", "words"), BAD_LABELS)
def test_bad_labels_one_line_exit_2(house_files, tmp_path: Path, capsys: pytest.CaptureFixture[str],
                                    old: str, new: str, field: str, words: str) -> None:
    map_path, labels = house_files
    text = labels.read_text()
    assert old in text
    bad = tmp_path / "bad_labels.yaml"
    bad.write_text(text.replace(old, new, 1))
    code = main(["world", "import", str(map_path), "--labels", str(bad), "--out", str(tmp_path / "w.yaml")])
    err = capsys.readouterr().err.strip()
    assert code == 2
    assert len(err.splitlines()) == 1 and str(bad) in err and f"field '{field}'" in err and words in err, err


def test_bad_map_exit_2(house_files, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    map_path, labels = house_files
    broken = tmp_path / "broken.yaml"
    broken.write_text(map_path.read_text().replace("image: house.pgm", "image: nowhere.pgm"))
    code = main(["world", "import", str(broken), "--labels", str(labels), "--out", str(tmp_path / "w.yaml")])
    err = capsys.readouterr().err.strip()
    assert code == 2 and "nowhere.pgm" in err and "field 'image'" in err and len(err.splitlines()) == 1
