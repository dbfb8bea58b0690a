"""Short forms of long proper names (data/referring/short_names*.jsonl, benchmarks/short_names.py).

Each record lists the place mentions its text must have: a short form that fits one place is resolved to it
("the Kroger", "Main and 3rd", "3rd and Main", "the corner of Oak and Elm", "Sisters"); one that fits several
is asked about, offering them, and the given answer settles it ("the Holiday Inn" with two); words that are no
place ("at any point", "the next one", "a detour to") are no mention.
"""

from __future__ import annotations

import json
from functools import cache
from pathlib import Path

import pytest

from clarinav.language import ground
from clarinav.world import World, load_world

DATA = Path(__file__).resolve().parents[3] / "data" / "referring"
RECORDS = [
    json.loads(line)
    # the second was written after the rules; the third (session 11) on three maps of new domains
    for name in ("short_names.jsonl", "short_names_check.jsonl", "short_names_sites.jsonl")
    for line in (DATA / name).read_text(encoding="utf-8").splitlines() if line
]


@cache
def world(name: str) -> World:
    return load_world(DATA / "worlds" / f"{name}.yaml")


@pytest.mark.parametrize("record", [
    pytest.param(r, marks=pytest.mark.xfail(strict=True, reason=r["open"])) if "open" in r else r for r in RECORDS
], ids=[r["id"] for r in RECORDS])
def test_short_form(record, check_mentions):
    check_mentions(record)


def test_a_name_words_in_another_order_span_the_whole_short_form():
    place = world("fairmont_district")
    (mention,) = ground("go to the airport Holiday Inn", place).mentions
    assert (mention.text, mention.candidates) == ("the airport Holiday Inn", ("hi_express_airport",))


def test_a_list_of_two_places_is_not_read_as_one_name():
    place = world("fairmont_district")
    mentions = ground("go to Kroger and Subway", place).mentions
    assert [m.candidates for m in mentions] == [("kroger",), ("subway",)]


def test_a_name_word_of_another_place_is_not_ignored_before_a_head():
    place = world("brookfield_mall")
    (mention,) = ground("go to the Verizon kiosk", place).mentions
    assert mention.status == "unknown"  # the kiosk is the Sunglass Hut's: ask, never ground it


def test_initials_in_capitals_name_a_place_and_in_lower_case_nothing():
    place = world("alder_campus")
    assert [m.candidates for m in ground("go to OSHC, then the CMS", place).mentions] == [
        ("health_center",), ("marine_sciences",)]
    assert ground("go to the caps", place).mentions == () or all(
        m.candidates != ("college_and_pine",) for m in ground("go to the caps", place).mentions)


def test_a_word_of_a_name_word_s_stem_is_asked_about():
    place = world("harwick_waterfront")
    (mention,) = ground("swing by the aquarist", place).mentions
    assert (mention.status, mention.candidates[:1]) == ("unknown", ("aquarium",))


def test_a_checkpoint_is_no_place():
    place = world("fairmont_district")
    mentions = ground("reach a checkpoint at City Hall, then the library", place).mentions
    assert [m.candidates for m in mentions] == [("city_hall",), ("library",)]
