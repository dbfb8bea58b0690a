"""Errors of the LLM layer.

`LLMError` (exit 3) means the model could not be used: server unreachable, authentication refused,
persistent 5xx, time-outs, responses with nothing in them. `LLMOutputError` is the narrower case where the
model answered but the answer failed validation even after feedback; callers catch it to fall back to the
embedded default instead of trusting the model.
"""

from __future__ import annotations

from collections.abc import Sequence

from clarinav.errors import ClarinavError


class LLMError(ClarinavError):
    """The language model could not produce a usable answer (exit code 3)."""

    exit_code = 3


class LLMOutputError(LLMError):
    """The model answered, but no answer passed validation; `answers` and `errors` keep every attempt."""

    def __init__(self, message: str, answers: Sequence[str] = (), errors: Sequence[str] = ()) -> None:
        super().__init__(message)
        self.answers = tuple(answers)
        self.errors = tuple(errors)
