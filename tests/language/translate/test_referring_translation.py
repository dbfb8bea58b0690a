"""Instructions that refer to places by colour, attribute, synonym, quantifier, permission and framing,
translated on maps with attributes (data/referring/referring.jsonl records with "ltl" or "translation").

A record with "ltl" must translate to a formula Spot-equivalent to it; "translation": "ask" must be
refused or reported ambiguous. Records marked "open" say why they still fail, and are strict xfails, so
one that starts passing is noticed.
"""

from __future__ import annotations

import json
from functools import cache
from pathlib import Path

import pytest

from clarinav.language import ground
from clarinav.language.grounding.synonyms import _embedder
from clarinav.language.translate import TranslationError, translate
from clarinav.world import World, load_world

spot = pytest.importorskip("spot")

DATA = Path(__file__).resolve().parents[3] / "data" / "referring"
RECORDS = [r for r in (json.loads(line) for line in (DATA / "referring.jsonl").read_text(encoding="utf-8").splitlines()
                       if line) if "ltl" in r or "translation" in r]


@cache
def world(name: str) -> World:
    return load_world(DATA / "worlds" / f"{name}.yaml")


def _param(record: dict) -> object:
    marks = [pytest.mark.xfail(reason=record["open"], strict=True)] if "open" in record else []
    return pytest.param(record, id=record["id"], marks=marks)


@pytest.mark.parametrize("record", [_param(r) for r in RECORDS])
def test_translation(record):
    if _embedder() is None and record["kind"] == "synonym":
        pytest.skip("the MiniLM model package is not installed")
    place = world(record["world"])
    try:
        got = translate(record["text"], place).ltl
    except TranslationError:
        got = None
    if "ltl" in record:
        assert got is not None and spot.are_equivalent(spot.formula(got), spot.formula(record["ltl"])), got
    else:
        assert got is None or ground(record["text"], place).is_ambiguous, got


def test_every_kind_is_covered():
    kinds = {r["kind"] for r in RECORDS}
    assert {"colour", "attribute", "synonym", "quantifier", "permission", "not_place", "order",
            "contradictory", "ambiguous"} <= kinds
