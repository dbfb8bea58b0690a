"""The kind-noun records (data/referring/kinds*.jsonl, benchmarks/kinds.py): floors on right and wrong.

Each record names one place by its kind on a map of long proper names; its gold is one place (resolved),
several (the robot must ask, offering them) or none (unknown). The floors sit a little under what the
grounding scores now (docs/grounding.md), so a change that grounds more phrases wrong, or asks or drops more,
fails here."""

from __future__ import annotations

import collections
import json
from functools import cache
from pathlib import Path

import pytest

from clarinav.language import ground
from clarinav.world import World, load_world

DATA = Path(__file__).resolve().parents[3] / "data" / "referring"
# file -> (lowest share right, most records grounded to a wrong place, most records dropped)
FLOORS = {"kinds.jsonl": (0.83, 6, 8), "kinds_check.jsonl": (0.82, 3, 1),
          "kinds_brands.jsonl": (0.82, 4, 5), "kinds_brands_check.jsonl": (0.83, 2, 5)}


@cache
def world(name: str) -> World:
    return load_world(DATA / "worlds" / f"{name}.yaml")


def outcome(record: dict) -> str:
    """right / asked / wrong / dropped, as benchmarks/kinds.py counts them."""
    mentions = ground(record["text"], world(record["world"])).mentions
    last = record["phrase"].split()[-1].lower()
    mention = next((m for m in mentions if last in m.text.lower()), mentions[0] if len(mentions) == 1 else None)
    gold = record["mention"]
    if mention is None:
        return "dropped"
    offered, asking = set(mention.candidates), mention.status in ("ambiguous", "unknown")
    if gold["status"] == "unknown":
        return "right" if mention.status == "unknown" and not offered else "asked" if asking else "wrong"
    if not offered:
        return "dropped"
    wanted = set(gold.get("offers") or gold["regions"])
    if gold["status"] == "ask":
        return "right" if asking and wanted <= offered else "asked" if asking and wanted & offered else "wrong"
    if mention.status == "resolved" and offered == wanted:
        return "right"
    return "asked" if asking and wanted <= offered else "wrong"


@pytest.mark.parametrize("name", sorted(FLOORS))
def test_kind_nouns_are_grounded_or_asked_about(name):
    records = [json.loads(line) for line in (DATA / name).read_text(encoding="utf-8").splitlines() if line]
    counts = collections.Counter(outcome(r) for r in records)
    right, wrong, dropped = FLOORS[name]
    assert counts["right"] / len(records) >= right, counts
    assert counts["wrong"] <= wrong, counts
    assert counts["dropped"] <= dropped, counts
