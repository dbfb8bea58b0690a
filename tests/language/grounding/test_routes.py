"""Routes are not goals (grounding/routes.py): a corridor or staircase the sentence only goes along on its way to
a place is no mention; "through" / "via" keep it, a passage with no place after it is the goal, a street stays."""

from __future__ import annotations

from functools import cache
from pathlib import Path

import pytest

from clarinav.language import ground
from clarinav.world import World, load_world

WORLDS = Path(__file__).resolve().parents[3] / "data" / "referring" / "worlds"


@cache
def world(name: str) -> World:
    return load_world(WORLDS / f"{name}.yaml")


@pytest.mark.parametrize(("name", "text", "places"), [
    ("sunbeam_daycare", "go down the corridor to the kitchen", ["kitchen"]),
    ("sunbeam_daycare", "walk along the corridor to the health room", ["health_room"]),
    ("sunbeam_daycare", "take the stairs up to the Owl Room", ["owl_room"]),
    ("sunbeam_daycare", "scoot down the corridor and into the Ladybug Room", ["ladybug_room"]),
    ("sunbeam_daycare", "Take the stairs down to the gross motor room, then go to the sleeping room.",
     ["motor_room", "sleeping_room"]),
    ("maplewood_library", "Go up the stairs and along the upper hallway to the director's office.",
     ["director_office"]),
    ("maplewood_library", "walk along the hallway to the community room", ["community_room"]),  # not "which hallway?"
    # the sentence says the route passes it: a via
    ("sunbeam_daycare", "Go through the entrance hall and into the Frog Room.", ["entrance", "frog_room"]),
    ("maplewood_library", "go via the stairs to the reading corner", ["stairs", "reading_corner"]),
    # no place after it: the passage is the goal
    ("sunbeam_daycare", "walk down the corridor", ["corridor"]),
    ("sunbeam_daycare", "go down the corridor, then to the kitchen", ["corridor", "kitchen"]),
])
def test_a_passage_on_the_way_is_no_goal(name, text, places):
    mentions = ground(text, world(name)).mentions
    assert [m.candidates[0] for m in mentions] == places, mentions
    assert all(m.status == "resolved" for m in mentions), mentions
