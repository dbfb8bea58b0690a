"""Paraphrases are deterministic, keep the marked spans intact and keep the temporal meaning."""

from __future__ import annotations

import random

import pytest

from clarinav.datasets.augment import MARK, paraphrases, politeness, reorder, strip_marks, synonym, typo

SEEDS = [
    "Go to [the room] and then pass by the red room.",
    "Before going to the kitchen, stop by [the lab].",
    "Visit [my favourite room], then come back to the lobby.",
    "Never enter the server room and go to [the meeting room] first.",
    "[The room where I left my keys] is where you should go.",
]


@pytest.mark.parametrize("seed", SEEDS)
def test_paraphrases_are_deterministic_distinct_and_keep_spans(seed):
    first = paraphrases(seed, 6, "group-1")
    assert first == paraphrases(seed, 6, "group-1")
    texts = [text for text, _ in first]
    assert len(set(texts)) == len(texts) and seed not in texts
    original = [s.lower() for s in MARK.findall(seed)]
    for text, _ in first:
        assert [s.lower() for s in MARK.findall(text)] == original
        plain, offsets = strip_marks(text)
        assert [plain[a:b].lower() for a, b in offsets] == original


def test_strip_marks_offsets():
    assert strip_marks("go to [the room] then [the lab]") == ("go to the room then the lab", [(6, 14), (20, 27)])


def test_reorder_keeps_the_order_of_events():
    rng = random.Random(0)
    results = {reorder("Go to the kitchen and then visit [the lab].", rng) for _ in range(20)}
    assert results == {"After going to the kitchen, visit [the lab].", "Before visiting [the lab], go to the kitchen."}
    assert (
        reorder("Before going to the kitchen, stop by the lab.", rng) == "Stop by the lab, and then go to the kitchen."
    )
    assert reorder("Go to the lab, the kitchen, then the lobby.", rng) is None


def test_politeness_wraps_imperatives_only_with_imperative_frames():
    rng = random.Random(3)
    wrapped = {politeness("Go to the lab.", rng) for _ in range(40)}
    assert "Could you please go to the lab?" in wrapped or "Can you go to the lab?" in wrapped
    statements = {politeness("[My favourite room] is where you go.", rng) for _ in range(40)}
    assert not any(s.startswith(("Could you", "Can you", "Kindly")) for s in statements)


def test_synonym_and_typo_leave_spans_alone():
    rng = random.Random(5)
    for _ in range(30):
        swapped = synonym("Go to [the room to go to] and then return to the lobby.", rng)
        assert swapped is not None and "[the room to go to]" in swapped
        misspelt = typo("[Everything inside] stays untouched here", rng)
        assert misspelt is not None and misspelt.startswith("[Everything inside]")
