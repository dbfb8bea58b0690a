"""Fixtures for the LLM layer tests: a stub server and a sleep that records instead of waiting."""

from __future__ import annotations

import pytest

from clarinav.llm.stub import StubLLMServer


class RecordingSleep:
    def __init__(self) -> None:
        self.calls: list[float] = []

    def __call__(self, seconds: float) -> None:
        self.calls.append(seconds)


@pytest.fixture
def stub():
    with StubLLMServer() as server:
        yield server


@pytest.fixture
def sleeps() -> RecordingSleep:
    return RecordingSleep()


@pytest.fixture(autouse=True)
def no_llm_environment(monkeypatch):
    """Tests must not pick up a developer's real LLM configuration."""
    for variable in ("CLARINAV_LLM", "CLARINAV_LLM_TIMEOUT", "CLARINAV_LLM_MAX_RETRIES", "CLARINAV_LLM_RPM",
                     "CLARINAV_LLM_STRUCTURED_OUTPUT", "CLARINAV_LLM_GRAMMAR_FIELD", "OPENAI_API_KEY",
                     "OPENAI_BASE_URL"):
        monkeypatch.delenv(variable, raising=False)
