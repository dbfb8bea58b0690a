"""Framing said plainly (framing.py): each rewrite of a lifted sentence, and the translations it gives on a map,
including the ones that must not change (no place added, dropped or reordered beyond what the framing says)."""

from __future__ import annotations

from pathlib import Path

import pytest

from clarinav.language.translate import translate
from clarinav.language.translate.framing import reframe
from clarinav.world import load_world

spot = pytest.importorskip("spot")
WORLD = load_world(Path(__file__).resolve().parents[3] / "data" / "referring" / "worlds" / "maple_house.yaml")


@pytest.mark.parametrize(("lifted", "plain"), [
    ("I'd be grateful if at some point during your run you could stop by ph0.", "at some point during your run stop by ph0."),
    ("If you could find the time to make your way to ph0, that would be lovely.", "make your way to ph0."),
    ("your final destination is ph0 , but visit ph1 first", "visit ph1 , then finally go to ph0"),
    ("go to ph0 , but before anything else stop by ph1", "first stop by ph1 , then go to ph0"),
    ("go to ph0 , then ph1 , and last but not least ph2", "go to ph0 , then ph1 , and finally ph2"),
    ("visit not only ph0 but also ph1", "visit ph0 and ph1"),
    ("if you haven't been to ph0 , don't go into ph1", "don't go into ph1 until you have been to ph0"),
    ("unless you've visited ph0 , stay out of ph1", "stay out of ph1 until you have been to ph0"),
    ("if ph0 hasn't been visited yet , stay away from ph1", "stay away from ph1 until you have been to ph0"),
    ("don't bother with ph0 , just hit ph1", "avoid ph0 , just hit ph1"),
    ("initiate from ph0 and conclude at ph1", "start from ph0 and end at ph1"),
    ("a detour to ph0 should be avoided while you go to ph1", "avoid ph0 while you go to ph1"),
    ("ph0 is to be excluded", "avoid ph0"),
    ("go to ph0 and then come see me in ph1", "go to ph0 and then go to ph1"),
    ("it's not a problem to go through ph0 , just reach ph1", "you may go through ph0 , just reach ph1"),
    ("avoid ph0 . actually, you may go through ph0 , but end in ph1", "you may go through ph0 , but end in ph1"),
    ("stop by ph0 during your rounds", "stop by ph0"),  # one visit, not a patrol
    ("during your rounds , please check ph0", "please check ph0"),
    ("go to ph0 at your earliest convenience", "go to ph0"),
    ("ph0 is locked today. Avoid it. Go to ph1 .", "Avoid ph0. Go to ph1 ."),  # one place before "it"
    ("ph0 is next to ph1. Avoid it.", "ph0 is next to ph1. Avoid it."),  # two: "it" stays unread
    ("kick off in ph0 and round things out in ph1", "kick off in ph0 and finish in ph1"),
    ("your job today is to check ph0 , and to stay out of ph1", "check ph0 , and stay out of ph1"),
    ("when you have finished in ph0 , go up to ph1", "first go to ph0 , then go up to ph1"),
    ("first go to ph0 , then i'd like you to go up to ph1", "first go to ph0 , then go up to ph1"),
    ("stop at ph0 x3 and ph1 ×2", "stop at ph0 three times and ph1 twice"),  # counts written as multiplication
    ("do ph0 4x , then 2x ph1", "do ph0 four times , then ph1 twice"),
    ("check ph0 and ph1 . Keep it up!", "check ph0 and ph1 . Repeat this forever."),  # a last sentence: ongoing
    ("ph0 then ph1 . and please keep doing that all day", "ph0 then ph1 . Repeat this forever."),
])
def test_framing_is_said_plainly(lifted, plain):
    assert reframe(lifted) == plain


@pytest.mark.parametrize("lifted", [
    "go to ph0 , then ph1",
    "if you reach ph0 , you may go to ph1",
    "avoid ph0 . you may go through ph1 , but end in ph2",  # the permission is about another place
    "if you haven't been to ph0 , go to ph1",  # no prohibition: not a past-avoidance rule
    "avoid ph0 but visit ph1 first",
    "go to ph0 and keep it up with ph1",  # not a sentence of its own
    "take box 2 x 3 to ph0",  # a multiplication with no place before it
])
def test_a_sentence_without_framing_is_unchanged(lifted):
    assert reframe(lifted) == " ".join(lifted.split())


@pytest.mark.parametrize(("text", "ltl"), [
    ("if you haven't been to the kitchen, don't go into the garage", "!garage U kitchen"),
    ("Until you have visited the kitchen, the garage is off limits.", "!garage U kitchen"),
    ("I'd be grateful if at some point during your run you could stop by the dining room.", "F dining_room"),
    ("go to the garage, but before anything else stop by the kitchen", "F(kitchen & F garage)"),
    ("go to the kitchen, then the lounge, and last but not least the nursery", "F(kitchen & F(living_room & F nursery))"),
    ("no problem if you go through the kitchen, just reach the dining room", "F dining_room"),
    ("avoid the garage. actually, you may go through the garage if you need to, but end in the study", "F study"),
    ("I must insist that the garage remains unvisited.", "G !garage"),
    ("you may not enter the garage", "G !garage"),
    ("Check the study and the garage. Keep it up.", "G F study & G F garage"),
    ("Go to the kitchen, then the study. Keep doing that.", "G F(kitchen & F study)"),
    ("the garage x2", "F(garage & (garage U (!garage & (!garage U F garage)))) & !F(garage & (garage U (!garage & (!garage U "
                      "F(garage & (garage U (!garage & (!garage U F garage)))))))) & F G !garage"),
])
def test_framed_instructions_translate(text, ltl):
    got = translate(text, WORLD).ltl
    assert spot.are_equivalent(spot.formula(got), spot.formula(ltl)), got
