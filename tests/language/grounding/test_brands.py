"""Brands (grounding/brands.yaml folded into the kind lexicon): a chain's name says its kind, a nickname names
that chain only, a chain with a department of another kind is only a hint of it, names are read longest
first, and short upper-case forms ("the ER", "PT", "the OR", "L&D") are what people call a unit."""

from __future__ import annotations

import time

import pytest

from clarinav.language import ground
from clarinav.language.grounding import kinds
from clarinav.world import World, world_from_dict


def _world(names: list[str]) -> World:
    regions = [{"id": f"r{k}", "name": name, "shape": {"box": [[6 * k, 0], [6 * k + 6, 6]]}}
               for k, name in enumerate(names)]
    return world_from_dict({"name": "brand strip", "bounds": [[0, 0], [6 * len(names), 6]], "start": "r0",
                            "regions": regions})


BLOCK = _world(["Courtyard by Marriott Elm Street", "Hilton Garden Inn - 9th Ave", "Equinox - Elm St",
                "Ace - Elm Street #41", "Kroger #118", "Dunkin' - 9th St", "McDonald's #3321",
                "FedEx Office #1182", "LAZ - Elm Garage", "Regal Elm 12"])


def only(text: str, world: World = BLOCK) -> tuple[str, tuple[str, ...]]:
    (mention,) = ground(text, world).mentions
    return mention.status, mention.candidates


@pytest.mark.parametrize("text, region", [
    ("go to the gym", "r2"), ("head to the hardware store", "r3"), ("visit the grocery store", "r4"),
    ("take me to the coffee shop", "r5"), ("go to the donut place", "r5"), ("go to the copy shop", "r7"),
    ("go to the parking garage", "r8"), ("go to the movie theater", "r9"),
])
def test_a_brand_says_its_kind(text: str, region: str) -> None:
    assert only(text) == ("resolved", (region,))


def test_a_name_is_read_longest_first() -> None:
    assert only("go to the hotel") == ("ambiguous", ("r0", "r1"))  # a street word after the brand is no address
    assert only("go to the park")[0] == "unknown"  # Hilton Garden Inn is no garden
    assert kinds.evidence(BLOCK).strong["r1"] == frozenset({"hotel"})


@pytest.mark.parametrize("text", ["go to Mickey D's", "go to the golden arches", "swing by mickey ds"])
def test_a_nickname_names_its_brand(text: str) -> None:
    assert only(text) == ("resolved", ("r6",))


def test_a_nickname_of_a_brand_the_map_lacks_is_unknown() -> None:
    assert only("go to the Y") == ("unknown", ())  # the YMCA, not any gym


def test_a_department_of_a_chain_is_asked_about() -> None:
    assert only("go to the pharmacy") == ("unknown", ("r4",))  # Kroger has a pharmacy: asked, never grounded
    assert only("go to the post office") == ("unknown", ("r7",))  # FedEx ships, but is no post office
    strip = _world(["Kroger #118", "Walgreens #22"])
    assert only("go to the pharmacy", strip) == ("resolved", ("r1",))


HOSPITAL = _world(["Emergency Department - Adult", "Main Operating Rooms", "Department of Physical Therapy",
                   "Labor & Delivery Unit", "Gastroenterology & Endoscopy Suite"])


@pytest.mark.parametrize("text, region", [
    ("go to the ER", "r0"), ("take this to the OR", "r1"), ("go to PT", "r2"), ("head to L&D", "r3"),
    ("go to GI", "r4"),
])
def test_short_upper_case_forms_name_a_unit(text: str, region: str) -> None:
    assert only(text, HOSPITAL) == ("resolved", (region,))


def test_lower_case_short_words_stay_words() -> None:
    mentions = ground("go to the kitchen or the lab, er, the office", HOSPITAL).mentions
    assert all(m.text.lower() not in ("or", "er", "the or", "the er") for m in mentions)


def test_a_kind_place_with_nothing_of_it_offers_no_place() -> None:
    assert only("go to the pizza place") == ("unknown", ())


def test_the_lexicon_is_indexed() -> None:
    """Hundreds of brands cost a few look-ups per name word: evidence for 2,000 names is quick."""
    big = _world([f"Store {k} - {name}" for k in range(200) for name in ("Walgreens", "Hilton Garden Inn")][:2000])
    started = time.perf_counter()
    found = kinds._evidence(big)
    assert time.perf_counter() - started < 2.0
    assert len(found.strong) == 400


def test_every_brand_kind_is_defined() -> None:
    lexicon = kinds.lexicon()
    assert len([k for k in lexicon if k.startswith(kinds.BRAND)]) >= 10
    assert all(b in lexicon for kind in lexicon.values() for b in kind.broader)


@pytest.mark.parametrize("text, said", [
    ("visit the atrium and radiology in this order", "radiology"),
    ("First, the atrium. After that, baggage claim.", "baggage claim"),
])
def test_a_bare_kind_noun_in_a_list_is_a_place(text: str, said: str) -> None:
    assert said in [m.text for m in ground(text, BLOCK).mentions]


def test_a_verb_after_and_stays_a_verb() -> None:
    assert [m.text for m in ground("go to the gym and park the car", BLOCK).mentions] == ["the gym"]


def test_a_one_word_nickname_is_a_name_only_when_written_as_one() -> None:
    pub = _world(["The Shakespeare's Head - JD Wetherspoon", "Kitchen"])
    assert only("go to Spoons", pub) == ("resolved", ("r0",))
    assert [m.text for m in ground("bring the spoons to the kitchen", pub).mentions] == ["the kitchen"]
