"""Fixtures of the grounding tests: the check both referring-record suites share (each place mention of a
record's text is what the record says)."""

from __future__ import annotations

from collections.abc import Callable
from functools import cache
from pathlib import Path

import pytest

from clarinav.language import ground, match_answer
from clarinav.world import World, load_world

DATA = Path(__file__).resolve().parents[3] / "data" / "referring"
ASKING = ("unknown", "ambiguous")


@cache
def world(name: str) -> World:
    return load_world(DATA / "worlds" / f"{name}.yaml")


def _check_mentions(record: dict) -> None:
    """A resolved mention has the record's status and regions; an asked one offers the listed places and the
    record's answer settles it."""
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


@pytest.fixture
def check_mentions() -> Callable[[dict], None]:
    return _check_mentions
