"""Short forms of long proper names (data/referring/short_names.jsonl, benchmarks/short_names.py).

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

from clarinav.language import ground, match_answer
from clarinav.world import World, load_world

DATA = Path(__file__).resolve().parents[3] / "data" / "referring"
RECORDS = [json.loads(line) for line in (DATA / "short_names.jsonl").read_text(encoding="utf-8").splitlines() if line]
ASKING = ("unknown", "ambiguous")


@cache
def world(name: str) -> World:
    return load_world(DATA / "worlds" / f"{name}.yaml")


@pytest.mark.parametrize("record", RECORDS, ids=[r["id"] for r in RECORDS])
def test_short_form(record):
    place = world(record["world"])
    mentions = ground(record["text"], place).mentions
    got = [(m.text, m.status, m.candidates) for m in mentions]
    assert len(mentions) == len(record["mentions"]), got
    for mention, expected in zip(mentions, record["mentions"]):
        assert mention.negated == expected.get("negated", False), got
        if expected["status"] == "ask":
            assert mention.status in ASKING, got
            assert set(expected["offers"]) <= set(mention.candidates), got
            assert match_answer(record["answer"], mention.candidates, place) == (record["settles"],)
        else:
            assert (mention.status, set(mention.candidates)) == (expected["status"], set(expected["regions"])), got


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
