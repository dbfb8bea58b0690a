"""The OpenAI-compatible backend against the stub server: retries, pacing, constraints, failures."""

from __future__ import annotations

import itertools
import json
import time

import pytest

from clarinav.llm import LLMError, LLMOutputError, Message, ltl_answer_schema, ltl_gbnf
from clarinav.llm.openai_backend import build_chat_request
from clarinav.llm.stub import Failure

ASK = [Message("system", "Translate to LTL."), Message("user", "go to the kitchen")]


def test_success_returns_the_reply_and_sends_the_conversation(stub):
    stub.enqueue("  F kitchen \n")
    model = stub.chat_model()
    assert model.name == "openai:stub-model"
    assert model.complete(ASK, temperature=0.2, max_tokens=40, stop=["\n\n"]) == "F kitchen"
    [request] = stub.chat_requests
    assert request["model"] == "stub-model"
    assert request["messages"] == [{"role": "system", "content": "Translate to LTL."},
                                   {"role": "user", "content": "go to the kitchen"}]
    assert request["temperature"] == 0.2 and request["max_tokens"] == 40 and request["stop"] == ["\n\n"]
    assert "response_format" not in request and "grammar" not in request


@pytest.mark.parametrize("bad", [{"role": "robot", "content": "x"}, {"role": "user"}, "go"])
def test_malformed_messages_are_refused_before_sending(stub, bad):
    with pytest.raises((ValueError, TypeError)):
        stub.chat_model().complete([bad])
    assert stub.requests == []


def test_server_errors_are_retried_with_growing_jittered_backoff(stub, sleeps):
    stub.enqueue(Failure.server_error(500), Failure.server_error(503), Failure.server_error(502), "F kitchen")
    model = stub.chat_model(backoff_base=0.1, backoff_max=10.0, sleep=sleeps, jitter_seed=7)
    assert model.complete(ASK) == "F kitchen"
    assert len(stub.chat_requests) == 4
    assert len(sleeps.calls) == 3
    for attempt, delay in enumerate(sleeps.calls):
        ceiling = 0.1 * 2 ** attempt
        assert ceiling / 2 <= delay <= ceiling


def test_persistent_server_errors_raise_llm_error_after_the_retries(stub, sleeps):
    stub.enqueue(*[Failure.server_error(500)] * 3)
    model = stub.chat_model(max_retries=2, sleep=sleeps)
    with pytest.raises(LLMError, match=r"HTTP 500.*gave up after 3 attempts") as caught:
        model.complete(ASK)
    assert caught.value.exit_code == 3
    assert len(stub.chat_requests) == 3


def test_rate_limit_honours_retry_after(stub, sleeps):
    stub.enqueue(Failure.rate_limited(retry_after=2.5), "F kitchen")
    model = stub.chat_model(backoff_base=0.001, sleep=sleeps)
    assert model.complete(ASK) == "F kitchen"
    assert sleeps.calls == [2.5]


def test_rate_limit_waits_in_real_time(stub):
    stub.enqueue(Failure.rate_limited(retry_after=0.3), "F kitchen")
    model = stub.chat_model(backoff_base=0.001)
    started = time.monotonic()
    assert model.complete(ASK) == "F kitchen"
    first, second = (r.received_at for r in stub.requests)
    assert second - first >= 0.29
    assert time.monotonic() - started < 3


def test_retry_after_longer_than_allowed_fails_at_once(stub, sleeps):
    stub.enqueue(Failure.rate_limited(retry_after=3600))
    model = stub.chat_model(max_retry_after=30, sleep=sleeps)
    with pytest.raises(LLMError, match="asks to wait 3600 s"):
        model.complete(ASK)
    assert sleeps.calls == [] and len(stub.chat_requests) == 1


def test_timeout_raises_llm_error(stub):
    stub.enqueue(Failure.slow(1.5), Failure.slow(1.5))
    model = stub.chat_model(timeout=0.2, max_retries=1)
    started = time.monotonic()
    with pytest.raises(LLMError, match=r"no answer within 0.2 s.*2 attempts"):
        model.complete(ASK)
    assert time.monotonic() - started < 1.4


