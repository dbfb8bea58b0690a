"""The LLM clarifier against the stub OpenAI server: good output is used, bad output falls back with a warning."""

from __future__ import annotations

import json

import pytest

from clarinav.dialog.clarifier import LLMClarifier, rewrite_problem
from clarinav.dialog.issues import Issue
from clarinav.dialog.understanding import Reader
from clarinav.llm.stub import StubLLMServer

pytest.importorskip("openai")

ROOM = Issue("clarify", "the room", 6, 14, ("red_room", "green_room", "blue_room"), "ambiguous", head="room")
TEXT = "Go to the room and then pass by the red room, but never enter the blue room"


def understood(world):
    return Reader(world).understand(TEXT)


def answer(**fields):
    return json.dumps(fields)


def test_llm_question_is_used_when_it_names_the_options(worlds):
    question = "Which room should I go to first: the red room, the green room or the blue room?"
    with StubLLMServer([answer(question=question)]) as stub:
        drafted = LLMClarifier(stub.chat_model()).question(understood(worlds["paper"]), ROOM, worlds["paper"])
        sent = stub.chat_requests[0]["messages"]
    assert drafted.question.text == question and drafted.question.options == ROOM.candidates
    assert drafted.warnings == ()
    assert "red_room" in sent[1]["content"] and TEXT in sent[1]["content"]


def test_llm_question_without_the_options_falls_back(worlds):
    with StubLLMServer([answer(question="Which one?"), answer(question="Where to?")]) as stub:
        drafted = LLMClarifier(stub.chat_model()).question(understood(worlds["paper"]), ROOM, worlds["paper"])
    assert drafted.question.text == "Which room do you mean: the red room, the green room or the blue room?"
    assert drafted.warnings and "rejected" in drafted.warnings[0]


def test_llm_rewrite_is_used_when_it_says_the_same_on_the_map(worlds):
    rewrite = "Go to the green room first and then pass by the red room, but never enter the blue room"
    with StubLLMServer([answer(rewrite=rewrite)]) as stub:
        drafted = LLMClarifier(stub.chat_model()).rewrite(understood(worlds["paper"]), ROOM, "green_room", "the green one",
                                                          worlds["paper"])
    assert drafted.rewrite == rewrite and drafted.warnings == ()


@pytest.mark.parametrize("bad", [
    "Go to the green room and then pass by the red room",                                   # drops the negation
    "Go to the green room and pass by the red room, but never enter the blue room",         # drops 'then'
    "Go to the yellow room and then pass by the red room, but never enter the blue room",   # unknown region
    "Go to the blue room and then pass by the red room, but never enter the blue room",     # wrong region
    "not json at all",
])
def test_bad_llm_rewrites_are_rejected_for_the_embedded_one(worlds, bad):
    reply = bad if bad == "not json at all" else answer(rewrite=bad)
    with StubLLMServer([reply] * 4) as stub:   # every request the clarifier may make gets the bad answer
        drafted = LLMClarifier(stub.chat_model()).rewrite(understood(worlds["paper"]), ROOM, "green_room", "the green one",
                                                          worlds["paper"])
    assert drafted.rewrite == "Go to the green room and then pass by the red room, but never enter the blue room"
    assert drafted.warnings


def test_a_session_with_an_llm_uses_it_and_keeps_its_warnings(worlds, store, detector, translator):
    from clarinav.dialog import DialogSession

    replies = [answer(question="Which room do you mean: the red room, the green room or the blue room?"),
               answer(rewrite="Go to the mauve room"), answer(rewrite="Go to the mauve room")]
    with StubLLMServer(replies) as stub:
        session = DialogSession(worlds["paper"], "alice", store=store, detector=detector, translator=translator,
                                llm=stub.chat_model(), confirm=False)
        session.start("Go to the room")
        events = session.reply("the red one")
    assert events[0].ltl == "F red_room"
    assert any("rewrite rejected" in w for w in session.warnings)


def test_rewrite_problem_accepts_the_embedded_rewrite_itself(worlds):
    same = "Go to the green room and then pass by the red room, but never enter the blue room"
    assert rewrite_problem(TEXT, same, same, worlds["paper"]) is None
