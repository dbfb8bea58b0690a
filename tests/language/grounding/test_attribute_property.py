"""Property: no place phrase is grounded to a place that contradicts an attribute it states.

Phrases are drawn from the attributes the world files give (colour, size, owner, floor, wing), each value
either the described place's own or another place's (so many phrases describe no place at all), said before
or after the noun, with the place's type, its name's head, or a generic head ("room", "one"). Whatever the
grounding answers without asking (resolved, collective or any), every candidate must have every attribute
said (an owner must be recorded; a size, colour or storey the place does not record contradicts nothing); a phrase that fits no place must be asked about, never grounded to the place whose name it uses.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cache
from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from clarinav.language import ground
from clarinav.language.grounding.colours import colour_name, contradicts, family
from clarinav.world import World, load_world

WORLDS = Path(__file__).resolve().parents[3] / "data" / "referring" / "worlds"
NAMES = ("cedar_house", "quay_offices", "two_storey_cottage", "loft_office", "painted_house", "maplewood_library",
         "sunbeam_daycare")
SIZE_WORDS = {"large": ("big", "large", "bigger", "larger", "biggest"), "small": ("small", "little", "smaller", "tiny")}
ORDINAL = {1: "first", 2: "second", 3: "third"}
OWNER_KEYS = ("owner", "owners")


@dataclass(frozen=True)
class Said:
    """One attribute stated in the phrase: its key, the value it states, and the words that say it."""

    key: str
    value: object
    before: str = ""  # words before the noun ("big", "Ana's", "upstairs")
    after: str = ""  # words after it ("painted red", "on the second floor", "in the east wing")


@cache
def world(name: str) -> World:
    return load_world(WORLDS / f"{name}.yaml")


def _values(place, key: str) -> tuple[object, ...]:
    value = place.attributes.get(key)
    if value is None:
        return ()
    return tuple(value) if isinstance(value, list | tuple) else (value,)


def _floors(w: World) -> tuple[int, int] | None:
    found = sorted({int(v) for p in w.places for v in _values(p, "floor")})
    return (found[0], found[-1]) if len(found) > 1 else None


def _sayings(w: World, key: str, value: object) -> list[Said]:
    if key in ("color", "colour"):
        return [Said(key, value, before=str(value)), Said(key, value, after=f"painted {value}"),
                Said(key, value, after=f"that's {value}"), Said(key, value, after=f"in {value}")]
    if key == "size" and str(value) in SIZE_WORDS:
        return [*(Said(key, value, before=word) for word in SIZE_WORDS[str(value)]),
                Said(key, value, after=f"that is {SIZE_WORDS[str(value)][0]}")]
    if key in OWNER_KEYS:
        return [Said(key, value, before=f"{value}'s"), Said(key, value, after=f"that belongs to {value}")]
    if key == "floor":
        sayings = [Said(key, value, after=f"on the {ORDINAL[int(value)]} floor")] if int(value) in ORDINAL else []
        low, high = _floors(w) or (None, None)
        if value == high:
            sayings += [Said(key, value, before="upstairs"), Said(key, value, after="upstairs")]
        if value == low:
            sayings += [Said(key, value, after="on the ground floor"), Said(key, value, before="downstairs")]
        return sayings
    if key == "wing":
        return [Said(key, value, after=f"in the {value} wing"), Said(key, value, before=f"{value} wing")]
    return []


def _colour_fits(said: str, recorded: str) -> bool:
    said_name = colour_name(said.replace(" ", "").replace("-", ""), framed=True)
    recorded_name = colour_name(recorded.replace(" ", "").replace("-", ""), framed=True)
    if said_name is None or recorded_name is None or said_name == recorded_name:
        return True
    hues = family(said_name), family(recorded_name)
    if None not in hues:  # two basic colours by name: the same one ("forest green" for sage green) or a contradiction
        return hues[0] == hues[1]
    return not contradicts(said_name, recorded_name)  # shares none of a basic colour and is far from it


def _holds(place, said: Said) -> bool:
    recorded = _values(place, said.key)
    if said.key in ("color", "colour"):
        return not recorded or any(_colour_fits(str(said.value), str(r)) for r in recorded)
    if said.key in OWNER_KEYS:  # whose place it is must be recorded: "Ana's reception" is asked about
        return any(str(r).lower() == str(said.value).lower() for r in recorded)
    return not recorded or any(str(r).lower() == str(said.value).lower() for r in recorded)


@st.composite
def phrases(draw):
    name = draw(st.sampled_from(NAMES))
    w = world(name)
    rooms = [p for p in w.places if p.kind == "room"]
    place = draw(st.sampled_from(rooms))
    types = [str(v) for v in _values(place, "type")]
    head = draw(st.sampled_from([*types, place.name.split()[-1].lower(), "room", "room", "one"]))
    keys = [k for k in ("color", "size", "owner", "floor", "wing") if any(_values(p, k) for p in rooms)]
    chosen = draw(st.lists(st.sampled_from(keys), min_size=1, max_size=2, unique=True))
    said: list[Said] = []
    for key in chosen:
        values = sorted({str(v) if key != "floor" else v for p in rooms for v in _values(p, key)}, key=str)
        own = _values(place, key)
        value = draw(st.sampled_from([*own, *own, *values])) if own else draw(st.sampled_from(values))
        sayings = _sayings(w, key, value)
        if sayings:
            said.append(draw(st.sampled_from(sayings)))
    if not said:
        return name, f"go to the {head}", ()
    before = " ".join(sorted((s.before for s in said if s.before), key=lambda w: not w.endswith("'s")))
    after = [s.after for s in said if s.after]
    noun = f"{before} {head}".strip()
    text = f"go to the {noun}" if not noun.split()[0].endswith("'s") else f"go to {noun}"
    if after:
        text += " " + after[0] + "".join(f" and {a}" if a.startswith(("painted", "that")) else f" {a}"
                                          for a in after[1:])
    return name, text, tuple(said)


@settings(max_examples=400, deadline=None, derandomize=True, database=None)
@given(phrases())
def test_no_grounding_contradicts_a_stated_attribute(drawn):
    name, text, said = drawn
    w = world(name)
    by_id = {p.id: p for p in w.places}
    for mention in ground(text, w).mentions:
        if mention.status not in ("resolved", "collective", "any"):
            continue
        for region in mention.candidates:
            for attribute in said:
                assert _holds(by_id[region], attribute), (text, mention, attribute)


@pytest.mark.parametrize("name, text", [
    ("cedar_house", "go to the upstairs study"),  # the study is downstairs
    ("cedar_house", "go to Tom's bathroom"),
    ("cedar_house", "go to the large den"),
    ("quay_offices", "go to the large office in the east wing"),
    ("quay_offices", "go to Ben's pink office"),
    ("quay_offices", "go to the restroom in the east wing on the second floor"),
])
def test_a_named_place_that_contradicts_what_was_said_is_asked_about(name, text):
    mentions = ground(text, world(name)).mentions
    assert mentions and all(m.status in ("unknown", "ambiguous") for m in mentions), mentions


@pytest.mark.parametrize("name, text, near", [
    # nothing has all that was said: asked about, naming the places that have the rest of it
    ("sunbeam_daycare", "go to Rosa's big classroom", {"butterfly_room"}),  # hers is small
    ("sunbeam_daycare", "go to Ines's yellow room", {"owl_room"}),  # hers is purple
    ("sunbeam_daycare", "go to Omar's small room", {"bumblebee_room"}),  # his is large
    ("sunbeam_daycare", "go to the upstairs kitchen", {"kitchen"}),  # the kitchen is downstairs
    ("sunbeam_daycare", "go to the red toilet", {"kids_toilets", "staff_toilet"}),
    ("maplewood_library", "go to the pink study room", {"study_a", "study_b"}),
    ("maplewood_library", "go to the downstairs study room", {"study_a", "study_b"}),
    ("maplewood_library", "go to Chen's big office", {"chen_office"}),
    ("maplewood_library", "go to the green restroom", {"restroom_1", "restroom_2"}),
])
def test_no_place_with_all_that_was_said_asks_naming_the_near_misses(name, text, near):
    mentions = ground(text, world(name)).mentions
    assert len(mentions) == 1 and mentions[0].status == "unknown", mentions
    assert near <= set(mentions[0].candidates), mentions
