"""No instruction is grounded to a place that contradicts an attribute it states (colour or size)."""

from __future__ import annotations

from pathlib import Path

import pytest

from clarinav.language import ground
from clarinav.language.grounding.colours import colour_name, contradicts, family
from clarinav.language.grounding.index import index_of
from clarinav.world import load_world

WORLDS = Path(__file__).resolve().parents[3] / "data" / "referring" / "worlds"
COLOURS = ("red", "green", "blue", "pink", "yellow", "white", "orange", "purple", "emerald", "crimson", "mustard",
           "navy", "teal", "lilac", "scarlet", "rose", "light pink", "sky blue", "forest green", "maroon", "beige",
           "turquoise", "lavender", "gold", "black", "plum", "coral")
FRAMES = ("go to the {c} {n}", "go to the {n} painted {c}", "go to the {n} that's {c}", "go to the {n} in {c}",
          "visit the {n} with a {c} theme", "avoid the {c}-coloured {n}", "please head to the {n} which is {c}")
SIZES = {"big": "large", "large": "large", "bigger": "large", "small": "small", "tiny": "small", "smaller": "small",
         "roomy": "large", "sizeable": "large", "petite": "small", "cozy": "small", "wee": "small"}


def _fits_colour(said: str, region_colours: frozenset[str], shades: tuple[str, ...]) -> bool:
    name = colour_name(said.replace(" ", ""), framed=True)
    assert name is not None
    if said in region_colours or name in region_colours or family(name) in region_colours:
        return True
    return any(not contradicts(name, shade) for shade in shades)


@pytest.mark.parametrize("world_name", ["painted_house", "loft_office"])
def test_no_resolved_place_contradicts_a_stated_colour(world_name):
    world = load_world(WORLDS / f"{world_name}.yaml")
    index = index_of(world)
    nouns = {" ".join(c) for e in index.entries for c in e.categories} | {"room"}
    checked = 0
    for noun in sorted(nouns):
        for colour in COLOURS:
            for frame in FRAMES:
                text = frame.format(c=colour, n=noun)
                for mention in ground(text, world).mentions:
                    if mention.status != "resolved":
                        continue
                    entry = index.by_id[mention.candidates[0]]
                    if not entry.colours:
                        continue
                    checked += 1
                    assert _fits_colour(colour, entry.colours, entry.shades), (text, mention)
    assert checked > 100


@pytest.mark.parametrize("world_name", ["painted_house", "loft_office"])
def test_no_resolved_place_contradicts_a_stated_size(world_name):
    world = load_world(WORLDS / f"{world_name}.yaml")
    index = index_of(world)
    nouns = {" ".join(c) for e in index.entries for c in e.categories}
    for noun in sorted(nouns):
        for word, size in SIZES.items():
            for text in (f"go to the {word} {noun}", f"go to the {noun}, the {word} one"):
                for mention in ground(text, world).mentions:
                    if mention.status == "resolved":
                        recorded = index.by_id[mention.candidates[0]].size
                        assert recorded in (None, size), (text, mention)


STOREYS = {"upstairs {n}": "top", "{n} upstairs": "top", "{n} on the top floor": "top", "upper {n}": "top",
           "downstairs {n}": "bottom", "ground-floor {n}": "bottom", "{n} on the ground floor": "bottom",
           "lower {n}": "bottom", "first floor {n}": "bottom", "{n} on the second floor": "top"}


@pytest.mark.parametrize("world_name", ["two_storey_cottage", "loft_office"])
def test_no_resolved_place_contradicts_a_stated_storey(world_name):
    world = load_world(WORLDS / f"{world_name}.yaml")
    index = index_of(world)
    floors = {e.id: int(w.split("=")[1]) for e in index.entries for w in e.keyed if w.startswith("floor=")}
    nouns = {" ".join(c) for e in index.entries for c in e.categories} | {"room"}
    checked = 0
    for noun in sorted(nouns):
        for frame, storey in STOREYS.items():
            text = "go to the " + frame.format(n=noun)
            for mention in ground(text, world).mentions:
                if mention.status == "resolved":
                    checked += 1
                    wanted = max(floors.values()) if storey == "top" else min(floors.values())
                    assert floors[mention.candidates[0]] == wanted, (text, mention)
    assert checked > 10
