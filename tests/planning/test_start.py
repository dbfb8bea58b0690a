"""Planning from where the robot is now: a start region and/or point other than the map's start."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from clarinav.errors import InputError
from clarinav.planning import plan
from clarinav.world import load_world

from .conftest import check_plan

OFFICE = Path(__file__).resolve().parents[2] / "worlds" / "office.yaml"


@pytest.fixture(scope="module")
def office():
    return load_world(OFFICE)


def test_a_start_region_starts_at_its_centre(office) -> None:
    result = plan(office, "F meeting_room_a", start_region="lab")
    check_plan(office, "F meeting_room_a", result, start="lab")
    assert result.regions[0] == "lab" and result.regions[-1] == "meeting_room_a"
    assert np.allclose(result.waypoints[0], office.region("lab").center)


def test_a_start_point_finds_its_region(office) -> None:
    point = (34.0, 4.0)
    result = plan(office, "F kitchen", start_point=point)
    assert result.regions[0] == office.region_at(point).id
    assert np.allclose(result.waypoints[0], point)


def test_where_the_last_plan_ended_is_where_the_next_begins(office) -> None:
    first = plan(office, "F ben_office")
    second = plan(office, "F lobby", start_region=first.regions[-1], start_point=first.waypoints[-1])
    assert second.regions[0] == "ben_office" and np.allclose(second.waypoints[0], first.waypoints[-1])
    assert second.regions[-1] == "lobby"


def test_an_ongoing_task_from_elsewhere(office) -> None:
    result = plan(office, "G F kitchen & G F lab", start_region="library")
    assert result.regions[0] == "library" and result.cycle
    assert {"kitchen", "lab"} <= set(result.cycle)


def test_a_task_already_complete_where_the_robot_is_stays_there(office) -> None:
    result = plan(office, "F lab", start_region="lab")
    assert result.regions == ("lab",)


@pytest.mark.parametrize(("options", "message"), [
    ({"start_point": (100.0, 100.0)}, "not inside any region"),
    ({"start_region": "kitchen", "start_point": (1.0, 1.0)}, "not inside the start region 'kitchen'"),
    ({"start_region": "server_room"}, "forbidden"),
    ({"start_region": "attic"}, "unknown region 'attic'"),
    ({"start_point": (1.0, float("nan"))}, "two finite numbers"),
])
def test_bad_starts_are_input_errors(office, options, message) -> None:
    with pytest.raises(InputError, match=message):
        plan(office, "F lab", **options)
