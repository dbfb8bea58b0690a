"""The LLM translator against the stub server, and the no-invented-regions property for every translator."""

from __future__ import annotations

import json

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from clarinav.language.translate import EmbeddedTranslator
from clarinav.language.translate.llm import LLMTranslator, parse_answer
from clarinav.llm.stub import StubLLMServer
from clarinav.ltl import parse
from clarinav.world import load_world

PAPER = load_world("worlds/paper.yaml")
GRAMMAR_ONLY = EmbeddedTranslator(use_model=False)
SENTENCE = "go to the green room, then the red room"


def answer(ltl: str) -> str:
    return json.dumps({"ltl": ltl, "english": "whatever"})


def test_good_answer_is_used() -> None:
    with StubLLMServer([answer("F(green_room & F red_room)")]) as server:
        result = LLMTranslator(server.chat_model(), fallback=GRAMMAR_ONLY).translate(SENTENCE, PAPER)
    assert result.formula == parse("F(green_room & F red_room)")
    assert result.translator.startswith("llm:") and not result.warnings


def test_invented_room_is_retried_with_the_error() -> None:
    with StubLLMServer([answer("F kitchen"), answer("F green_room")]) as server:
        model = server.chat_model(output_retries=0)
        result = LLMTranslator(model, fallback=GRAMMAR_ONLY).translate("go to the green room", PAPER)
        retry = server.chat_requests[1]["messages"]
    assert result.formula == parse("F green_room")
    assert any(m["role"] == "assistant" and "kitchen" in m["content"] for m in retry)
    assert "invalid" in retry[-1]["content"] or any("invalid" in m["content"] for m in retry)


def test_answers_naming_other_regions_are_rejected_even_without_a_grammar() -> None:
    with pytest.raises(ValueError, match="not on the map: kitchen"):
        parse_answer(answer("F(kitchen & F red_room)"), PAPER)
    with pytest.raises(ValueError, match="does not parse"):
        parse_answer(answer("F (red_room"), PAPER)
    assert parse_answer(answer("F red_room"), PAPER) == parse("F red_room")


def test_two_bad_answers_fall_back_to_the_embedded_translator() -> None:
    # Every request gets a bad answer (the stub answers 400 to requests it has no script for: a server that
    # refuses the request is an unusable model, exit 3, not a bad answer).
    with StubLLMServer([answer("F kitchen"), "not json at all"] * 2) as server:
        result = LLMTranslator(server.chat_model(), fallback=GRAMMAR_ONLY).translate(SENTENCE, PAPER)
    assert result.translator.startswith("embedded")
    assert result.formula == parse("F(green_room & F red_room)")
    assert result.warnings and "no usable answer" in result.warnings[0]


@settings(max_examples=15, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(st.lists(st.text(max_size=40) | st.sampled_from([answer("F kitchen"), answer("G !blue_room"),
                                                         answer("F(x & F y)"), "{}", answer("F red_room")]),
                min_size=2, max_size=2))
def test_no_translator_names_a_region_outside_the_world(replies: list[str]) -> None:
    from clarinav.llm import LLMError

    with StubLLMServer(list(replies) * 2) as server:   # one reply per request the translator may make
        try:
            result = LLMTranslator(server.chat_model(), fallback=GRAMMAR_ONLY).translate(SENTENCE, PAPER)
        except LLMError:   # empty answers exhaust the retries: an unusable model is exit 3, never a formula
            return
    assert result.formula.atoms() <= set(PAPER.ids)


@settings(max_examples=60, deadline=None)
@given(st.lists(st.sampled_from(["go to", "then", "and", "never enter", "avoid", "the red room", "the hall",
                                 "the green room", "the blue room", "until", "stay in", "or", "either", ",",
                                 "kitchen", "come back", "before"]), min_size=1, max_size=9))
def test_embedded_output_names_only_world_regions(words: list[str]) -> None:
    from clarinav.errors import ClarinavError

    try:
        result = GRAMMAR_ONLY.translate(" ".join(words), PAPER)
    except ClarinavError:
        return
    assert result.formula.atoms() <= set(PAPER.ids)




@pytest.mark.parametrize("spec", ["none", "NONE", ""])
def test_llm_none_means_the_embedded_translator_even_when_the_environment_names_one(monkeypatch, spec) -> None:
    from clarinav.language.translate.choice import translator_for

    monkeypatch.setenv("CLARINAV_LLM", "openai:some-model")
    assert translator_for(spec) is None


def test_the_environment_chooses_the_llm_translator_when_no_flag_is_given(monkeypatch) -> None:
    from clarinav.language.translate.choice import translator_for

    monkeypatch.delenv("CLARINAV_LLM", raising=False)
    assert translator_for(None) is None
    monkeypatch.setenv("CLARINAV_LLM", "openai:some-model")
    monkeypatch.setenv("OPENAI_API_KEY", "test")
    assert isinstance(translator_for(None), LLMTranslator)


def test_an_answer_that_drops_a_named_place_is_retried_with_the_reason() -> None:
    text = "go to the green room, then the red room, and never enter the blue room"
    good = "F(green_room & F red_room) & G !blue_room"
    with StubLLMServer([answer("F green_room"), answer(good)]) as server:
        result = LLMTranslator(server.chat_model(output_retries=0), fallback=GRAMMAR_ONLY).translate(text, PAPER)
        retry = server.chat_requests[1]["messages"]
    assert result.formula == parse(good) and result.translator.startswith("llm:")
    assert any("leaves out places the instruction names: the red room, the blue room" in m["content"]
               for m in retry)


def test_an_answer_that_enters_the_avoided_place_falls_back_to_the_embedded_translator() -> None:
    text = "go to the red room and never enter the blue room"
    wrong = answer("F(blue_room & F red_room)")
    with StubLLMServer([wrong, wrong]) as server:
        result = LLMTranslator(server.chat_model(output_retries=0), fallback=GRAMMAR_ONLY).translate(text, PAPER)
        retry = server.chat_requests[1]["messages"]
    assert any("keep out of the blue room" in m["content"] for m in retry)
    assert result.translator == "embedded:grammar" and result.warnings
    assert result.formula == parse("F red_room & G !blue_room")
