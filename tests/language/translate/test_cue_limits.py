"""The cue rules do not claim wordings they cannot tell apart from another meaning (the CleanUp cross-validation lost
27 texts to them): a condition on the trip towards a place is no trigger, a route said as a condition is the
grammar's "via" as much as a precedence, and goals offered as alternatives for a route fit no pattern over every
goal; and a negated description whose apostrophe was lost
("the room that isnt green") still names the room it excludes. Wordings written for this test."""

from __future__ import annotations

import pytest

from clarinav.language.translate.lifting import lift_instruction
from clarinav.language.translate.recognise import recognise
from clarinav.resources import worlds_dir
from clarinav.world import load_world


@pytest.mark.parametrize("lifted", [
    "steer clear of ph0 when walking to ph1",
    "avoid ph0 if you are heading towards ph1",
    "keep out of ph0 whenever making your way to ph1",
])
def test_a_condition_on_the_way_to_a_place_is_no_trigger(lifted: str) -> None:
    reading = recognise(lifted)
    assert reading is None or reading.pattern not in ("future_avoidance", "delayed_reaction", "prompt_reaction")


@pytest.mark.parametrize("lifted, pattern, places", [
    ("once you have reached ph1 , never enter ph0", "future_avoidance", ("p1", "p0")),
    ("whenever you go to ph0 , go to ph1 next", "prompt_reaction", ("p0", "p1")),
    ("after going to ph0 , you may never set foot in ph1 again", "future_avoidance", ("p0", "p1")),
])
def test_triggers_on_reaching_a_place_still_read(lifted: str, pattern: str, places: tuple[str, ...]) -> None:
    reading = recognise(lifted)
    assert reading is not None and (reading.pattern, reading.places) == (pattern, places)


@pytest.mark.parametrize("lifted", [
    "walk down the corridor to ph0 but only if the route takes you via ph1",
    "head across the yard into ph0 , but only if you pass through ph1 on the way",
])
def test_a_route_said_as_a_condition_is_weak_and_keeps_its_destination(lifted: str) -> None:
    reading = recognise(lifted)
    assert reading is not None and reading.weak
    assert reading.pattern != "past_avoidance"  # the destination is asked for, not only allowed
    assert "p0" in reading.places


def test_a_permission_bounded_by_a_place_is_still_past_avoidance() -> None:
    reading = recognise("you may only enter ph0 once you have been to ph1")
    assert reading is not None and reading.pattern == "past_avoidance" and not reading.weak


@pytest.mark.parametrize("lifted", [
    "go into ph0 but only if you pass through ph1 or ph2 first",
    "head to ph0 via either ph1 or ph2 , in that order",
])
def test_alternative_goals_get_no_pattern(lifted: str) -> None:
    assert recognise(lifted) is None


def test_avoided_alternatives_and_conditions_joined_by_or_still_read() -> None:
    reading = recognise("never enter ph0 or ph1")
    assert reading is not None and reading.pattern == "global_avoidance"
    reading = recognise("go to ph0 , ph1 and ph2 in this order , never reaching ph1 before ph0 or ph2 before ph1")
    assert reading is not None and reading.pattern == "ordered_visit"


@pytest.mark.parametrize("text", ["head into the room that isnt yellow , then the blue room",
                                  "head into the room that isn't yellow , then the blue room"])
def test_a_negated_description_without_its_apostrophe_names_the_excluded_room(text: str) -> None:
    world = load_world(worlds_dir() / "cleanup.yaml")
    lifted = lift_instruction(text, world, skip_unknown=True)
    assert lifted.lifted == "head into the room that is not ph0 , then ph1"
    assert [(slot.ids, slot.negated) for slot in lifted.slots] == [(("yellow_room",), True), (("blue_room",), False)]
