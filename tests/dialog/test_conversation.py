"""DialogSession as a conversation: errand after errand from where the robot is, references to what was said
and where it has been, control words, corrections, and one grounding per version of the instruction."""

from __future__ import annotations

import json
from collections import Counter

import pytest

from clarinav.dialog import DialogSession, Info, PlanEvent, Question, State


def kinds(events):
    return [e.to_json()["type"] for e in events]


def plans(events):
    return [e.plan for e in events if isinstance(e, PlanEvent)]


def test_each_plan_starts_where_the_previous_one_ended(make_session, worlds):
    session = make_session("office")
    [first] = plans(session.reply("Go to the kitchen"))
    assert first["regions"][0] == worlds["office"].start_region
    [second] = plans(session.reply("Go to the lab"))
    assert second["regions"][0] == first["regions"][-1] == "kitchen"
    assert second["waypoints"][0] == first["waypoints"][-1]
    [third] = plans(session.reply("go back to where you started"))
    assert third["ltl"] == "F lobby" and third["regions"][0] == second["regions"][-1]
    assert session.position.region == "lobby" and not session.finished
    assert [e.outcome for e in session.errands] == ["plan", "plan", "plan"]


def test_the_other_of_two_candidates_is_planned_without_a_question(make_session):
    session = make_session("office")
    [question] = session.reply("Go to the meeting room")
    assert question.options == ("meeting_room_a", "meeting_room_b")
    session.reply("the big one")
    events = session.reply("now go to the other one")
    assert kinds(events) == ["spec", "plan"] and events[0].ltl == "F meeting_room_b"
    assert kinds(session.reply("go to the other meeting room")) == ["spec", "plan"]
    assert session.spec["ltl"] == "F meeting_room_a"


def test_there_and_the_same_room_refer_to_the_last_place_named(make_session):
    session = make_session("office")
    session.reply("Go to the kitchen")
    session.reply("Go to the lab")
    assert session.reply("go there")[0].ltl == "F lab"
    session.reply("you are in the lobby")
    assert session.reply("go to the same room")[0].ltl == "F lab"


def test_here_back_and_where_you_were_follow_the_robots_trail(make_session):
    session = make_session("office")
    session.reply("Go to the kitchen")
    events = session.reply("Go to the lab and come back here afterwards")
    assert events[0].ltl == "F(lab & F kitchen)" and plans(events)[0]["regions"][0] == "kitchen"
    session.reply("Go to the library")
    assert session.reply("go back")[0].ltl == "F kitchen"
    assert session.reply("go back to where you were")[0].ltl == "F library"
    assert session.reply("go back to where you started")[0].ltl == "F lobby"


def test_do_the_same_for_another_place_and_and_then(make_session):
    session = make_session("office")
    assert session.reply("Go to meeting room A and avoid the kitchen")[0].ltl == "F meeting_room_a & G !kitchen"
    events = session.reply("do the same for meeting room B")
    assert events[0].ltl == "F meeting_room_b & G !kitchen"
    then = session.reply("and then the lab")
    assert then[0].ltl == "F lab" and plans(then)[0]["regions"][0] == plans(events)[0]["regions"][-1]


def test_position_can_be_set_and_asked(make_session):
    session = make_session("office")
    [where] = session.reply("where are you?")
    assert isinstance(where, Info) and where.kind == "position" and where.details["region"] == "lobby"
    [moved] = session.reply("you are in the lab now")
    assert moved.details["region"] == "lab" and session.position.region == "lab"
    assert plans(session.reply("Go to the kitchen"))[0]["regions"][0] == "lab"
    [question] = session.reply("You're in the meeting room")
    assert question.options == ("meeting_room_a", "meeting_room_b")
    [moved] = session.reply("B")
    assert moved.details["region"] == "meeting_room_b" and session.state is State.AWAIT_INSTRUCTION


