"""data/dialogs.jsonl is well formed, and its scenarios run (a sample here; `clarinav eval dialogs` runs all)."""

from __future__ import annotations

import json

import pytest

from clarinav.dialog.scenarios import load_scenarios, run_scenario, summary
from clarinav.errors import InputError
from clarinav.ltl import parse


def test_scenario_file_is_valid_and_large_enough():
    from clarinav.language.ambiguity.data import world_named

    scenarios = load_scenarios()
    assert len(scenarios) >= 60
    assert {s.world for s in scenarios} >= {"paper", "office", "house", "school", "studio"}
    for scenario in scenarios:
        for session in scenario.sessions:
            if session.expected_ltl:
                assert parse(session.expected_ltl).atoms() <= set(world_named(session.world).ids)


def test_bad_scenario_lines_name_the_line(tmp_path):
    path = tmp_path / "bad.jsonl"
    good = {"id": "a", "world": "paper", "sessions": [{"user": "u", "turns": ["Go to the red room"],
                                                       "expected_ltl": "F red_room", "max_questions": 0,
                                                       "outcome": "plan"}]}
    bad = {**good, "id": "b", "sessions": [{**good["sessions"][0], "outcome": "maybe"}]}
    path.write_text(json.dumps(good) + "\n" + json.dumps(bad) + "\n")
    with pytest.raises(InputError, match="line 2"):
        load_scenarios(path)


@pytest.mark.parametrize("scenario_id", ["paper-two-users", "office-two-users-office", "worlds-separate",
                                         "paper-give-up", "office-server-room"])
def test_memory_scenarios_pass(scenario_id, make_session, worlds):
    scenario = next(s for s in load_scenarios() if s.id == scenario_id)

    def session_factory(world, user, **options):
        return make_session(world.name, user, store=options.pop("store"), **options)

    result = run_scenario(scenario, worlds.__getitem__, session_factory)
    assert result.passed, [s.problems for s in result.sessions]
    assert summary([result])["pass_rate"] == 1.0


def test_a_wrong_expectation_fails(make_session, worlds):
    from dataclasses import replace

    scenario = next(s for s in load_scenarios() if s.id == "paper-favourite-twice")
    wrong = replace(scenario, sessions=(replace(scenario.sessions[0], expected_ltl="F blue_room"),
                                        replace(scenario.sessions[1], max_questions=0)))

    def session_factory(world, user, **options):
        return make_session(world.name, user, store=options.pop("store"), **options)

    result = run_scenario(wrong, worlds.__getitem__, session_factory)
    assert not result.sessions[0].passed and "not equivalent" in result.sessions[0].problems[0]


def test_at_least_twenty_conversations_are_reported_separately():
    scenarios = load_scenarios()
    conversations = [s for s in scenarios if s.conversation]
    assert len(conversations) >= 20
    assert all(len(session.errands) >= 1 for s in conversations for session in s.sessions)
    assert sum(len(session.errands) for s in conversations for session in s.sessions) >= 2 * len(conversations)


@pytest.mark.parametrize("scenario_id", ["conv-office-chain-and-back", "conv-office-come-back-here",
                                         "conv-office-cancel-then-go", "conv-paper-dialog-then-back",
                                         "conv-school-correction-new-instruction", "conv-office-forget-favourite",
                                         "conv-office-two-users"])
def test_conversation_scenarios_pass(scenario_id, make_session, worlds):
    scenario = next(s for s in load_scenarios() if s.id == scenario_id)

    def session_factory(world, user, **options):
        return make_session(world.name, user, store=options.pop("store"), **options)

    result = run_scenario(scenario, worlds.__getitem__, session_factory)
    assert result.passed, [s.problems for s in result.sessions]
    stats = summary([result])
    assert stats["conversations"]["scenarios_passed"] == 1 and stats["single_errand"]["scenarios"] == 0


def test_a_conversation_with_a_wrong_start_fails(make_session, worlds):
    from dataclasses import replace

    scenario = next(s for s in load_scenarios() if s.id == "conv-office-chain-and-back")
    session = scenario.sessions[0]
    wrong = replace(scenario, sessions=(replace(session, errands=(
        session.errands[0], replace(session.errands[1], start="lobby"), session.errands[2])),))

    def session_factory(world, user, **options):
        return make_session(world.name, user, store=options.pop("store"), **options)

    result = run_scenario(wrong, worlds.__getitem__, session_factory)
    assert not result.passed and "errand 2 started in kitchen, expected lobby" in result.sessions[0].problems
