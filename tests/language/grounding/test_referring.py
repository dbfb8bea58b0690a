"""Referring expressions on maps with attributes and long proper names (data/referring/referring.jsonl).

Every record says what each place mention must denote, or that the robot must ask (offering at least the
listed places) and which place the given answer settles it to.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from clarinav.language.grounding.synonyms import _embedder

DATA = Path(__file__).resolve().parents[3] / "data" / "referring"
ALL = [json.loads(line) for line in (DATA / "referring.jsonl").read_text(encoding="utf-8").splitlines() if line]
RECORDS = [record for record in ALL if "mentions" in record]


@pytest.mark.parametrize("record", RECORDS, ids=[r["id"] for r in RECORDS])
def test_record(record, check_mentions):
    if record.get("needs") == "minilm" and _embedder() is None:
        pytest.skip("the MiniLM model package is not installed")
    check_mentions(record)
