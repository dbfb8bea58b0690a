"""Referring expressions on maps with attributes and long proper names (data/referring/referring.jsonl).

Every record says what each place mention must denote, or that the robot must ask (offering at least the
listed places) and which place the given answer settles it to.
"""

from __future__ import annotations

import json
from functools import cache
from pathlib import Path

import pytest

from clarinav.language import ground, match_answer
from clarinav.language.grounding.synonyms import _embedder
from clarinav.world import World, load_world

DATA = Path(__file__).resolve().parents[3] / "data" / "referring"
ALL = [json.loads(line) for line in (DATA / "referring.jsonl").read_text(encoding="utf-8").splitlines() if line]
RECORDS = [record for record in ALL if "mentions" in record]
ASKING = ("unknown", "ambiguous")


@cache
def world(name: str) -> World:
    return load_world(DATA / "worlds" / f"{name}.yaml")


@pytest.mark.parametrize("record", RECORDS, ids=[r["id"] for r in RECORDS])
def test_record(record):
    if record.get("needs") == "minilm" and _embedder() is None:
        pytest.skip("the MiniLM model package is not installed")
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
