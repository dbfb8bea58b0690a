"""Negation scope end to end: the translation keeps out of what the sentence negates and of nothing else
("go to X without Y": Y is kept out of until X, the project's reading of "without"; "stay away from X as long
as you haven't been to Y": X until Y, Y a goal). Sentences written for this test on the office map."""

from __future__ import annotations

from pathlib import Path

import pytest

spot = pytest.importorskip("spot")

from clarinav.language.translate import translate
from clarinav.world import load_world

OFFICE = load_world(Path(__file__).resolve().parents[3] / "worlds" / "office.yaml")


@pytest.mark.parametrize(("text", "expected"), [
    ("go to the kitchen without being in the lab", "!lab U kitchen"),
    ("reach the library without ever setting foot in the kitchen", "!kitchen U library"),
    ("head to the lab without passing through the kitchen", "!kitchen U lab"),
    ("Never, at any point, enter the library.", "G !library"),
    ("Do not, under any circumstances, go to the lab", "G !lab"),
    ("stay away from the lab as long as you haven't been to the kitchen", "!lab U kitchen"),
    ("keep out of the library as long as you have not visited the lab", "!library U lab"),
    ("don't go to the lab before the kitchen", "!lab U kitchen"),
    ("avoid the lab but visit the kitchen", "F kitchen & G !lab"),
    ("visit the kitchen, but never the lab", "F kitchen & G !lab"),
    ("I'd love it if you could make your way to the library without passing through the kitchen",
     "!kitchen U library"),
    ("It would be great if you could go to the kitchen.", "F kitchen"),
])
def test_the_formula_keeps_out_of_what_is_negated(text, expected):
    got = translate(text, OFFICE).ltl
    assert spot.are_equivalent(spot.formula(got), spot.formula(expected)), got
