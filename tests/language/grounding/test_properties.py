"""Properties that hold for any text: no crash, valid non-overlapping spans in text order."""

from __future__ import annotations

from pathlib import Path

from hypothesis import given, settings
from hypothesis import strategies as st

from clarinav.language import describe, ground, match_answer
from clarinav.world import load_world

WORLDS = Path(__file__).resolve().parents[3] / "worlds"
MAPS = [load_world(WORLDS / f"{name}.yaml") for name in ("paper", "office", "house")]
STATUSES = {"resolved", "ambiguous", "unknown", "collective", "any", "preference"}

WORDS = st.sampled_from(
    [
        "the",
        "a",
        "my",
        "both",
        "all",
        "one",
        "of",
        "room",
        "rooms",
        "red",
        "blue",
        "big",
        "meeting",
        "A",
        "B",
        "office",
        "Ana's",
        "kitchen",
        "kitchn",
        "bedroom",
        "bathrooms",
        "where",
        "I",
        "like",
        "most",
        "usually",
        "read",
        "avoid",
        "never",
        "don't",
        "and",
        "or",
        "then",
        ",",
        ".",
        "go",
        "to",
        "favourite",
        "that",
        "is",
        "not",
        "kids'",
        "lab",
        "-",
        "'",
        "either",
        "any",
        "101",
        "two",
        "one",
        "spot",
        "place",
        "the",
        "of",
    ]
)
SENTENCES = st.one_of(st.text(max_size=80), st.lists(WORDS, max_size=25).map(" ".join))


@settings(max_examples=300, deadline=None, derandomize=True)
@given(text=SENTENCES, world_index=st.integers(0, len(MAPS) - 1))
def test_any_text_grounds_to_valid_spans(text, world_index):
    world = MAPS[world_index]
    grounding = ground(text, world)
    previous_end = 0
    for mention in grounding.mentions:
        assert previous_end <= mention.start < mention.end <= len(text)
        assert text[mention.start : mention.end] == mention.text
        assert mention.status in STATUSES
        assert all(world.has(region) for region in mention.candidates)
        assert len(set(mention.candidates)) == len(mention.candidates)
        if mention.status == "resolved":
            assert len(mention.candidates) == 1
        if mention.status == "preference":
            assert mention.preference_key
        elif mention.preference_key is not None:
            assert mention.status == "resolved"
        previous_end = mention.end


@settings(max_examples=150, deadline=None, derandomize=True)
@given(answer=SENTENCES, world_index=st.integers(0, len(MAPS) - 1), data=st.data())
def test_any_answer_picks_known_regions(answer, world_index, data):
    world = MAPS[world_index]
    candidates = data.draw(st.lists(st.sampled_from(world.ids), min_size=1, max_size=4, unique=True))
    picked = match_answer(answer, candidates, world)
    assert all(world.has(region) for region in picked)
    assert len(set(picked)) == len(picked)
    assert describe(candidates, world)
