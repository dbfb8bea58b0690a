"""A scripted OpenAI-protocol server on 127.0.0.1, for tests of anything that talks to an LLM.

    with StubLLMServer(["F kitchen", Failure.server_error(), "G !bath"]) as stub:
        model = stub.chat_model()            # an OpenAIChatModel pointed at the stub, tiny backoff
        model.complete([Message("user", "go to the kitchen")])
        stub.chat_requests[0]["messages"]    # what the client actually sent

Each chat request consumes the next scripted step: a reply string, or a `Failure` (HTTP error with optional
Retry-After, slow answer, malformed JSON, no choices, empty content). When the script is empty the
`responder(messages)` callable answers, if given (it may also be passed in place of the script); otherwise the stub answers 400 so a test that asks more
than it scripted fails loudly instead of being retried. /v1/embeddings returns deterministic unit vectors
derived from a hash of each input (`stub_embedding`). Built on the standard library's http.server so it
starts in milliseconds and needs no event loop.
"""

from __future__ import annotations

import hashlib
import json
import math
import struct
import threading
import time
from collections import deque
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass, field
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from typing import Any, Self

Responder = Callable[[list[dict[str, Any]]], "str | Failure"]


@dataclass(frozen=True)
class Failure:
    """One scripted misbehaviour of the stub."""

    kind: str
    status: int = 500
    retry_after: float | None = None
    delay: float = 0.0
    reply: str = ""

    @classmethod
    def server_error(cls, status: int = 500) -> Failure:
        return cls("status", status=status)

    @classmethod
    def rate_limited(cls, retry_after: float | None = 1.0) -> Failure:
        return cls("status", status=429, retry_after=retry_after)

    @classmethod
    def unauthorized(cls) -> Failure:
        return cls("status", status=401)

    @classmethod
    def slow(cls, delay: float, reply: str = "too late") -> Failure:
        return cls("slow", delay=delay, reply=reply)

    @classmethod
    def malformed_json(cls) -> Failure:
        return cls("malformed_json")

    @classmethod
    def empty_choices(cls) -> Failure:
        return cls("empty_choices")

    @classmethod
    def empty_content(cls) -> Failure:
        return cls("empty_content")


@dataclass(frozen=True)
class RecordedRequest:
    """One request the stub received; header names are lower-cased."""

    method: str
    path: str
    headers: dict[str, str]
    body: Any
    received_at: float = field(compare=False)


def stub_embedding(text: str, dimensions: int = 16) -> list[float]:
    """A unit vector that depends only on `text`: SHA-256 in counter mode, read as floats in [-1, 1]."""
    values: list[float] = []
    counter = 0
    while len(values) < dimensions:
        digest = hashlib.sha256(f"{counter}:{text}".encode()).digest()
        values.extend(v / 2**31 - 1.0 for v in struct.unpack(">8I", digest))
        counter += 1
    vector = values[:dimensions]
    norm = math.sqrt(sum(v * v for v in vector)) or 1.0
    return [v / norm for v in vector]


def _completion_body(model: str, number: int, content: str | None) -> dict[str, Any]:
    return {
        "id": f"chatcmpl-stub-{number}", "object": "chat.completion", "created": 0, "model": model,
        "choices": [{"index": 0, "finish_reason": "stop", "message": {"role": "assistant", "content": content}}],
        "usage": {"prompt_tokens": 1, "completion_tokens": 1, "total_tokens": 2},
    }


