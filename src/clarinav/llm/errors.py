"""Errors of the LLM layer.

`LLMError` (exit 3) means the model could not be used: server unreachable, authentication refused,
persistent 5xx, time-outs, responses with nothing in them. `LLMOutputError` is the narrower case where the
model answered but the answer failed validation even after feedback; callers catch it to fall back to the
embedded default instead of trusting the model. A model the user named that cannot be used is not papered
over: callers fall back then only when the user asked for it (`--llm-fallback`, CLARINAV_LLM_FALLBACK=1),
which `may_fall_back` decides.
"""

from __future__ import annotations

from collections.abc import Sequence

from typing import Any

from clarinav.errors import ClarinavError

FALLBACK_ATTRIBUTE = "fallback_when_unavailable"


class LLMError(ClarinavError):
    """The language model could not produce a usable answer (exit code 3)."""

    exit_code = 3


class LLMOutputError(LLMError):
    """The model answered, but no answer passed validation; `answers` and `errors` keep every attempt."""

    def __init__(self, message: str, answers: Sequence[str] = (), errors: Sequence[str] = ()) -> None:
        super().__init__(message)
        self.answers = tuple(answers)
        self.errors = tuple(errors)


def may_fall_back(error: LLMError, model: Any) -> bool:
    """Whether a caller may answer with its embedded default after `error` from `model`: always when the model
    answered badly (LLMOutputError); when it could not be used at all, only if the user asked for a fallback
    (`get_chat_model(..., fallback_when_unavailable=True)`)."""
    return isinstance(error, LLMOutputError) or bool(getattr(model, FALLBACK_ATTRIBUTE, False))
