"""Random YAML at the loader: every input gives a world or one InputError line, quickly, never another exception."""

from __future__ import annotations

import time

import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from clarinav.errors import InputError
from clarinav.world import World, world_from_yaml

TIME_BOUND_S = 2.0
FUZZ = settings(derandomize=True, max_examples=150, deadline=None,
                suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much])

YAML_CHARACTERS = st.sampled_from(list(" \n\t-:[]{},&*!#|>'\"%@`?<=~.+_0123456789abexyz") + ["\u00e9", "\x00"])
SCALARS = st.one_of(st.none(), st.booleans(), st.integers(-10**6, 10**6), st.floats(allow_nan=True),
                    st.text(max_size=12), st.sampled_from(["a", "b", "hall", "room", "box", "polygon", "shape"]))
DATA = st.recursive(SCALARS, lambda inner: st.lists(inner, max_size=5) | st.dictionaries(
    st.sampled_from(["id", "name", "shape", "box", "polygon", "kind", "regions", "start", "bounds",
                     "connections", "forbidden", "aliases", "attributes", "x"]) | st.text(max_size=5),
    inner, max_size=5), max_leaves=30)
POINT = st.lists(st.integers(-3, 12) | st.floats(-1e3, 1e3, allow_nan=False), min_size=2, max_size=2)
REGION = st.fixed_dictionaries(
    {"id": st.sampled_from(["a", "b", "c", "hall", "Bad"]),
     "shape": st.one_of(st.fixed_dictionaries({"box": st.lists(POINT, min_size=2, max_size=2)}),
                        st.fixed_dictionaries({"polygon": st.lists(POINT, min_size=0, max_size=6)}), DATA)},
    optional={"kind": st.sampled_from(["room", "free", "attic"]), "name": SCALARS, "aliases": DATA,
              "attributes": DATA})
WORLDS = st.fixed_dictionaries(
    {"regions": st.lists(REGION, max_size=5)},
    optional={"name": SCALARS, "start": st.one_of(POINT, st.sampled_from(["a", "b", "zz"])),
              "bounds": st.lists(POINT, max_size=3), "forbidden": DATA,
              "connections": st.lists(st.lists(st.sampled_from(["a", "b", "c", "hall"]), max_size=3), max_size=4)})


def check(text: str) -> None:
    started = time.perf_counter()
    try:
        world = world_from_yaml(text, "fuzz.yaml")
    except InputError as error:
        message = str(error)
        assert message.startswith("fuzz.yaml") and "\n" not in message and error.message
    else:
        assert isinstance(world, World) and world.regions
    assert time.perf_counter() - started < TIME_BOUND_S


@FUZZ
@given(st.text(YAML_CHARACTERS, max_size=200))
def test_random_characters(text: str) -> None:
    check(text)


@FUZZ
@given(DATA)
def test_random_yaml_data(data: object) -> None:
    check(yaml.safe_dump(data, allow_unicode=True))


@FUZZ
@given(WORLDS, st.booleans())
def test_random_world_shaped_documents(data: dict, flow: bool) -> None:
    check(yaml.safe_dump(data, default_flow_style=flow))


@FUZZ
@given(WORLDS, st.data())
def test_world_shaped_documents_with_a_splice(data: dict, draw: st.DataObject) -> None:
    text = yaml.safe_dump(data)
    at = draw.draw(st.integers(0, len(text)))
    check(text[:at] + draw.draw(st.text(YAML_CHARACTERS, max_size=8)) + text[at:])
