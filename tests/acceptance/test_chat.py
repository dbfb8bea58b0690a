"""`clarinav chat --json` with scripted turns (non-TTY), preference memory across runs and users, `prefs`."""

from __future__ import annotations

import pytest

from clarinav.ltl import equivalent, parse
from clarinav.world import load_world

from .conftest import cli, world
from .test_plan import check_plan


def chat(world_name: str, user: str, memory, turns: list[str], *flags: str):
    run = cli("chat", "--world", world(world_name), "--user", user, "--memory", str(memory), "--json", *flags,
              stdin="".join(f"{turn}\n" for turn in turns))
    return run, run.json_lines()


def of_type(events: list[dict], kind: str) -> list[dict]:
    return [e for e in events if e["type"] == kind]


def questions(events: list[dict], kind: str | None = None) -> list[dict]:
    return [e for e in of_type(events, "question") if kind is None or e.get("kind") == kind]


def assert_spec(world_name: str, events: list[dict], expected: str) -> None:
    [spec] = of_type(events, "spec")
    assert spec["english"]
    ids = load_world(world(world_name)).ids
    verdict = equivalent(parse(spec["ltl"]), parse(expected), ids)
    assert verdict, f"spec {spec['ltl']!r} is not {expected!r}: {verdict.counterexample}"


def test_clarification_answered_then_confirmed_then_planned(tmp_path):
    run, events = chat("university", "alice", tmp_path / "m.sqlite3",
                       ["go to the lab and then the cafeteria", "the physics one", "yes"])
    assert run.code == 0, run.err
    [clarify] = questions(events, "clarify")
    assert "chemistry lab" in clarify["text"] and "physics lab" in clarify["text"]
    assert len(clarify["text"]) < 120
    assert_spec("university", events, "F(physics_lab & F cafeteria)")
    assert questions(events, "confirm")
    [plan] = of_type(events, "plan")
    check_plan("university", "F(physics_lab & F cafeteria)", plan)
    assert events[-1]["type"] == "plan"


def test_answer_through_an_attribute(tmp_path):
    """'the small one' picks the small lecture hall through its size attribute."""
    run, events = chat("university", "alice", tmp_path / "m.sqlite3",
                       ["go to the lecture hall", "the small one"], "--yes")
    assert run.code == 0, run.err
    assert_spec("university", events, "F lecture_hall_2")


def test_unusable_answer_gets_a_follow_up_not_a_guess(tmp_path):
    run, events = chat("warehouse", "alice", tmp_path / "m.sqlite3",
                       ["take the pallet to the loading dock", "banana", "dock B"], "--yes")
    assert run.code == 0, run.err
    assert len(questions(events, "clarify")) == 2
    assert_spec("warehouse", events, "F loading_dock_b")


def test_clear_instruction_asks_nothing_with_yes(tmp_path):
    run, events = chat("warehouse", "alice", tmp_path / "m.sqlite3",
                       ["go to aisle 3 then dock A, and never enter aisle 1"], "--yes")
    assert run.code == 0, run.err
    assert not questions(events)
    assert_spec("warehouse", events, "F(aisle_3 & F loading_dock_a) & G !aisle_1")
    [plan] = of_type(events, "plan")
    check_plan("warehouse", "F(aisle_3 & F loading_dock_a) & G !aisle_1", plan)


def test_preference_asked_once_then_remembered_across_invocations(tmp_path):
    memory = tmp_path / "m.sqlite3"
    first, events = chat("university", "alice", memory, ["take me to my favourite spot", "the seminar room"],
                         "--yes")
    assert first.code == 0, first.err
    assert len(questions(events)) == 1
    assert_spec("university", events, "F seminar_room")
    second, events = chat("university", "alice", memory, ["go to my favourite spot, then the cafeteria"], "--yes")
    assert second.code == 0, second.err
    assert not questions(events), events
    assert_spec("university", events, "F(seminar_room & F cafeteria)")


def test_preference_is_not_shared_between_users(tmp_path):
    memory = tmp_path / "m.sqlite3"
    chat("university", "alice", memory, ["take me to my favourite spot", "the seminar room"], "--yes")
    run, events = chat("university", "bob", memory, ["take me to my favourite spot", "the cafeteria"], "--yes")
    assert run.code == 0, run.err
    assert len(questions(events)) == 1
    assert_spec("university", events, "F cafeteria")
    alice = cli("prefs", "list", "--user", "alice", "--memory", str(memory), "--json").json_lines()
    bob = cli("prefs", "list", "--user", "bob", "--memory", str(memory), "--json").json_lines()
    assert [p["regions"] for p in alice] == [["seminar_room"]]
    assert [p["regions"] for p in bob] == [["cafeteria"]]


def test_preference_question_offers_only_places_the_robot_may_enter(tmp_path):
    _, events = chat("university", "alice", tmp_path / "m.sqlite3", ["take me to my favourite spot",
                                                                       "the cafeteria"], "--yes")
    [question] = questions(events)
    assert question["options"]
    assert "roof_access" not in question["options"], question["options"]