class StubLLMServer:
    """Context manager running the stub on a random free port of 127.0.0.1."""

    def __init__(self, replies: Iterable[str | Failure] | Responder = (), responder: Responder | None = None,
                 model: str = "stub-model", embedding_dimensions: int = 16, api_key: str | None = None) -> None:
        script: Iterable[str | Failure] = ()
        if callable(replies):
            responder = replies
        else:
            script = replies
        self.model = model
        self.responder = responder
        self.embedding_dimensions = embedding_dimensions
        self.api_key = api_key
        self.requests: list[RecordedRequest] = []
        self._script: deque[str | Failure] = deque(script)
        self._lock = threading.Lock()
        self._server: ThreadingHTTPServer | None = None
        self._thread: threading.Thread | None = None

    def enqueue(self, *steps: str | Failure) -> None:
        with self._lock:
            self._script.extend(steps)

    @property
    def base_url(self) -> str:
        if self._server is None:
            raise RuntimeError("the stub server is not running; use it as a context manager")
        return f"http://127.0.0.1:{self._server.server_address[1]}/v1"

    @property
    def chat_requests(self) -> list[dict[str, Any]]:
        """Bodies of the chat completion requests received so far, oldest first."""
        with self._lock:
            return [r.body for r in self.requests if r.path.endswith("/chat/completions")]

    def chat_model(self, model: str | None = None, **options: Any):  # -> OpenAIChatModel
        """An OpenAIChatModel talking to this stub, with millisecond backoff unless `options` say otherwise."""
        from clarinav.llm.openai_backend import OpenAIChatModel

        options.setdefault("api_key", self.api_key or "stub-key")
        options.setdefault("backoff_base", 0.001)
        options.setdefault("backoff_max", 0.01)
        options.setdefault("timeout", 5.0)
        return OpenAIChatModel(model or self.model, base_url=self.base_url, **options)

    def __enter__(self) -> Self:
        server = ThreadingHTTPServer(("127.0.0.1", 0), self._handler_class())
        server.daemon_threads = True
        server.block_on_close = False
        self._server = server
        self._thread = threading.Thread(target=server.serve_forever, kwargs={"poll_interval": 0.05},
                                        name="clarinav-llm-stub", daemon=True)
        self._thread.start()
        return self

    def __exit__(self, *exc_info: object) -> None:
        if self._server is not None:
            self._server.shutdown()
            self._server.server_close()
        if self._thread is not None:
            self._thread.join(timeout=5)
        self._server, self._thread = None, None

    def _next_step(self, messages: list[dict[str, Any]]) -> str | Failure:
        with self._lock:
            if self._script:
                return self._script.popleft()
        if self.responder is not None:
            return self.responder(messages)
        return Failure("status", status=400, reply="the stub has no scripted reply left")

    def _record(self, handler: BaseHTTPRequestHandler, body: Any) -> int:
        with self._lock:
            self.requests.append(RecordedRequest(handler.command, handler.path,
                                                 {k.lower(): v for k, v in handler.headers.items()},
                                                 body, time.monotonic()))
            return len(self.requests)

    def _handler_class(self) -> type[BaseHTTPRequestHandler]:
        stub = self

        class Handler(BaseHTTPRequestHandler):
            protocol_version = "HTTP/1.0"  # one request per connection: nothing outlives the context

            def log_message(self, format: str, *args: Any) -> None:
                """Quiet: tests read `stub.requests`, not stderr."""

            def send_json(self, status: int, payload: Any, headers: dict[str, str] | None = None) -> None:
                self.send_raw(status, json.dumps(payload).encode(), headers)

            def send_raw(self, status: int, data: bytes, headers: dict[str, str] | None = None) -> None:
                try:
                    self.send_response(status)
                    self.send_header("Content-Type", "application/json")
                    self.send_header("Content-Length", str(len(data)))
                    for key, value in (headers or {}).items():
                        self.send_header(key, value)
                    self.end_headers()
                    self.wfile.write(data)
                except (BrokenPipeError, ConnectionResetError):
                    self.close_connection = True

            def send_error_json(self, status: int, message: str, headers: dict[str, str] | None = None) -> None:
                error_type = {401: "authentication_error", 429: "rate_limit_error"}.get(status, "server_error")
                self.send_json(status, {"error": {"message": message, "type": error_type, "code": status}},
                               headers)

            def do_GET(self) -> None:
                stub._record(self, None)
                if self.path.rstrip("/").endswith("/models"):
                    self.send_json(200, {"object": "list", "data": [{"id": stub.model, "object": "model",
                                                                     "created": 0, "owned_by": "stub"}]})
                else:
                    self.send_error_json(404, f"no such endpoint: {self.path}")

            def do_POST(self) -> None:
                length = int(self.headers.get("Content-Length") or 0)
                raw = self.rfile.read(length)
                try:
                    body = json.loads(raw or b"null")
                except json.JSONDecodeError:
                    body = raw.decode("utf-8", "replace")
                number = stub._record(self, body)
                if stub.api_key is not None and self.headers.get("Authorization") != f"Bearer {stub.api_key}":
                    self.send_error_json(401, "invalid API key")
                elif self.path.endswith("/chat/completions") and isinstance(body, dict):
                    self.chat(body, number)
                elif self.path.endswith("/embeddings") and isinstance(body, dict):
                    self.embeddings(body)
                else:
                    self.send_error_json(404, f"no such endpoint: {self.path}")

            def chat(self, body: dict[str, Any], number: int) -> None:
                step = stub._next_step(list(body.get("messages") or []))
                if isinstance(step, str):
                    self.send_json(200, _completion_body(stub.model, number, step))
                elif step.kind == "status":
                    headers = {} if step.retry_after is None else {"Retry-After": f"{step.retry_after:g}"}
                    self.send_error_json(step.status, step.reply or f"scripted HTTP {step.status}", headers)
                elif step.kind == "slow":
                    time.sleep(step.delay)
                    self.send_json(200, _completion_body(stub.model, number, step.reply))
                elif step.kind == "malformed_json":
                    self.send_raw(200, b'{"id": "chatcmpl-stub", "choices": [{"message": ')
                elif step.kind == "empty_choices":
                    self.send_json(200, {**_completion_body(stub.model, number, ""), "choices": []})
                elif step.kind == "empty_content":
                    self.send_json(200, _completion_body(stub.model, number, None))
                else:
                    self.send_error_json(500, f"unknown scripted failure {step.kind!r}")

            def embeddings(self, body: dict[str, Any]) -> None:
                inputs = body.get("input")
                texts: Sequence[Any] = [inputs] if isinstance(inputs, str) else (inputs or [])
                if not texts or not all(isinstance(text, str) for text in texts):
                    self.send_error_json(400, "input must be a string or a list of strings")
                    return
                dimensions = int(body.get("dimensions") or stub.embedding_dimensions)
                data = [{"object": "embedding", "index": i, "embedding": stub_embedding(text, dimensions)}
                        for i, text in enumerate(texts)]
                self.send_json(200, {"object": "list", "data": data, "model": body.get("model", stub.model),
                                     "usage": {"prompt_tokens": len(texts), "total_tokens": len(texts)}})

        return Handler
