"""complete_validated: parse, feed the error back once, then signal a fallback."""

from __future__ import annotations

import json

import pytest

from clarinav.errors import InputError
from clarinav.llm import (
    LLMError,
    LLMOutputError,
    Message,
    complete_validated,
    ltl_answer_schema,
    ltl_gbnf,
    parse_json_answer,
)
from clarinav.llm.stub import Failure
from clarinav.llm.validation import check_constrained_output, strip_code_fence

ASK = [Message("user", "go to the kitchen")]
ROOMS = {"kitchen", "bath"}


def parse_room(text: str) -> str:
    """A caller's parser: the answer must be a known room."""
    if text not in ROOMS:
        raise InputError(f"unknown region '{text}'")
    return text


def test_valid_answer_is_parsed_without_feedback(stub):
    stub.enqueue("kitchen")
    assert complete_validated(stub.chat_model(), ASK, parse_room) == "kitchen"
    assert len(stub.chat_requests) == 1


def test_invalid_answer_is_shown_back_with_the_error(stub):
    stub.enqueue("garage", "kitchen")
    assert complete_validated(stub.chat_model(), ASK, parse_room) == "kitchen"
    retry = stub.chat_requests[1]["messages"]
    assert retry[:1] == [{"role": "user", "content": "go to the kitchen"}]
    assert retry[1] == {"role": "assistant", "content": "garage"}
    assert retry[2]["role"] == "user"
    assert retry[2]["content"] == "Your answer was invalid: unknown region 'garage'. Answer again."


def test_second_invalid_answer_raises_the_fallback_signal(stub):
    stub.enqueue("garage", "attic")
    with pytest.raises(LLMOutputError, match="no valid answer in 2 attempt") as caught:
        complete_validated(stub.chat_model(), ASK, parse_room)
    assert caught.value.answers == ("garage", "attic")
    assert caught.value.errors == ("unknown region 'garage'", "unknown region 'attic'")
    assert isinstance(caught.value, LLMError) and caught.value.exit_code == 3


def test_retries_zero_means_one_attempt(stub):
    stub.enqueue("garage")
    with pytest.raises(LLMOutputError):
        complete_validated(stub.chat_model(), ASK, parse_room, retries=0)
    assert len(stub.chat_requests) == 1


def test_answers_the_backend_rejects_for_the_grammar_get_feedback_too(stub):
    grammar = ltl_gbnf(sorted(ROOMS))
    stub.enqueue("F garage", "F kitchen")
    model = stub.chat_model(output_retries=0)
    assert complete_validated(model, ASK, str.upper, grammar=grammar) == "F KITCHEN"
    feedback = stub.chat_requests[1]["messages"][-1]["content"]
    assert feedback.startswith("Your answer was invalid: the answer does not follow the required grammar")


def test_transport_failures_are_not_parse_failures(stub, sleeps):
    stub.enqueue(Failure.server_error(500), Failure.server_error(500))
    with pytest.raises(LLMError) as caught:
        complete_validated(stub.chat_model(max_retries=1, sleep=sleeps), ASK, parse_room)
    assert not isinstance(caught.value, LLMOutputError)


def test_structured_answer_round_trip(stub):
    schema = ltl_answer_schema()
    stub.enqueue(json.dumps({"ltl": "F kitchen", "english": "reach the kitchen"}))
    answer = complete_validated(stub.chat_model(), ASK, lambda text: parse_json_answer(text, schema),
                                json_schema=schema, max_tokens=100)
    assert answer == {"ltl": "F kitchen", "english": "reach the kitchen"}
    assert stub.chat_requests[0]["max_tokens"] == 100


def test_parse_json_answer_reports_where_it_fails():
    schema = ltl_answer_schema()
    with pytest.raises(ValueError, match="not valid JSON"):
        parse_json_answer("{'ltl': 1}", schema)
    with pytest.raises(ValueError, match="at ltl: 1 is not of type 'string'"):
        parse_json_answer('{"ltl": 1, "english": "x"}', schema)
    with pytest.raises(ValueError, match="Additional properties"):
        parse_json_answer('{"ltl": "F a", "english": "x", "confidence": 1}', schema)


def test_code_fences_are_stripped_only_when_they_surround_the_answer():
    assert strip_code_fence("```json\n{\"a\": 1}\n```") == '{"a": 1}'
    assert strip_code_fence("```\nF a\n```") == "F a"
    assert strip_code_fence("F a ```x```") == "F a ```x```"


def test_check_constrained_output_without_constraints_is_identity():
    assert check_constrained_output("anything", None, None) == "anything"
