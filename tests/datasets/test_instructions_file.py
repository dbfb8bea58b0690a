"""The committed data/instructions.jsonl: sizes, validity against the worlds, and map-dependent pairs."""

from __future__ import annotations

import importlib.util
from collections import Counter, defaultdict
from functools import cache
from pathlib import Path

import pytest

from clarinav.datasets import DEFAULT_INSTRUCTIONS, load_instructions
from clarinav.world import load_world

REPO = Path(__file__).resolve().parents[2]
MINIMUM = {"ambiguous": 450, "clear": 450, "preference": 170}


@cache
def records():
    return tuple(load_instructions())


@cache
def world(name: str):
    return load_world(REPO / "worlds" / f"{name}.yaml")


def test_sizes_and_worlds():
    counts = Counter(r.label for r in records())
    for label, minimum in MINIMUM.items():
        assert counts[label] >= minimum, (label, counts[label])
    assert len({r.world for r in records()}) >= 4
    assert {"paper", "office", "house", "studio"} <= {r.world for r in records()}
    assert all(r.source == "ours" for r in records())


def test_every_region_id_exists_in_its_world():
    for record in records():
        ids = set(world(record.world).ids)
        used = {c for s in record.spans for c in s.candidates} | {x for a in record.answers for x in a.regions}
        assert used <= ids, (record.id, used - ids)


def test_candidates_are_places_the_robot_can_reach():
    for record in records():
        reachable = world(record.world).reachable()
        for span in record.spans:
            assert set(span.candidates) <= reachable, (record.id, set(span.candidates) - reachable)


def test_spans_index_the_text_and_groups_are_set():
    for record in records():
        assert record.group.strip()
        for span in record.spans:
            assert record.text[span.start : span.end] == span.text


def test_unclear_records_have_question_answers_and_rewrites():
    for record in records():
        if record.label == "clear":
            assert not record.spans and not record.answers
            continue
        assert record.question and record.question.endswith("?")
        assert record.answers
        for answer in record.answers:
            assert answer.rewrite.strip() and answer.rewrite != record.text
            assert len(answer.regions) == len(record.spans)
            for region, span in zip(answer.regions, record.spans, strict=True):
                assert region in span.candidates
        if record.label == "preference":
            assert record.preference_key
        else:
            assert record.preference_key is None
            assert any(len(s.candidates) > 1 for s in record.spans)


def test_map_dependent_pairs_exist():
    labels = defaultdict(dict)
    for record in records():
        labels[" ".join(record.text.lower().split())][record.world] = record.label
    pairs = [
        text for text, by_world in labels.items() if "clear" in by_world.values() and "ambiguous" in by_world.values()
    ]
    assert len(pairs) >= 20
    assert labels["go to the meeting room."] == {"office": "ambiguous", "studio": "clear"}


def test_group_paraphrases_stay_on_one_label_per_world():
    seen = defaultdict(set)
    for record in records():
        seen[(record.group, record.world)].add(record.label)
    assert all(len(labels) == 1 for labels in seen.values())


@pytest.mark.skipif(importlib.util.find_spec("clarinav.ltl.parse") is None, reason="clarinav.ltl not built")
def test_every_formula_parses_over_the_world_ids():
    from clarinav.ltl.parse import parse

    for record in records():
        formulas = [record.ltl] + [a.ltl for a in record.answers]
        if record.label == "clear":
            assert record.ltl is not None, record.id
        else:
            assert record.ltl is None and all(a.ltl for a in record.answers), record.id
        for formula in formulas:
            if formula is not None:
                assert parse(formula).atoms() <= set(world(record.world).ids), (record.id, formula)


def test_file_is_what_the_seeds_build():
    import runpy

    builder = runpy.run_path(str(REPO / "data" / "build_instructions.py"))
    assert builder["render"](builder["build"]()) == DEFAULT_INSTRUCTIONS.read_text(encoding="utf-8")


def test_rewrites_are_never_texts_labelled_unclear_on_the_same_map():
    labels = {(r.world, " ".join(r.text.lower().split())): r.label for r in records()}
    for record in records():
        for answer in record.answers:
            assert labels.get((record.world, " ".join(answer.rewrite.lower().split())), "clear") == "clear"
