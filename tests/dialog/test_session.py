"""DialogSession, one errand at a time: every state, the question budget, preference memory, confirmation,
persistence. The conversation across errands is in test_conversation.py."""

from __future__ import annotations

import json

import pytest

from clarinav.dialog import TRANSITIONS, DialogSession, Error, Infeasible, PlanEvent, Question, Spec, State
from clarinav.errors import InputError
from clarinav.language.translate import TranslationError


def kinds(events):
    return [e.to_json()["type"] for e in events]


def test_clear_instruction_goes_straight_to_spec_and_plan(make_session):
    session = make_session()
    events = session.start("Go to the green room, then the red room, and avoid the blue room")
    assert kinds(events) == ["spec", "plan"]
    assert events[0].ltl == "F(green_room & F red_room) & G !blue_room"
    assert events[1].to_json()["regions"][-1] == "red_room"
    assert session.state is State.AWAIT_INSTRUCTION and session.outcome == "plan" and not session.finished


def test_ambiguous_reference_is_asked_with_the_map_options(make_session):
    session = make_session("office")
    [question] = session.start("Go to the meeting room, then the kitchen")
    assert question.to_json() == {"type": "question", "kind": "clarify", "options": ["meeting_room_a", "meeting_room_b"],
                                  "text": "Which meeting room do you mean: meeting room A or meeting room B?"}
    events = session.reply("the big one")
    assert kinds(events) == ["spec", "plan"]
    assert session.text == "Go to meeting room A, then the kitchen"
    assert events[0].ltl == "F(meeting_room_a & F kitchen)"


def test_a_region_the_instruction_avoids_is_not_offered_as_the_goal(make_session):
    session = make_session()
    [question] = session.start("Go to the room, and avoid the blue room")
    assert question.options == ("red_room", "green_room")
    assert question.text == "Which room do you mean: the red room or the green room?"


def test_insisting_on_the_avoided_region_is_taken_and_the_contradiction_reported(make_session):
    session = make_session()
    session.start("Go to the room but never enter the red room")
    state = json.loads(json.dumps(session.to_state()))
    assert state["pending"]["avoided"] == ["red_room"]
    events = session.reply("the red room")
    assert kinds(events)[-1] == "infeasible"
    assert session.text == "Go to the red room but never enter the red room"


def test_unknown_place_question_names_the_rooms(make_session):
    session = make_session()
    [question] = session.start("Navigate through the blue room to find your way to the illuminated space")
    assert question.text.startswith("I don't know a place called 'the illuminated space' here. Do you mean ")
    assert {"red_room", "green_room", "blue_room"} <= set(question.options)


def test_unusable_answer_gets_a_follow_up_not_a_guess(make_session):
    session = make_session()
    session.start("Go to the room")
    [follow_up] = session.reply("hmm, not sure")
    assert follow_up.kind == "clarify" and follow_up.text.startswith("Sorry")
    assert follow_up.options == ("red_room", "green_room", "blue_room")
    assert session.spec is None
    assert kinds(session.reply("the red one")) == ["spec", "plan"]


def test_an_answer_naming_two_options_narrows_the_next_question(make_session):
    session = make_session("house")
    session.start("Go to the room")
    [follow_up] = session.reply("the bathroom")
    assert set(follow_up.options) == {"main_bathroom", "guest_bathroom"}


@pytest.mark.parametrize("limit", [1, 3])
def test_gives_up_after_the_question_limit(make_session, limit):
    session = make_session(max_questions=limit)
    events = session.start("Go to the room")
    for _ in range(limit):
        assert kinds(events) == ["question"]
        events = session.reply("I have no idea")
    [failure] = events
    assert isinstance(failure, Infeasible) and "the room" in failure.reason
    assert session.state is State.AWAIT_INSTRUCTION and session.asked["clarify"] == limit
    assert session.outcome == "infeasible" and not session.finished
    assert kinds(session.reply("Go to the red room")) == ["spec", "plan"]
    session.end()
    with pytest.raises(InputError):
        session.reply("the red room")


