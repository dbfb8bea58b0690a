"""The validation contract: model output is untrusted input, parsed and checked before anyone uses it.

Backends call `check_constrained_output` on every answer (a server may ignore a grammar or schema). Callers
use `complete_validated` with their own parser: an answer that fails is shown back to the model with the
reason, once by default, and a second failure raises `LLMOutputError`, the signal to fall back to the
embedded default.
"""

from __future__ import annotations

import json
import re
from collections.abc import Callable, Sequence
from typing import Any, TypeVar

from clarinav.errors import InputError
from clarinav.llm.base import ChatModel, Message
from clarinav.llm.errors import LLMOutputError
from clarinav.llm.gbnf import gbnf_checker

T = TypeVar("T")
PARSE_ERRORS: tuple[type[Exception], ...] = (ValueError, TypeError, KeyError, InputError, LLMOutputError)
_FENCE = re.compile(r"^```[a-zA-Z]*\s*\n?(.*?)\n?```$", re.DOTALL)


def strip_code_fence(text: str) -> str:
    """The text inside one surrounding Markdown code fence, which chat models like to add around JSON."""
    match = _FENCE.match(text.strip())
    return match.group(1).strip() if match else text.strip()


def parse_json_answer(text: str, schema: dict | None = None) -> Any:
    """Decode a JSON answer and, when a schema is given, validate it (JSON Schema 2020-12)."""
    import jsonschema

    try:
        value = json.loads(strip_code_fence(text))
    except json.JSONDecodeError as error:
        raise ValueError(f"the answer is not valid JSON ({error.msg} at line {error.lineno}, "
                         f"column {error.colno})") from error
    if schema is not None:
        validator = jsonschema.Draft202012Validator(schema)
        problem = jsonschema.exceptions.best_match(validator.iter_errors(value))
        if problem is not None:
            where = "/".join(str(part) for part in problem.absolute_path) or "the top level"
            raise ValueError(f"the JSON answer does not match the schema at {where}: {problem.message}")
    return value


def check_constrained_output(text: str, grammar: str | None, json_schema: dict | None) -> str:
    """Return the answer if it honours the requested grammar and schema; raise LLMOutputError if not."""
    if json_schema is not None or grammar is not None:
        text = strip_code_fence(text)
    if json_schema is not None:
        try:
            parse_json_answer(text, json_schema)
        except ValueError as error:
            raise LLMOutputError(str(error), answers=[text], errors=[str(error)]) from error
    if grammar is not None:
        problem = gbnf_checker(grammar).error(text)
        if problem is not None:
            message = f"the answer does not follow the required grammar: {problem}"
            raise LLMOutputError(message, answers=[text], errors=[message])
    return text


def feedback_message(error: str) -> Message:
    return Message("user", f"Your answer was invalid: {error}. Answer again.")


def complete_validated(model: ChatModel, messages: Sequence[Message], parse: Callable[[str], T],
                       retries: int = 1, **options: Any) -> T:
    """Ask `model`, parse the answer with `parse`, and give the model `retries` chances to fix a bad one.

    `parse` signals a bad answer by raising ValueError, TypeError, KeyError or InputError (an answer the
    backend itself rejected for its grammar or schema counts too). `options` go to `model.complete`
    (grammar, json_schema, temperature, max_tokens, stop). Raises LLMOutputError after the last failure;
    transport failures (LLMError) propagate unchanged.
    """
    if retries < 0:
        raise ValueError("retries must be >= 0")
    conversation = list(messages)
    answers: list[str] = []
    errors: list[str] = []
    for _ in range(retries + 1):
        try:
            answer = model.complete(conversation, **options)
        except LLMOutputError as error:
            answer = error.answers[-1] if error.answers else ""
            reason = error.errors[-1] if error.errors else error.message
        else:
            try:
                return parse(answer)
            except PARSE_ERRORS as error:
                reason = str(error) or type(error).__name__
        answers.append(answer)
        errors.append(reason)
        conversation += [Message("assistant", answer), feedback_message(reason)]
    raise LLMOutputError(f"{model.name} gave no valid answer in {len(answers)} attempt(s); last problem: "
                         f"{errors[-1]}", answers=answers, errors=errors)
