"""The stub server itself: embeddings, model list, scripting, recording."""

from __future__ import annotations

import math

import pytest

from clarinav.llm import Message
from clarinav.llm.stub import StubLLMServer, stub_embedding


def sdk_client(stub):
    import openai

    return openai.OpenAI(api_key="stub-key", base_url=stub.base_url, max_retries=0, timeout=5)


def test_embeddings_are_deterministic_unit_vectors(stub):
    client = sdk_client(stub)
    first = client.embeddings.create(model="embed", input=["kitchen", "bath", "kitchen"])
    vectors = [item.embedding for item in first.data]
    assert len(vectors) == 3 and all(len(v) == 16 for v in vectors)
    assert vectors[0] == vectors[2] != vectors[1]
    assert all(math.isclose(sum(x * x for x in v), 1.0, rel_tol=1e-9) for v in vectors)
    assert vectors[0] == pytest.approx(stub_embedding("kitchen"))
    again = client.embeddings.create(model="embed", input="kitchen", dimensions=5)
    assert again.data[0].embedding == pytest.approx(stub_embedding("kitchen", 5))
    assert stub.requests[0].body["input"] == ["kitchen", "bath", "kitchen"]


def test_model_list_and_unknown_paths(stub):
    client = sdk_client(stub)
    assert [m.id for m in client.models.list()] == ["stub-model"]
    import openai

    with pytest.raises(openai.NotFoundError):
        client.completions.create(model="stub-model", prompt="x")


def test_responder_answers_when_the_script_is_empty():
    def echo(messages):
        return messages[-1]["content"].upper()

    with StubLLMServer(["scripted"], responder=echo) as stub:
        model = stub.chat_model()
        assert model.complete([Message("user", "one")]) == "scripted"
        assert model.complete([Message("user", "two")]) == "TWO"
    with StubLLMServer(echo) as stub:
        assert stub.chat_model().complete([{"role": "user", "content": "dict"}]) == "DICT"


def test_exhausted_script_fails_loudly(stub):
    from clarinav.llm import LLMError

    with pytest.raises(LLMError, match="no scripted reply left"):
        stub.chat_model().complete([Message("user", "x")])


def test_base_url_needs_a_running_server():
    with pytest.raises(RuntimeError, match="context manager"):
        _ = StubLLMServer().base_url