@pytest.mark.parametrize("word", ["cancel", "stop", "never mind", "Stop, please."])
def test_control_words_drop_the_errand_in_progress(make_session, word):
    session = make_session("office", confirm=True)
    session.reply("Go to the meeting room")
    [said] = session.reply(word)
    assert isinstance(said, Info) and said.kind == "cancelled" and "Go to the meeting room" in said.text
    assert session.state is State.AWAIT_INSTRUCTION and session.outcome == "cancelled"
    session.reply("Go to my favourite room")
    assert session.reply(word)[0].kind == "cancelled"
    session.reply("Go to the kitchen")
    assert session.reply(word)[0].kind == "cancelled" and session.spec is not None
    assert kinds(session.reply("Go to the lab")) == ["spec", "question"]
    assert session.asked["confirm"] == 1


def test_a_side_question_mid_errand_is_answered_and_the_question_asked_again(make_session):
    session = make_session("office")
    [question] = session.reply("Go to the meeting room")
    where, again = session.reply("where are you?")
    assert where.kind == "position" and again == question and session.asked["clarify"] == 1
    assert session.reply("the big one")[0].ltl == "F meeting_room_a"


def test_memory_is_listed_and_forgotten(make_session, store):
    session = make_session("office")
    [told] = session.reply("what do you remember about me?")
    assert told.kind == "memory" and told.details["preferences"] == []
    session.reply("Go to my favourite room")
    session.reply("the library")
    [told] = session.reply("What do you remember about me?")
    assert told.details["preferences"] == [{"key": "favourite room", "regions": ["library"]}]
    assert "library" in told.text
    [forgot] = session.reply("forget my favourite room")
    assert forgot.kind == "forgotten" and forgot.details["removed"] == 1
    assert store.get("alice", "favourite room", "office") is None
    assert session.reply("Go to my favourite room")[0].kind == "preference"


def test_no_control_word_is_read_as_a_place(make_session):
    session = make_session("office")
    for word in ("cancel", "stop", "never mind", "where are you?", "what do you remember about me?"):
        assert all(not isinstance(e, Question) for e in session.reply(word)), word
    assert session.errands == [] and session.rewrites == []


def test_a_correction_after_a_plan_replans_from_the_same_place(make_session):
    session = make_session("office")
    session.reply("Go to the kitchen")
    session.reply("Go to the meeting room")
    session.reply("the big one")
    info, spec, plan = session.reply("no, I meant the small one")
    assert info.kind == "correction" and spec.ltl == "F meeting_room_b"
    assert plan.plan["regions"][0] == "kitchen"
    assert [e.outcome for e in session.errands] == ["plan", "corrected", "plan"]
    assert [p.region for p in session.trail] == ["lobby", "kitchen", session.position.region]


def test_not_that_one_after_a_spec_replaces_it(make_session):
    session = make_session("office", confirm=True)
    session.reply("Go to the meeting room and then the kitchen")
    session.reply("A")
    info, spec, confirm = session.reply("not that one")
    assert spec.ltl == "F(meeting_room_b & F kitchen)" and confirm.kind == "confirm"
    assert kinds(session.reply("yes")) == ["plan"]


def test_a_correction_naming_a_place_outside_the_options_is_taken(make_session):
    session = make_session("office")
    session.reply("Go to the kitchen")
    info, spec, _ = session.reply("no, I meant the library")
    assert spec.ltl == "F library" and info.details == {"replaced": "kitchen", "region": "library"}


def test_a_preference_question_never_offers_a_place_the_instruction_avoids(make_session, store):
    session = make_session()
    [question] = session.reply("Go to my favourite room and avoid the blue room")
    assert question.kind == "preference" and "blue_room" not in question.options and "blue room" not in question.text
    store.set("alice", "favourite room", ["blue_room"], "paper", "the blue one")
    [failure] = make_session().reply("Go to my favourite room and avoid the blue room")
    assert failure.to_json()["type"] == "infeasible" and "blue room" in failure.reason and "avoid" in failure.reason


