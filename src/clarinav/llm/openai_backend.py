"""Chat models behind any OpenAI-compatible server: OpenAI, Azure, vLLM, Ollama, llama.cpp server.

Built on the official `openai` SDK (configured by its own OPENAI_API_KEY and OPENAI_BASE_URL), with the SDK's
retries switched off: the loop here retries 429, 5xx, time-outs, connection errors and empty or unreadable
responses with jittered exponential backoff, honours Retry-After, and paces requests with a token bucket.
A JSON schema goes out as `response_format` (strict json_schema) and a GBNF grammar as the extra body field
llama.cpp and vLLM read. With `structured_output="auto"` a server that answers 400 to either is asked again
without them, the constraint moving into the prompt; the answer is checked against both either way.
"""

from __future__ import annotations

import json
import os
import random
import threading
import time
from collections.abc import Callable, Sequence
from typing import Any

from clarinav.errors import InputError
from clarinav.llm.base import Message, message_dicts
from clarinav.llm.errors import LLMError, LLMOutputError
from clarinav.llm.pacing import RetryPolicy, TokenBucket, retry_after_seconds
from clarinav.llm.validation import check_constrained_output

STRUCTURED_OUTPUT_MODES = ("auto", "native", "prompt")
RETRYABLE_STATUS = frozenset({408, 409, 429})
PLACEHOLDER_API_KEY = "not-needed"


class _Malformed(Exception):
    """A 200 response without a usable answer in it."""


def schema_instruction(json_schema: dict) -> str:
    return ("Answer with one JSON object and nothing else. It must match this JSON schema:\n"
            + json.dumps(json_schema, sort_keys=True))


def grammar_instruction(grammar: str) -> str:
    return ("Answer with text that matches this GBNF grammar exactly, with nothing before or after it:\n"
            + grammar)


def build_chat_request(model: str, messages: Sequence[Message], *, grammar: str | None,
                       json_schema: dict | None, temperature: float, max_tokens: int,
                       stop: Sequence[str] | None, seed: int | None = None, native_schema: bool = True,
                       native_grammar: bool = True, grammar_field: str = "grammar") -> dict[str, Any]:
    """Keyword arguments for `client.chat.completions.create`; constraints not sent natively go in the prompt.

    A native grammar, the tighter constraint, wins over a native schema (llama.cpp refuses both at once).
    """
    if max_tokens < 1:
        raise ValueError("max_tokens must be >= 1")
    if not 0.0 <= temperature <= 2.0:
        raise ValueError("temperature must be between 0 and 2")
    send_grammar = grammar is not None and native_grammar
    send_schema = json_schema is not None and native_schema and not send_grammar
    instructions = []
    if json_schema is not None and not send_schema:
        instructions.append(schema_instruction(json_schema))
    if grammar is not None and not send_grammar:
        instructions.append(grammar_instruction(grammar))
    wire = message_dicts(messages) + [{"role": "system", "content": text} for text in instructions]
    request: dict[str, Any] = {"model": model, "messages": wire, "temperature": temperature,
                               "max_tokens": max_tokens}
    if stop:
        request["stop"] = list(stop)
    if seed is not None:
        request["seed"] = seed
    if send_schema:
        request["response_format"] = {"type": "json_schema",
                                      "json_schema": {"name": "answer", "schema": json_schema, "strict": True}}
    if send_grammar:
        request["extra_body"] = nested_field(grammar_field, grammar)
    return request


def nested_field(dotted_name: str, value: Any) -> dict[str, Any]:
    """{"a": {"b": value}} for "a.b": vLLM >= 0.12 reads the grammar from structured_outputs.grammar."""
    parts = [part for part in dotted_name.split(".") if part]
    if not parts:
        raise ValueError("the grammar field name is empty")
    body: dict[str, Any] = {parts[-1]: value}
    for part in reversed(parts[:-1]):
        body = {part: body}
    return body


