"""An LLM the user named that cannot be used is exit 3; the embedded default answers only when asked."""

from __future__ import annotations

import json

import pytest

from clarinav.cli.main import main
from clarinav.llm import LLMError, LLMOutputError, get_chat_model, may_fall_back


@pytest.fixture
def unreachable(monkeypatch):
    monkeypatch.setenv("OPENAI_BASE_URL", "http://127.0.0.1:1/v1")
    monkeypatch.setenv("CLARINAV_LLM_MAX_RETRIES", "0")
    monkeypatch.delenv("OPENAI_API_KEY", raising=False)
    monkeypatch.delenv("CLARINAV_LLM_FALLBACK", raising=False)


def test_an_unreachable_llm_given_explicitly_is_exit_3_in_one_line(unreachable, capsys):
    assert main(["translate", "--world", "office", "--llm", "openai:x", "go to the kitchen"]) == 3
    error = capsys.readouterr().err
    assert error.count("\n") == 1 and "cannot reach" in error


def test_the_embedded_default_answers_when_the_fallback_was_asked_for(unreachable, capsys):
    assert main(["translate", "--world", "office", "--llm", "openai:x", "--llm-fallback", "--json",
                 "go to the kitchen"]) == 0
    captured = capsys.readouterr()
    assert json.loads(captured.out)["ltl"] == "F kitchen"
    assert "warning" in captured.err and "cannot reach" in captured.err


def test_the_fallback_variable_is_the_flags_default(unreachable, monkeypatch):
    monkeypatch.setenv("CLARINAV_LLM_FALLBACK", "1")
    assert may_fall_back(LLMError("down"), get_chat_model("openai:x"))
    assert not may_fall_back(LLMError("down"), get_chat_model("openai:x", fallback_when_unavailable=False))


def test_a_bad_answer_always_falls_back(unreachable):
    assert may_fall_back(LLMOutputError("invalid"), get_chat_model("openai:x"))
    assert not may_fall_back(LLMError("down"), get_chat_model("openai:x"))