def test_slow_answer_within_the_timeout_succeeds(stub):
    stub.enqueue(Failure.slow(0.1, reply="F kitchen"))
    assert stub.chat_model(timeout=2.0).complete(ASK) == "F kitchen"


@pytest.mark.parametrize("failure", [Failure.malformed_json(), Failure.empty_choices(), Failure.empty_content()],
                         ids=["malformed-json", "empty-choices", "empty-content"])
def test_malformed_responses_are_retried(stub, sleeps, failure):
    stub.enqueue(failure, "F kitchen")
    assert stub.chat_model(sleep=sleeps).complete(ASK) == "F kitchen"
    assert len(sleeps.calls) == 1


@pytest.mark.parametrize("failure, reason", [(Failure.malformed_json(), "malformed response"),
                                             (Failure.empty_choices(), "no choices"),
                                             (Failure.empty_content(), "empty content")])
def test_persistently_malformed_responses_raise_llm_error(stub, sleeps, failure, reason):
    stub.enqueue(failure, failure)
    with pytest.raises(LLMError, match=reason):
        stub.chat_model(max_retries=1, sleep=sleeps).complete(ASK)


def test_authentication_failure_is_not_retried(sleeps):
    from clarinav.llm.stub import StubLLMServer

    with StubLLMServer(["F kitchen"], api_key="right-key") as server:
        model = server.chat_model(api_key="wrong-key", sleep=sleeps)
        with pytest.raises(LLMError, match="authentication failed.*OPENAI_API_KEY"):
            model.complete(ASK)
        assert sleeps.calls == [] and len(server.requests) == 1
        assert server.chat_model().complete(ASK) == "F kitchen"


def test_unreachable_server_raises_llm_error(stub, sleeps):
    model = stub.chat_model(max_retries=1, sleep=sleeps)
    stub.__exit__(None, None, None)
    with pytest.raises(LLMError, match="cannot reach the server.*2 attempts"):
        model.complete(ASK)


def test_json_schema_goes_out_as_response_format_and_the_answer_is_checked(stub, sleeps):
    answer = json.dumps({"ltl": "F kitchen", "english": "eventually reach the kitchen"})
    stub.enqueue(f"```json\n{answer}\n```")
    schema = ltl_answer_schema()
    assert json.loads(stub.chat_model(sleep=sleeps).complete(ASK, json_schema=schema)) == json.loads(answer)
    [request] = stub.chat_requests
    assert request["response_format"] == {"type": "json_schema",
                                          "json_schema": {"name": "answer", "schema": schema, "strict": True}}


def test_answer_that_breaks_the_schema_is_retried_then_rejected(stub, sleeps):
    stub.enqueue("not json", json.dumps({"ltl": "F kitchen"}))
    model = stub.chat_model(sleep=sleeps, output_retries=1)
    with pytest.raises(LLMOutputError) as caught:
        model.complete(ASK, json_schema=ltl_answer_schema())
    assert caught.value.answers == ("not json", '{"ltl": "F kitchen"}')
    assert "not valid JSON" in caught.value.errors[0]
    assert "'english' is a required property" in caught.value.errors[1]


def test_grammar_goes_out_in_the_extra_body_and_the_answer_is_checked(stub):
    grammar = ltl_gbnf(["kitchen", "bath"])
    stub.enqueue("F kitchen & G !bath", "F garage")
    model = stub.chat_model(output_retries=0)
    assert model.complete(ASK, grammar=grammar) == "F kitchen & G !bath"
    assert stub.chat_requests[0]["grammar"] == grammar
    with pytest.raises(LLMOutputError, match="does not follow the required grammar"):
        model.complete(ASK, grammar=grammar)


def test_grammar_field_name_is_configurable_for_vllm(stub):
    stub.enqueue("F kitchen")
    stub.chat_model(grammar_field="guided_grammar").complete(ASK, grammar=ltl_gbnf(["kitchen"]))
    [request] = stub.chat_requests
    assert "guided_grammar" in request and "grammar" not in request