def test_prefs_set_is_used_without_asking_and_forget_makes_it_ask_again(tmp_path):
    memory = tmp_path / "m.sqlite3"
    set_run = cli("prefs", "set", "--user", "erin", "--memory", str(memory), "--key", "favourite room",
                  "--regions", "bedroom", "--world", world("apartment"))
    assert set_run.code == 0, set_run.err
    listed = cli("prefs", "list", "--user", "erin", "--memory", str(memory), "--json").json_lines()
    assert [(p["key"], p["regions"], p["world"]) for p in listed] == [("favourite room", ["bedroom"], "apartment")]
    run, events = chat("apartment", "erin", memory, ["go to my favorite room"], "--yes")
    assert run.code == 0, run.err
    assert not questions(events)
    assert_spec("apartment", events, "F bedroom")
    forget = cli("prefs", "forget", "--user", "erin", "--memory", str(memory), "--key", "favourite room")
    assert forget.code == 0, forget.err
    assert cli("prefs", "list", "--user", "erin", "--memory", str(memory), "--json").json_lines() == []
    run, events = chat("apartment", "erin", memory, ["go to my favorite room", "the study"], "--yes")
    assert len(questions(events)) == 1
    assert_spec("apartment", events, "F study")


def test_prefs_set_rejects_a_region_the_world_lacks(tmp_path):
    run = cli("prefs", "set", "--user", "erin", "--memory", str(tmp_path / "m.sqlite3"), "--key", "favourite room",
              "--regions", "sauna", "--world", world("apartment"))
    assert run.code == 2
    assert "sauna" in run.err


def test_declined_spec_is_not_planned(tmp_path):
    run, events = chat("apartment", "alice", tmp_path / "m.sqlite3", ["go to the kitchen", "no"])
    assert not of_type(events, "plan")
    assert run.code != 0


def test_infeasible_request_ends_with_infeasible_and_exit_3(tmp_path):
    run, events = chat("apartment", "alice", tmp_path / "m.sqlite3",
                       ["go to the bathroom but never enter the study"], "--yes")
    assert run.code == 3
    [report] = of_type(events, "infeasible")
    assert "study" in report["reason"] or "bathroom" in report["reason"]
    assert not of_type(events, "plan")


def test_input_ending_mid_dialog_is_exit_2_one_line(tmp_path):
    run, events = chat("university", "alice", tmp_path / "m.sqlite3", ["go to the lab"], "--yes")
    assert run.code == 2
    assert questions(events)
    assert len(run.error_lines()) <= 1
    assert not of_type(events, "plan")


def test_unknown_place_asks_instead_of_planning(tmp_path):
    _, events = chat("warehouse", "alice", tmp_path / "m.sqlite3", ["go to the parking lot", "dock A"], "--yes")
    assert questions(events)
    assert "parking lot" in questions(events)[0]["text"]
    assert "cold_store" not in questions(events)[0].get("options", [])
    assert_spec("warehouse", events, "F loading_dock_a")


@pytest.mark.parametrize("turns", [[""], ["\x00\x01"], ["go " * 40_000]])
def test_bad_turns_never_crash(turns, tmp_path):
    run, _ = chat("apartment", "alice", tmp_path / "m.sqlite3", turns, "--yes")
    assert run.code in (0, 2, 3)
    assert "Traceback" not in run.err


def test_ambiguity_and_preference_in_one_instruction(tmp_path):
    memory = tmp_path / "m.sqlite3"
    run, events = chat("university", "frank", memory,
                       ["go to my favourite spot and then the lab", "the chemistry lab", "the cafeteria"], "--yes")
    assert run.code == 0, run.err
    assert len(questions(events)) == 2
    assert_spec("university", events, "F(cafeteria & F chemistry_lab)")
    run, events = chat("university", "frank", memory, ["go to the physics lab, then my favourite spot"], "--yes")
    assert not questions(events)
    assert_spec("university", events, "F(physics_lab & F cafeteria)")


def test_memory_defaults_to_clarinav_memory_and_keys_are_normalised(private_memory):
    run = cli("prefs", "set", "--user", "gina", "--key", "My Favorite room", "--regions", "kitchen",
              "--world", world("apartment"))
    assert run.code == 0, run.err
    assert private_memory.exists()
    [stored] = cli("prefs", "list", "--user", "gina", "--memory", str(private_memory), "--json").json_lines()
    assert stored["key"] == "favourite room"
    assert stored["regions"] == ["kitchen"]
    assert cli("prefs", "list", "--user", "someone_else", "--json").json_lines() == []


def test_answer_outside_the_options_gets_a_follow_up(tmp_path):
    """Asked 'which lab: chemistry or physics?', the answer 'the cafeteria' names no candidate."""
    _, events = chat("university", "hana", tmp_path / "m.sqlite3",
                       ["go to the lab", "the cafeteria", "the physics lab"], "--yes")
    assert len(questions(events, "clarify")) == 2, events
    assert_spec("university", events, "F physics_lab")
