"""Proper names with initials and abbreviations ("P.S. 42", "St. Anne's", "U.S. Post Office"), and proper names
the map does not have, said without "the" ("then Quincy Market"): asked about, never dropped (issue 10, item 6)."""

from __future__ import annotations

import re

import pytest

from clarinav.language import ground
from clarinav.language.text import tokenize
from clarinav.language.translate import TranslationError, translate
from clarinav.world import load_world

NAMES = ["Main Street", "P.S. 42 Middle School", "St. Anne's Hospital", "Dr. Patel's Clinic", "Elm St. Bakery",
         "U.S. Post Office", "Mt. Vernon Library", "Joe's Pizza #7"]


def _region_id(name: str) -> str:
    return re.sub(r"[^a-z0-9]+", "_", name.lower()).strip("_")


@pytest.fixture(scope="module")
def town(tmp_path_factory):
    lines = ["name: initials_town", f"bounds: [[0, 0], [{6 * len(NAMES)}, 12]]", "start: main_street", "regions:"]
    for k, name in enumerate(NAMES):
        lines += [f"  - id: {_region_id(name)}", f'    name: "{name}"']
        if k == 0:
            lines += ["    kind: free", f"    shape: {{box: [[0, 0], [{6 * len(NAMES)}, 2]]}}"]
        else:
            lines += [f"    shape: {{box: [[{6 * k}, 2], [{6 * k + 6}, 12]]}}"]
    lines += ["connections:", *(f"  - [main_street, {_region_id(name)}]" for name in NAMES[1:])]
    path = tmp_path_factory.mktemp("worlds") / "initials_town.yaml"
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")
    return load_world(path)


def resolved(text, world):
    return [m.candidates for m in ground(text, world).mentions if m.status == "resolved"]


def test_the_dots_of_an_initialism_do_not_end_the_sentence():
    assert [t.boundary_before for t in tokenize("go to P.S. 42 then the U.S. Post Office")] == [False] * 11
    assert [t.norm for t in tokenize("go to room A. Then B.") if t.boundary_before] == ["then"]
    assert [t.norm for t in tokenize("visit the lab. Then go") if t.boundary_before] == ["then"]


@pytest.mark.parametrize(("text", "places"), [
    ("go to P.S. 42", [("p_s_42_middle_school",)]),
    ("visit St. Anne's then Dr. Patel's", [("st_anne_s_hospital",), ("dr_patel_s_clinic",)]),
    ("go down Main St to St. Anne's Hospital", [("main_street",), ("st_anne_s_hospital",)]),
    ("go to the u.s. post office, then elm st. bakery", [("u_s_post_office",), ("elm_st_bakery",)]),
])
def test_initials_and_abbreviations_in_names_ground_to_the_named_place(town, text, places):
    assert resolved(text, town) == places


def test_a_list_with_an_initialism_keeps_every_place(town):
    translation = translate("stop by Dr. Patel's Clinic, then P.S. 42, then Joe's Pizza", town)
    assert translation.ltl == "F(dr_patel_s_clinic & F(p_s_42_middle_school & F joe_s_pizza_7))"


@pytest.mark.parametrize(("text", "unknown"), [
    ("go to Joe's Pizza and then to Quincy Market", "Quincy Market"),
    ("visit Joe's Pizza, then Harrow Lane Cafe", "Harrow Lane Cafe"),
    ("go to Joe's Pizza and Pier 39", "Pier 39"),
])
def test_a_proper_name_the_map_lacks_is_refused_not_dropped(town, text, unknown):
    [mention] = [m for m in ground(text, town).mentions if m.status == "unknown"]
    assert mention.text == unknown
    with pytest.raises(TranslationError, match=unknown):
        translate(text, town)


@pytest.mark.parametrize("text", ["Go to Joe's Pizza", "visit the Mt. Vernon Library in March"])
def test_capitals_that_name_no_place_are_not_unknown_places(town, text):
    assert all(m.status != "unknown" for m in ground(text, town).mentions)