def test_one_answer_can_settle_two_phrases(make_session):
    session = make_session("school")
    [question] = session.start("Go to the classroom and then the lab")
    assert question.kind == "clarify"
    events = session.reply("classroom 2 and then the chemistry lab")
    assert kinds(events) == ["spec", "plan"]
    assert events[0].ltl == "F(classroom_2 & F chemistry_lab)"


def test_preference_is_asked_once_then_remembered(make_session, store):
    first = make_session()
    [question] = first.start("Go to my favourite room")
    assert question.kind == "preference"
    assert question.text == "Which room is your favourite: the red room, the green room or the blue room?"
    assert kinds(first.reply("I like the green room best")) == ["spec", "plan"]
    remembered = store.get("alice", "favourite room", "paper")
    assert remembered.regions == ("green_room",) and remembered.utterance == "I like the green room best"

    second = make_session()
    events = second.start("Please go to my favorite room and then the blue room")
    assert kinds(events) == ["spec", "plan"]
    assert events[0].ltl == "F(green_room & F blue_room)"


def test_preferences_are_not_shared_between_users_or_worlds(make_session, store):
    alice = make_session(user="alice")
    alice.start("Go to my favourite room")
    alice.reply("the red room")
    bob = make_session(user="bob")
    [question] = bob.start("Go to my favourite room")
    assert question.kind == "preference"
    bob.reply("the blue room")
    assert store.get("alice", "favourite room", "paper").regions == ("red_room",)
    assert store.get("bob", "favourite room", "paper").regions == ("blue_room",)
    [elsewhere] = make_session("house", user="alice").start("Go to my favourite room")
    assert elsewhere.kind == "preference"


def test_a_remembered_region_missing_from_the_map_is_asked_again(make_session, store):
    store.set("alice", "favourite room", ["old_room"], "paper", "the old room")
    [question] = make_session().start("Go to my favourite room")
    assert question.kind == "preference"


def test_clarify_then_preference_as_in_the_paper(make_session):
    session = make_session(confirm=True)
    assert session.start("Go to the room, then my favourite room, and avoid the blue room")[0].kind == "clarify"
    assert session.reply("the green one")[0].kind == "preference"
    spec, confirm = session.reply("the red room")
    assert isinstance(spec, Spec) and spec.ltl == "F(green_room & F red_room) & G !blue_room"
    assert spec.english and confirm.kind == "confirm"
    assert kinds(session.reply("yes")) == ["plan"]


def test_confirmation_no_asks_to_rephrase_and_starts_over(make_session):
    session = make_session(confirm=True)
    session.start("Go to the green room")
    [rephrase] = session.reply("no")
    assert rephrase.kind == "clarify" and session.state is State.AWAIT_INSTRUCTION
    spec, _ = session.reply("Go to the red room")
    assert spec.ltl == "F red_room"
    assert kinds(session.reply("yes, go")) == ["plan"]


def test_unclear_confirmation_is_asked_again_then_gives_up(make_session):
    session = make_session(confirm=True, max_questions=2)
    session.start("Go to the green room")
    [again] = session.reply("maybe")
    assert again.kind == "confirm"
    [failure] = session.reply("hmm")
    assert isinstance(failure, Infeasible)


def test_infeasible_specification_is_reported(make_session):
    session = make_session("office")
    events = session.start("Go to the server room")
    assert kinds(events) == ["spec", "infeasible"]
    assert "no path" in events[-1].reason
    assert session.state is State.AWAIT_INSTRUCTION and session.outcome == "infeasible"


def test_untranslatable_instruction_gets_an_error_and_a_rephrase_question(make_session):
    session = make_session()
    events = session.start("Do a little dance")
    assert kinds(events) == ["error", "question"]
    assert session.state is State.AWAIT_INSTRUCTION
    assert kinds(session.reply("Go to the blue room")) == ["spec", "plan"]


def test_bad_instruction_text_is_an_error_event(make_session):
    session = make_session()
    events = session.start("   12345 ")
    assert isinstance(events[0], Error) and session.state is State.AWAIT_INSTRUCTION


class FailingTranslator:
    name = "failing"

    def translate(self, text, world):
        raise TranslationError(f"cannot translate '{text}'")


