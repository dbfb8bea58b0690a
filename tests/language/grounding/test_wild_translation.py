"""Instructions in four styles on worlds written for them (data/referring/wild.jsonl, and wild_check.jsonl,
written after the grounding changes on a fourth world; phrasing.jsonl and its held-out phrasing_check.jsonl for
colloquial, verbose, permission, order, negated-condition, quantifier and self-correction wording; office_school.jsonl
on two attribute-rich maps, written in session 9 before its changes; house_dorm_wing.jsonl on a two-floor house, a
residence-hall floor and a two-floor school wing, written in session 10 before its changes), translated end to end: a record with "ltl" must give a Spot-equivalent formula, one with "expect": "ask" must be refused or
reported ambiguous. Records marked "open" say why they still fail and are strict xfails, so one that starts
passing is noticed; "unstable" ones (read by a learned model near its threshold) may be refused
but never translated wrong. `benchmarks/referring.py` prints the same records as a table per kind and style.
"""

from __future__ import annotations

import json
from functools import cache
from pathlib import Path

import pytest

from clarinav.errors import ClarinavError
from clarinav.language.grounding.synonyms import _embedder
from clarinav.language.translate import translate
from clarinav.world import World, load_world

spot = pytest.importorskip("spot")

DATA = Path(__file__).resolve().parents[3] / "data" / "referring"
RECORDS = [json.loads(line) for name in ("wild.jsonl", "wild_check.jsonl", "scope.jsonl", "hues.jsonl", "phrasing.jsonl",
                                         "phrasing_check.jsonl", "office_school.jsonl", "house_dorm_wing.jsonl",
                                         "library_daycare.jsonl")
           for line in (DATA / name).read_text(encoding="utf-8").splitlines() if line]


@cache
def world(name: str) -> World:
    return load_world(DATA / "worlds" / f"{name}.yaml")


@cache
def detector():  # type: ignore[no-untyped-def]
    from clarinav.language.ambiguity import AmbiguityDetector

    return AmbiguityDetector.load_default()


def _param(record: dict) -> object:
    marks = [pytest.mark.xfail(reason=record["open"], strict=True)] if "open" in record else []
    return pytest.param(record, id=record["id"], marks=marks)


@pytest.mark.parametrize("record", [_param(r) for r in RECORDS])
def test_wild_record(record):
    if _embedder() is None and record["kind"] == "synonym":
        pytest.skip("the MiniLM model package is not installed")
    place = world(record["world"])
    try:
        got = translate(record["text"], place).ltl
    except ClarinavError:
        got = None
    if "ltl" in record and "unstable" in record:
        # read near the model's threshold (the record says why): a refusal is allowed, a wrong formula never
        assert got is None or spot.are_equivalent(spot.formula(got), spot.formula(record["ltl"])), got
    elif "ltl" in record:
        assert got is not None and spot.are_equivalent(spot.formula(got), spot.formula(record["ltl"])), got
    else:
        assert got is None or detector().analyze(record["text"], place).ambiguous, got


def test_styles_and_kinds_are_covered():
    assert {"terse", "polite", "verbose", "colloquial"} <= {r["style"] for r in RECORDS}
    assert {"colour", "synonym", "attribute", "quantifier", "colloquial", "proper_name"} <= {r["kind"] for r in RECORDS}
    assert len({r["world"] for r in RECORDS}) >= 2
