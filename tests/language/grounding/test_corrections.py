"""Self-corrections: the retracted words are blanked (offsets kept), grounded by no mention, and left out of
the translation; markers that do not correct anything retract nothing."""

from __future__ import annotations

from pathlib import Path

import pytest

from clarinav.language import ground
from clarinav.language.grounding.corrections import retracted_spans, without_retractions
from clarinav.language.translate import translate
from clarinav.world import load_world

WORLD = load_world(Path(__file__).resolve().parents[3] / "data" / "referring" / "worlds" / "maple_house.yaml")


@pytest.mark.parametrize(("text", "kept"), [
    ("go to the pink — sorry, the orange bedroom", "go to the orange bedroom"),
    ("head to the kitchen, I mean the dining room", "head to the dining room"),
    ("go to the red, no wait, the blue room downstairs", "go to the blue room downstairs"),
    ("visit the study, er, sorry, the garage", "visit the garage"),
    ("avoid the nursery -- sorry, I meant the guest room", "avoid the guest room"),
    ("head to Kai's, no, Eva's office", "head to Eva's office"),
    ("go to the garage, actually no, go to the lounge", "go to the lounge"),
    ("go to the kitchen, then the den... sorry, the study", "go to the kitchen, then the study"),
    ("Go to the den. Sorry, go to the study", "go to the study"),
])
def test_the_retracted_words_are_blanked(text, kept):
    said = without_retractions(text)
    assert len(said) == len(text)
    assert " ".join(said.split()) == kept


@pytest.mark.parametrize("text", [
    "sorry to bother you, go to the den",
    "go to the den, I mean it",
    "go to the den, no smoking",
    "go to the den, sorry about that",
    "Go to the den. Sorry, also the study",
    "avoid the kitchen, sorry",
])
def test_a_marker_that_replaces_nothing_retracts_nothing(text):
    assert retracted_spans(text) == ()


def test_a_retracted_place_is_not_grounded_nor_translated():
    text = "go to the pink — sorry, the orange bedroom"
    mentions = ground(text, WORLD).mentions
    assert [m.candidates for m in mentions] == [("bed_milo",)]
    assert translate(text, WORLD).ltl == "F bed_milo"
    assert translate("avoid the nursery, sorry, I meant the guest room", WORLD).ltl == "G !guest_room"