def test_translation_failure_after_the_last_question_gives_up(make_session):
    session = make_session(max_questions=1, translator=FailingTranslator())
    session.start("Go to the room")
    events = session.reply("the red room")
    assert kinds(events) == ["error", "infeasible"]


def test_state_round_trip_mid_dialog(make_session, store, detector, translator, worlds):
    session = make_session(confirm=True)
    session.start("Go to the room, then my favourite room, and avoid the blue room")
    saved = json.loads(json.dumps(session.to_state()))
    resumed = DialogSession.from_state(saved, worlds["paper"], store=store, detector=detector, translator=translator)
    assert resumed.to_state() == saved
    assert resumed.reply("the green one")[0].kind == "preference"
    saved = json.loads(json.dumps(resumed.to_state()))
    resumed = DialogSession.from_state(saved, worlds["paper"], store=store, detector=detector, translator=translator)
    spec, _ = resumed.reply("the red room")
    resumed = DialogSession.from_state(json.loads(json.dumps(resumed.to_state())), worlds["paper"], store=store,
                                       detector=detector, translator=translator)
    assert kinds(resumed.reply("yes")) == ["plan"]
    assert spec.ltl == "F(green_room & F red_room) & G !blue_room"


def test_a_version_1_state_is_read(make_session, store, worlds):
    state = make_session().to_state()
    old = {k: v for k, v in state.items() if k not in ("trail", "errands", "choices", "errand_start", "fresh",
                                                        "question")}
    resumed = DialogSession.from_state({**old, "version": 1, "state": "done"}, worlds["paper"], store=store)
    assert resumed.finished and resumed.position.region == worlds["paper"].start_region
    waiting = DialogSession.from_state({**old, "version": 1}, worlds["paper"], store=store)
    assert waiting.state is State.AWAIT_INSTRUCTION and not waiting.finished


def test_state_for_another_world_or_garbage_is_refused(make_session, store, worlds):
    state = make_session().to_state()
    with pytest.raises(InputError):
        DialogSession.from_state(state, worlds["office"], store=store)
    with pytest.raises(InputError):
        DialogSession.from_state({"version": 1}, worlds["paper"], store=store)


def test_every_transition_is_exercised(make_session, store, monkeypatch):
    seen: set[tuple[State, State]] = set()
    original = DialogSession._go

    def record(self, state):
        seen.add((self.state, state))
        original(self, state)

    monkeypatch.setattr(DialogSession, "_go", record)
    scripts = [
        ("paper", {"confirm": True}, ["Go to the room, then my favourite room, and avoid the blue room", "hmm",
                                      "the green one", "erm",
                       "the red room", "maybe", "yes"]),
        ("paper", {"confirm": True}, ["   ", "Go to my favourite room", "no", "Do a dance", "Go to the red room",
                                      "yes"]),
        ("school", {}, ["Go to the classroom and then the lab", "classroom 2 and then the chemistry lab"]),
        ("paper", {"max_questions": 1}, ["Go to the room", "no idea"]),
        ("office", {"max_questions": 1}, ["Go to the meeting room and then the office", "the big one"]),
        ("office", {"max_questions": 1}, ["Go to the library, then my favourite room", "pass"]),
        ("office", {"max_questions": 1}, ["Go to my favourite room, then my office", "the kitchen"]),
        ("office", {}, ["Go to the server room"]),
        ("paper", {"max_questions": 1, "confirm": True}, ["Go to the red room", "hmm"]),
        ("paper", {"max_questions": 1, "translator": FailingTranslator()}, ["Go to the room", "the red room"]),
        ("office", {}, ["you are in the meeting room", "where are you?", "A", "exit"]),
        ("office", {}, ["Go to the meeting room", "bye"]),
        ("office", {}, ["Go to my favourite room", "quit"]),
        ("office", {"confirm": True}, ["Go to the kitchen", "exit"]),
        ("office", {"confirm": True}, ["Go to the meeting room", "A", "no, the other one", "yes"]),
        ("office", {"confirm": True}, ["Go to the kitchen", "not that one", "the lab"]),
        ("office", {}, ["Go to the kitchen", "stop", "you are in the meeting room", "cancel"]),
    ]
    for world, options, turns in scripts:
        session = make_session(world, **{"confirm": False, **options})
        for turn in turns:
            if session.finished:
                break
            session.reply(turn)
    allowed = {(a, b) for a, targets in TRANSITIONS.items() for b in targets}
    assert seen <= allowed
    assert allowed - seen == set()