def test_preferences_are_asked_once_per_user_and_map_across_errands(make_session):
    session = make_session("office")
    assert session.reply("Go to my favourite room")[0].kind == "preference"
    session.reply("the library")
    assert kinds(session.reply("Go to the kitchen, then my favourite room")) == ["spec", "plan"]


def test_the_session_ends_only_when_told(make_session):
    session = make_session("office")
    session.reply("Go to the kitchen")
    assert not session.finished
    [bye] = session.reply("exit")
    assert bye.kind == "ended" and session.finished and session.state is State.ENDED
    assert session.end() == []
    other = make_session("office")
    other.reply("Go to the meeting room")
    [bye] = other.end()
    assert bye.kind == "ended" and other.outcome == "cancelled"


def test_the_conversation_round_trips_through_its_stored_state(make_session, store, detector, translator, worlds):
    session = make_session("office")
    session.reply("Go to the meeting room")
    session.reply("the big one")
    session.reply("you are in the kitchen")
    saved = json.loads(json.dumps(session.to_state()))
    resumed = DialogSession.from_state(saved, worlds["office"], store=store, detector=detector, translator=translator)
    assert resumed.to_state() == saved
    events = resumed.reply("now the other one")
    assert events[0].ltl == "F meeting_room_b" and plans(events)[0]["regions"][0] == "kitchen"
    assert resumed.reply("go back")[0].ltl == "F kitchen"


@pytest.mark.parametrize("world, turns", [
    ("paper", ["Go to the room, then my favourite room, and avoid the blue room", "the green one", "the red room",
               "yes"]),
    ("office", ["Go to the meeting room and then come back to the lobby", "the big one", "yes"]),
])
def test_each_text_of_a_conversation_is_grounded_once(make_session, monkeypatch, world, turns):
    """Every version of the instruction and every answer is grounded exactly once, however `ground` was imported:
    the count is taken inside ground() itself (its one call of the tokeniser)."""
    import sys

    import clarinav.language.grounding  # noqa: F401  (loads the module the next line looks up)

    module = sys.modules["clarinav.language.grounding.ground"]
    grounded: list[str] = []
    tokenize = module.tokenize

    def counting(text):
        grounded.append(text)
        return tokenize(text)

    monkeypatch.setattr(module, "tokenize", counting)
    session = make_session(world, confirm=True)
    for turn in turns:
        session.reply(turn)
    assert session.outcome == "plan"
    assert {session.instruction, *session.rewrites} <= set(grounded)
    assert [text for text, times in Counter(grounded).items() if times > 1] == [], grounded


class PatrolTranslator:
    """The grammar translator, except that "patrol" means visiting the lab and the kitchen forever."""

    name = "patrol"

    def __init__(self, inner):
        self.inner = inner

    def translate(self, text, world):
        from clarinav.language.translate import Translation
        from clarinav.ltl import parse

        if "patrol" not in text:
            return self.inner.translate(text, world)
        ltl = "G F lab & G F kitchen"
        return Translation(ltl, parse(ltl), "Visit the lab and the kitchen again and again.", self.name)


def test_an_ongoing_task_leaves_the_robot_where_its_trace_ends(make_session, translator):
    session = make_session("office", translator=PatrolTranslator(translator))
    [_, patrol] = session.reply("patrol the lab and the kitchen")
    assert patrol.plan["cycle"] and session.errands[-1].ongoing
    assert session.position.region == patrol.plan["regions"][-1]
    [stopped] = session.reply("stop")
    assert stopped.kind == "cancelled" and "stopped" in stopped.text
    assert stopped.details["region"] == patrol.plan["regions"][-1]
    [_, plan] = session.reply("Go to the library")
    assert plan.plan["regions"][0] == patrol.plan["regions"][-1]
    assert plan.plan["waypoints"][0] == patrol.plan["waypoints"][-1]
