"""Partial and informal references to long proper names, lists written with arrows, and the words for a stop
of the route ("the next place", "your final destination") that are no place of their own (issue 10, item 6)."""

from __future__ import annotations

from pathlib import Path

import pytest

from clarinav.language import ground
from clarinav.world import load_world

SQUARE = load_world(Path(__file__).resolve().parents[3] / "data" / "referring" / "worlds" / "market_square.yaml")

SHOPS = """
name: shop row
bounds: [[0, 0], [40, 10]]
start: lane
regions:
  - id: lane
    name: Back Lane
    kind: free
    shape: {box: [[0, 0], [40, 5]]}
  - id: nguyen_hardware
    name: Nguyen & Daughters Hardware
    attributes: {color: red}
    shape: {box: [[0, 5], [10, 10]]}
  - id: taco_elm
    name: "Taco Tia @ Elm Rd"
    shape: {box: [[10, 5], [20, 10]]}
  - id: taco_pine
    name: "Taco Tia @ Pine Rd"
    shape: {box: [[20, 5], [30, 10]]}
  - id: pine_rd
    name: Pine Rd
    kind: free
    shape: {box: [[30, 5], [40, 10]]}
"""


@pytest.fixture(scope="module")
def shops(tmp_path_factory):
    path = tmp_path_factory.mktemp("worlds") / "shops.yaml"
    path.write_text(SHOPS, encoding="utf-8")
    return load_world(path)


def summary(text, world):
    return [(m.text, m.status, set(m.candidates)) for m in ground(text, world).mentions]


@pytest.mark.parametrize("text", ["go to the hardware store", "head over to the Nguyen shop",
                                  "could you stop by the hardware place?"])
def test_a_distinctive_word_and_a_loose_head_name_the_place(shops, text):
    [(_, status, candidates)] = summary(text, shops)
    assert (status, candidates) == ("resolved", {"nguyen_hardware"})


@pytest.mark.parametrize("text", ["go to the blue hardware store", "visit the hardware shop painted green"])
def test_a_partial_name_never_grounds_to_a_place_that_contradicts_what_was_said(shops, text):
    for _, status, candidates in summary(text, shops):
        assert status != "resolved", (text, candidates)


@pytest.mark.parametrize("text", ["go to taco tias", "grab lunch at the Taco Tia", "visit the taco place"])
def test_a_name_part_shared_by_two_places_is_asked_about(shops, text):
    [(_, status, candidates)] = summary(text, shops)
    assert (status, candidates) == ("ambiguous", {"taco_elm", "taco_pine"})


@pytest.mark.parametrize("text,region", [("go to the Taco Tia on Pine", "taco_pine"),
                                         ("go to taco tias at elm road", "taco_elm"),
                                         ("go to Taco Tia @ Elm", "taco_elm")])
def test_the_street_tells_the_branches_apart(shops, text, region):
    # "Pine" alone would be the street Pine Rd: after the chain's name it says which branch.
    assert [s[1:] for s in summary(text, shops)] == [("resolved", {region})]


def test_a_place_near_another_stays_two_places(shops):
    assert [s[1:] for s in summary("go to the hardware store on Pine Rd", shops)] == [
        ("resolved", {"nguyen_hardware"}), ("resolved", {"pine_rd"})]


def test_arrows_separate_the_items_of_a_list():
    got = summary("Greenfield Public Library -> Bella's Boutique => St. Anne & St. Joachim Cemetery", SQUARE)
    assert [c for _, _, c in got] == [{"greenfield_library"}, {"bellas_boutique"}, {"st_anne"}]


@pytest.mark.parametrize("text,regions", [
    ("go to McGinty's Irish Pub and then on to the next place, the Residences", ["mcginty", "residences"]),
    ("your first destination is the food court and your last destination is Market Square",
     ["riverside_mall_court", "square"]),
    ("visit CVS Pharmacy #118, then the spot that follows it in the list: Bella's Bakery",
     ["cvs_118", "bellas_bakery"]),
    ("see Bella's Boutique and O'Connor Memorial Park, every landmark once", ["bellas_boutique", "oconnor_park"]),
])
def test_words_for_a_stop_of_the_route_are_no_place(text, regions):
    got = summary(text, SQUARE)
    assert [(status, candidates) for _, status, candidates in got] == [("resolved", {r}) for r in regions], got


def test_a_stop_of_the_route_with_nothing_named_is_still_asked_about():
    [(_, status, _)] = summary("go to the next place", SQUARE)
    assert status in ("ambiguous", "unknown")