def test_events_serialise_to_the_documented_shapes():
    assert Question("Which?", "clarify", ("a",)).to_json() == {"type": "question", "text": "Which?",
                                                               "options": ["a"], "kind": "clarify"}
    assert Spec("F a", "Go to a.").to_json() == {"type": "spec", "ltl": "F a", "english": "Go to a."}
    assert PlanEvent({"satisfiable": True}).to_json() == {"type": "plan", "satisfiable": True}
    assert Infeasible("why").to_json() == {"type": "infeasible", "reason": "why"}
    assert Error("oops").to_json() == {"type": "error", "message": "oops"}


def test_constructor_checks(store, worlds):
    with pytest.raises(InputError):
        DialogSession(worlds["paper"], " ", store=store)
    with pytest.raises(InputError):
        DialogSession(worlds["paper"], "alice", store=store, max_questions=0)


def test_two_part_answer_settles_both_phrases(make_session):
    session = make_session("house")
    [question] = session.start("Go to the bedroom, then the other bedroom")
    assert question.kind == "clarify"
    events = session.reply("the purple one, and the kids' bedroom")
    assert kinds(events) == ["spec", "plan"], session.text
    assert events[0].ltl == "F(master_bedroom & F kids_bedroom)"


def test_a_place_phrase_the_grounding_misses_is_asked_about(make_session, worlds, monkeypatch):
    from clarinav.language import Grounding

    monkeypatch.setattr("clarinav.language.ground", lambda text, world: Grounding(text, ()))
    session = make_session("office")
    [question] = session.start("Take the pallet to the parking lot, please")
    assert question.text.startswith("I don't know a place called 'the parking lot' here.")
    assert "server_room" not in question.options


def test_questions_offer_only_places_the_robot_may_enter(make_session):
    [question] = make_session("office").start("Go to the room where we met")
    assert "server_room" not in question.options and "lab" in question.options


def test_an_answer_outside_the_options_gets_a_follow_up(make_session):
    session = make_session("office")
    session.start("Go to the meeting room")
    [follow_up] = session.reply("the kitchen")
    assert follow_up.text.startswith("The kitchen is not one of the options.")
    assert follow_up.options == ("meeting_room_a", "meeting_room_b")
    assert session.reply("meeting room B")[0].ltl == "F meeting_room_b"


def test_a_generic_place_may_be_free_space(make_session):
    session = make_session("house")
    [question] = session.start("Go to the place where we keep the bikes")
    assert "hallway" in question.options and "garage" not in question.options
    assert session.reply("the hallway")[0].ltl == "F hallway"


class _UnsureTranslator:
    """A translator that is never sure: it refuses, offering its best reading."""

    name = "unsure"

    def translate(self, text, world):
        from clarinav.language.translate import Translation
        from clarinav.ltl import parse

        guess = Translation(ltl="G F red_room", formula=parse("G F red_room"),
                            english="Keep visiting the red room.", translator="unsure")
        raise TranslationError(f"could not understand the instruction '{text}'", best_guess=guess)


def test_an_unsure_reading_is_offered_for_confirmation_and_yes_plans_it(make_session):
    session = make_session(translator=_UnsureTranslator())
    spec, question = session.start("Do the rounds of the red room")
    assert isinstance(spec, Spec) and spec.ltl == "G F red_room"
    assert question.kind == "confirm" and "not sure" in question.text
    assert session.state is State.AWAIT_CONFIRMATION
    assert kinds(session.reply("yes")) == ["plan"]


def test_an_unsure_reading_the_user_rejects_asks_to_rephrase(make_session):
    session = make_session(translator=_UnsureTranslator())
    session.start("Do the rounds of the red room")
    [rephrase] = session.reply("no")
    assert rephrase.kind == "clarify" and session.state is State.AWAIT_INSTRUCTION