def response_text(response: Any) -> str:
    """The assistant text of a chat completion, or _Malformed if there is none."""
    choices = getattr(response, "choices", None)
    if not choices:
        raise _Malformed("the response has no choices")
    message = getattr(choices[0], "message", None)
    content = getattr(message, "content", None)
    if not isinstance(content, str) or not content.strip():
        refusal = getattr(message, "refusal", None)
        raise _Malformed(f"the model refused: {refusal}" if refusal else "the response has empty content")
    return content.strip()


class OpenAIChatModel:
    """`ChatModel` over the OpenAI chat completions API."""

    def __init__(self, model: str, *, base_url: str | None = None, api_key: str | None = None,
                 timeout: float = 60.0, max_retries: int = 4, backoff_base: float = 0.5,
                 backoff_max: float = 20.0, max_retry_after: float = 60.0, output_retries: int = 1,
                 requests_per_minute: float | None = None, burst: int = 1, structured_output: str = "auto",
                 grammar_field: str | None = "grammar", seed: int | None = None, jitter_seed: int | None = None,
                 sleep: Callable[[float], None] = time.sleep) -> None:
        import openai

        if not model:
            raise InputError("an OpenAI-compatible model needs a name, as in openai:gpt-4o-mini")
        if structured_output not in STRUCTURED_OUTPUT_MODES:
            raise InputError(f"structured_output must be one of {', '.join(STRUCTURED_OUTPUT_MODES)}, "
                             f"not {structured_output!r}")
        if grammar_field is not None and not any(grammar_field.split(".")):
            raise InputError(f"the grammar field name {grammar_field!r} is empty")
        if timeout <= 0 or output_retries < 0:
            raise InputError("the LLM timeout must be > 0 and output_retries >= 0")
        try:
            self.retry_policy = RetryPolicy(max_retries, backoff_base, backoff_max, max_retry_after)
        except ValueError as error:
            raise InputError(f"bad LLM retry settings: {error}") from error
        base_url = base_url or os.environ.get("OPENAI_BASE_URL") or None
        api_key = api_key or os.environ.get("OPENAI_API_KEY") or None
        if api_key is None and base_url is None:
            raise InputError("openai: models need OPENAI_API_KEY (or OPENAI_BASE_URL for a local server such as "
                             "Ollama, vLLM or llama.cpp server)")
        self.name = f"openai:{model}"
        self.model = model
        self.timeout = timeout
        self.output_retries = output_retries
        self.seed = seed
        self.structured_output = structured_output
        self.grammar_field = grammar_field
        self._native_schema = structured_output != "prompt"
        self._native_grammar = grammar_field is not None and structured_output != "prompt"
        self._bucket = TokenBucket(requests_per_minute, burst) if requests_per_minute else None
        self._rng = random.Random(jitter_seed)
        self._rng_lock = threading.Lock()
        self._sleep = sleep
        self.client = openai.OpenAI(api_key=api_key or PLACEHOLDER_API_KEY, base_url=base_url,
                                    timeout=timeout, max_retries=0)
        self.base_url = str(self.client.base_url).rstrip("/")

    def close(self) -> None:
        self.client.close()

    def complete(self, messages: Sequence[Message], *, grammar: str | None = None,
                 json_schema: dict | None = None, temperature: float = 0.0, max_tokens: int = 512,
                 stop: Sequence[str] | None = None) -> str:
        invalid_answers: list[str] = []
        invalid_reasons: list[str] = []
        failures = 0
        while True:
            request = build_chat_request(self.model, messages, grammar=grammar, json_schema=json_schema,
                                         temperature=temperature, max_tokens=max_tokens, stop=stop,
                                         seed=self.seed, native_schema=self._native_schema,
                                         native_grammar=self._native_grammar, grammar_field=self.grammar_field
                                         or "grammar")
            try:
                text = self._send(request)
                return check_constrained_output(text, grammar, json_schema)
            except LLMOutputError as error:
                invalid_answers += error.answers
                invalid_reasons += error.errors
                if len(invalid_answers) > self.output_retries:
                    raise LLMOutputError(f"{self.name}: {error.message}", invalid_answers,
                                         invalid_reasons) from error
            except _Transient as problem:
                if failures >= self.retry_policy.max_retries:
                    raise LLMError(f"{self.name} at {self.base_url}: {problem} "
                                   f"(gave up after {_attempts(failures + 1)})") from problem.__cause__
                wait = problem.retry_after
                if wait is not None and wait > self.retry_policy.max_retry_after:
                    raise LLMError(f"{self.name} at {self.base_url}: {problem}; the server asks to wait "
                                   f"{wait:g} s, longer than the {self.retry_policy.max_retry_after:g} s "
                                   "allowed") from problem.__cause__
                with self._rng_lock:
                    backoff = self.retry_policy.backoff(failures, self._rng)
                self._sleep(backoff if wait is None else wait)
                failures += 1
            except _ConstraintRejected as problem:
                if not self._drop_native_constraints(request):
                    raise LLMError(f"{self.name} at {self.base_url} rejected the request: {problem}") from None

    def _drop_native_constraints(self, request: dict[str, Any]) -> bool:
        """After a 400 in auto mode, stop sending the native constraints this request carried."""
        if self.structured_output != "auto":
            return False
        dropped = False
        if "response_format" in request and self._native_schema:
            self._native_schema, dropped = False, True
        if "extra_body" in request and self._native_grammar:
            self._native_grammar, dropped = False, True
        return dropped

    def _send(self, request: dict[str, Any]) -> str:
        """One HTTP round trip, its failures sorted into transient, constraint-related and fatal."""
        import openai

        if self._bucket is not None:
            self._bucket.acquire()
        try:
            return response_text(self.client.chat.completions.create(**request))
        except openai.APITimeoutError as error:
            raise _Transient(f"no answer within {self.timeout:g} s") from error
        except openai.APIConnectionError as error:
            raise _Transient(f"cannot reach the server ({_root_cause(error)})") from error
        except (openai.AuthenticationError, openai.PermissionDeniedError) as error:
            raise LLMError(f"{self.name} at {self.base_url}: authentication failed (HTTP {error.status_code}); "
                           "check OPENAI_API_KEY") from None
        except openai.NotFoundError as error:
            raise LLMError(f"{self.name} at {self.base_url}: not found (HTTP 404): {_status_message(error)}; "
                           "check the model name and OPENAI_BASE_URL") from None
        except openai.BadRequestError as error:
            raise _ConstraintRejected(f"HTTP 400: {_status_message(error)}") from None
        except openai.APIStatusError as error:
            if error.status_code >= 500 or error.status_code in RETRYABLE_STATUS:
                raise _Transient(f"HTTP {error.status_code}: {_status_message(error)}",
                                 retry_after_seconds(error.response.headers)) from error
            raise LLMError(f"{self.name} at {self.base_url}: HTTP {error.status_code}: "
                           f"{_status_message(error)}") from None
        except (openai.APIResponseValidationError, json.JSONDecodeError, _Malformed) as error:
            raise _Transient(f"malformed response: {error}") from error


class _Transient(Exception):
    def __init__(self, message: str, retry_after: float | None = None) -> None:
        super().__init__(message)
        self.retry_after = retry_after


class _ConstraintRejected(Exception):
    """HTTP 400, which in auto mode may mean the server does not know response_format or grammar."""


def _attempts(count: int) -> str:
    return "1 attempt" if count == 1 else f"{count} attempts"


def _status_message(error: Any) -> str:
    body = getattr(error, "body", None)
    if isinstance(body, dict):
        inner = body.get("error", body)
        if isinstance(inner, dict) and inner.get("message"):
            return " ".join(str(inner["message"]).split())
        if isinstance(inner, str):
            return " ".join(inner.split())
    return " ".join(str(getattr(error, "message", error)).split())


def _root_cause(error: BaseException) -> str:
    while error.__cause__ is not None:
        error = error.__cause__
    return " ".join(str(error).split()) or type(error).__name__