def test_dotted_grammar_field_nests_for_new_vllm(stub):
    stub.enqueue("F kitchen")
    grammar = ltl_gbnf(["kitchen"])
    stub.chat_model(grammar_field="structured_outputs.grammar").complete(ASK, grammar=grammar)
    assert stub.chat_requests[0]["structured_outputs"] == {"grammar": grammar}


def test_fenced_grammar_answer_is_unwrapped(stub):
    stub.enqueue("```\nF kitchen\n```")
    assert stub.chat_model().complete(ASK, grammar=ltl_gbnf(["kitchen"])) == "F kitchen"


def test_auto_mode_moves_rejected_constraints_into_the_prompt(stub):
    grammar = ltl_gbnf(["kitchen"])
    stub.enqueue(Failure.server_error(400), "F kitchen", "G kitchen")
    model = stub.chat_model()
    assert model.complete(ASK, grammar=grammar) == "F kitchen"
    assert model.complete(ASK, grammar=grammar) == "G kitchen"
    first, second, third = stub.chat_requests
    assert first["grammar"] == grammar
    for later in (second, third):
        assert "grammar" not in later
        assert later["messages"][-1]["role"] == "system" and grammar in later["messages"][-1]["content"]


def test_native_mode_reports_a_rejected_constraint(stub):
    stub.enqueue(Failure.server_error(400))
    with pytest.raises(LLMError, match="rejected the request: HTTP 400"):
        stub.chat_model(structured_output="native").complete(ASK, json_schema=ltl_answer_schema())


def test_prompt_mode_never_sends_native_constraints():
    schema = ltl_answer_schema()
    request = build_chat_request("m", ASK, grammar=None, json_schema=schema, temperature=0.0, max_tokens=9,
                                 stop=None, native_schema=False, native_grammar=False)
    assert "response_format" not in request and "extra_body" not in request
    assert json.dumps(schema, sort_keys=True) in request["messages"][-1]["content"]


def test_grammar_wins_over_schema_when_both_are_native():
    request = build_chat_request("m", ASK, grammar="root ::= \"x\"", json_schema={"type": "string"},
                                 temperature=0.0, max_tokens=9, stop=None, seed=3)
    assert request["extra_body"] == {"grammar": 'root ::= "x"'} and "response_format" not in request
    assert request["seed"] == 3
    assert "JSON schema" in request["messages"][-1]["content"]


def test_client_side_rate_limit_spaces_requests(stub):
    stub.enqueue(*["F kitchen"] * 4)
    model = stub.chat_model(requests_per_minute=600)
    started = time.monotonic()
    for _ in range(4):
        model.complete(ASK)
    assert time.monotonic() - started >= 0.3  # the first request is free, then one every 0.1 s
    times = [r.received_at for r in stub.requests]
    gaps = [later - earlier for earlier, later in itertools.pairwise(times)]
    # Arrivals carry the machine's scheduling jitter (a late arrival shortens the next gap), so the spacing is
    # checked over the three intervals together: bunched requests would arrive within milliseconds.
    assert times[-1] - times[0] >= 0.2, gaps


def test_missing_credentials_are_bad_input():
    from clarinav.errors import InputError
    from clarinav.llm.openai_backend import OpenAIChatModel

    with pytest.raises(InputError, match="OPENAI_API_KEY"):
        OpenAIChatModel("gpt-4o-mini")


def test_local_servers_need_no_api_key(stub, monkeypatch):
    from clarinav.llm.openai_backend import OpenAIChatModel

    monkeypatch.setenv("OPENAI_BASE_URL", stub.base_url)
    stub.enqueue("F kitchen")
    model = OpenAIChatModel("llama3.2", backoff_base=0.001)
    assert model.complete(ASK) == "F kitchen"
    assert stub.requests[0].headers["authorization"] == "Bearer not-needed"
