"""Choosing a model from --llm, CLARINAV_LLM and options."""

from __future__ import annotations

import argparse

import pytest

from clarinav.errors import InputError
from clarinav.llm import ChatModel, add_llm_option, chat_model_from_args, get_chat_model
from clarinav.llm.openai_backend import OpenAIChatModel


def test_no_spec_and_no_environment_means_no_llm():
    assert get_chat_model() is None
    assert get_chat_model(None) is None


def test_spec_comes_from_the_environment(monkeypatch, stub):
    monkeypatch.setenv("CLARINAV_LLM", "openai:llama3.2")
    monkeypatch.setenv("OPENAI_BASE_URL", stub.base_url)
    model = get_chat_model()
    assert isinstance(model, OpenAIChatModel)
    assert model.name == "openai:llama3.2" and model.base_url == stub.base_url


def test_flag_beats_environment_and_none_disables(monkeypatch):
    monkeypatch.setenv("CLARINAV_LLM", "openai:gpt-4o-mini")
    monkeypatch.setenv("OPENAI_API_KEY", "sk-test")
    assert get_chat_model("") is None
    assert get_chat_model("none") is None
    assert get_chat_model("openai:other").name == "openai:other"


def test_environment_tuning_and_explicit_options(monkeypatch):
    monkeypatch.setenv("OPENAI_API_KEY", "sk-test")
    monkeypatch.setenv("CLARINAV_LLM_TIMEOUT", "7.5")
    monkeypatch.setenv("CLARINAV_LLM_MAX_RETRIES", "2")
    monkeypatch.setenv("CLARINAV_LLM_GRAMMAR_FIELD", "guided_grammar")
    model = get_chat_model("openai:m", max_retries=9)
    assert model.timeout == 7.5 and model.retry_policy.max_retries == 9
    assert model.grammar_field == "guided_grammar"
    assert isinstance(model, ChatModel)
    monkeypatch.setenv("CLARINAV_LLM_RPM", "lots")
    with pytest.raises(InputError, match="CLARINAV_LLM_RPM must be a float"):
        get_chat_model("openai:m")


@pytest.mark.parametrize("spec, message", [
    ("gpt-4o", "unknown LLM spec 'gpt-4o'"),
    ("anthropic:claude", "unknown LLM spec"),
    ("openai:", "names no model"),
    ("gguf:  ", "names no file"),
])
def test_bad_specs_are_bad_input(spec, message):
    with pytest.raises(InputError, match=message) as caught:
        get_chat_model(spec)
    assert caught.value.exit_code == 2
    assert "--llm" in str(caught.value)


def test_bad_spec_in_the_environment_names_the_variable(monkeypatch):
    monkeypatch.setenv("CLARINAV_LLM", "chatgpt")
    with pytest.raises(InputError, match="CLARINAV_LLM"):
        get_chat_model()


def test_unknown_options_are_bad_input(monkeypatch):
    monkeypatch.setenv("OPENAI_API_KEY", "sk-test")
    with pytest.raises(InputError, match="unknown option.*temprature"):
        get_chat_model("openai:m", temprature=0.3)
    with pytest.raises(InputError, match="structured_output"):
        get_chat_model("openai:m", structured_output="sometimes")
    with pytest.raises(InputError, match="grammar field name"):
        get_chat_model("openai:m", grammar_field=".")
    with pytest.raises(InputError, match="retry settings"):
        get_chat_model("openai:m", max_retries=-1)


def test_cli_flag_helpers(monkeypatch):
    monkeypatch.setenv("OPENAI_API_KEY", "sk-test")
    parser = argparse.ArgumentParser()
    add_llm_option(parser)
    assert chat_model_from_args(parser.parse_args([])) is None
    assert chat_model_from_args(parser.parse_args(["--llm", "openai:m"])).name == "openai:m"
    assert "CLARINAV_LLM" in parser.format_help()
