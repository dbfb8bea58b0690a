"""Question wording, rewrites, and reading answers."""

from __future__ import annotations

import pytest

from clarinav.dialog.answers import read_region_answer, read_yes_no
from clarinav.dialog.issues import Issue
from clarinav.dialog.phrases import head_phrase
from clarinav.dialog.wording import clarify_question, embedded_rewrite, preference_question


@pytest.mark.parametrize("span, head", [("the room", "room"), ("the meeting room", "meeting room"),
                                        ("the room where I forgot my keys", "room"), ("there", "")])
def test_head_phrase(span, head):
    assert head_phrase(span) == head


def test_question_quotes_a_long_phrase(worlds):
    issue = Issue("clarify", "the room where we had the meeting", 6, 39, ("red_room", "green_room"), "ambiguous",
                  head="room")
    assert clarify_question(issue, worlds["paper"]).text == (
        "Which room do you mean by 'the room where we had the meeting': the red room or the green room?")


def test_long_option_lists_are_shortened(worlds):
    ids = tuple(r.id for r in worlds["school"].regions)
    question = clarify_question(Issue("clarify", "there", 3, 8, ids, "ambiguous"), worlds["school"])
    assert question.text.startswith("Where do you mean by 'there': ")
    assert f"one of the other {len(ids) - 5} places" in question.text
    assert question.options == ids


def test_preference_questions(worlds):
    rooms = ("red_room", "green_room", "blue_room")
    read = Issue("preference", "where I usually read", 6, 26, rooms, "preference", "reading room")
    assert preference_question(read, worlds["paper"]).text.startswith("Which place is where you usually read: ")
    office = Issue("preference", "my office", 6, 15, rooms, "preference", "my office")
    assert preference_question(office, worlds["paper"]).text.startswith("Which is your office: ")


def test_rewrite_replaces_the_span_and_adds_to_before_there(worlds):
    text = "Go there and pick up the tray"
    issue = Issue("clarify", "there", 3, 8, ("kitchen", "garden"), "ambiguous")
    assert embedded_rewrite(text, issue, ("kitchen",), worlds["house"]) == "Go to the kitchen and pick up the tray"
    text = "The room is where you go"
    issue = Issue("clarify", "The room", 0, 8, ("red_room", "blue_room"), "ambiguous", head="room")
    assert embedded_rewrite(text, issue, ("red_room",), worlds["paper"]).startswith("The red room is")


@pytest.mark.parametrize("reply, chosen", [("the big one", "meeting_room_a"), ("B", "meeting_room_b"),
                                           ("I left it in the lab", None), ("no idea", None)])
def test_region_answers(worlds, reply, chosen):
    assert read_region_answer(reply, ("meeting_room_a", "meeting_room_b"), worlds["office"]).chosen == chosen


@pytest.mark.parametrize("reply, verdict", [("yes", True), ("Yes please", True), ("ok", True), ("no", False),
                                            ("nope, wrong", False), ("maybe", None), ("yes and no", None)])
def test_yes_no(reply, verdict):
    assert read_yes_no(reply) is verdict


def test_answer_in_parts_keeps_the_rest_for_the_next_phrase(worlds):
    bedrooms = ("master_bedroom", "kids_bedroom")
    reading = read_region_answer("the purple one, and the kids' bedroom", bedrooms, worlds["house"])
    assert reading.chosen == "master_bedroom" and reading.rest == "the kids' bedroom"
    assert read_region_answer(reading.rest, bedrooms, worlds["house"]).chosen == "kids_bedroom"


def test_a_short_answer_completes_the_phrase(worlds):
    rooms = ("classroom_1", "classroom_2", "classroom_3")
    assert read_region_answer("2", rooms, worlds["school"], head="classroom").chosen == "classroom_2"
