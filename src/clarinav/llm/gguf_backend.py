"""Chat models from a local GGUF file, run in-process by llama.cpp through `xllamacpp`.

`xllamacpp` is optional and imported only when a `gguf:` model is first used. The model loads on the first
request (a few seconds), then answers through llama.cpp's own OpenAI-style chat handler, so GBNF grammars
and JSON schemas are enforced by the sampler; answers are still checked afterwards like any other backend's.
"""

from __future__ import annotations

import importlib.util
import os
import threading
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from clarinav.errors import InputError
from clarinav.llm.base import Message, message_dicts
from clarinav.llm.errors import LLMError
from clarinav.llm.validation import check_constrained_output

GGUF_MAGIC = b"GGUF"
INSTALL_HINT = "install it with: pip install 'xllamacpp>=0.2'"


def default_threads() -> int:
    return max(1, min(4, os.cpu_count() or 1))


def check_gguf_file(path: str | os.PathLike[str]) -> Path:
    """The path, if it names a readable GGUF file; InputError otherwise."""
    file = Path(path).expanduser()
    if not file.is_file():
        raise InputError(f"no GGUF model file at {file}")
    try:
        with file.open("rb") as stream:
            magic = stream.read(4)
    except OSError as error:
        raise InputError(f"cannot read GGUF model file {file}: {error.strerror or error}") from error
    if magic != GGUF_MAGIC:
        raise InputError(f"{file} is not a GGUF model file (it does not start with the GGUF magic bytes)")
    return file


def build_llamacpp_request(messages: Sequence[Message], *, grammar: str | None, json_schema: dict | None,
                           temperature: float, max_tokens: int, stop: Sequence[str] | None,
                           seed: int) -> dict[str, Any]:
    """The body llama.cpp's chat completion handler takes. A grammar, the tighter constraint, wins over a
    schema (llama.cpp refuses both at once); the schema is then still checked on the answer."""
    if max_tokens < 1:
        raise ValueError("max_tokens must be >= 1")
    if not 0.0 <= temperature <= 2.0:
        raise ValueError("temperature must be between 0 and 2")
    request: dict[str, Any] = {"messages": message_dicts(messages), "temperature": temperature,
                               "max_tokens": max_tokens, "seed": seed, "stream": False}
    if stop:
        request["stop"] = list(stop)
    if grammar is not None:
        request["grammar"] = grammar
    elif json_schema is not None:
        request["response_format"] = {"type": "json_schema", "json_schema": {"name": "answer", "schema": json_schema}}
    return request


def llamacpp_response_text(response: Any) -> str:
    """The answer in llama.cpp's response dict; LLMError for its error shapes and for empty answers."""
    if not isinstance(response, dict):
        raise LLMError(f"llama.cpp returned {type(response).__name__}, not a response object")
    error = response.get("error")
    if error is not None or "code" in response:
        details = error if isinstance(error, dict) else response
        raise LLMError(f"llama.cpp refused the request: {details.get('message') or details}")
    choices = response.get("choices") or []
    content = (choices[0].get("message") or {}).get("content") if choices else None
    if not isinstance(content, str) or not content.strip():
        raise LLMError("llama.cpp returned an empty answer")
    return content.strip()


class GGUFChatModel:
    """`ChatModel` over a local GGUF file."""

    def __init__(self, path: str | os.PathLike[str], *, n_ctx: int = 4096, n_threads: int | None = None,
                 n_gpu_layers: int = 0, seed: int = 0) -> None:
        if n_ctx < 256:
            raise InputError("n_ctx must be at least 256 tokens")
        self.path = check_gguf_file(path)
        if importlib.util.find_spec("xllamacpp") is None:
            raise InputError(f"gguf: models need the xllamacpp package; {INSTALL_HINT}")
        self.name = f"gguf:{self.path}"
        self.n_ctx = n_ctx
        self.n_threads = n_threads or default_threads()
        self.n_gpu_layers = n_gpu_layers
        self.seed = seed
        self._server: Any = None
        self._lock = threading.Lock()

    def _loaded_server(self) -> Any:
        if self._server is None:
            import xllamacpp

            params = xllamacpp.CommonParams()
            params.model.path = str(self.path)
            params.n_ctx = self.n_ctx
            params.n_parallel = 1
            params.n_gpu_layers = self.n_gpu_layers
            params.cpuparams.n_threads = self.n_threads
            params.cpuparams_batch.n_threads = self.n_threads
            params.sampling.seed = self.seed
            params.warmup = False
            params.verbosity = -1
            try:
                self._server = xllamacpp.Server(params)
            except Exception as error:
                raise InputError(f"llama.cpp cannot load {self.path}: {error}") from error
        return self._server

    def complete(self, messages: Sequence[Message], *, grammar: str | None = None,
                 json_schema: dict | None = None, temperature: float = 0.0, max_tokens: int = 512,
                 stop: Sequence[str] | None = None) -> str:
        request = build_llamacpp_request(messages, grammar=grammar, json_schema=json_schema,
                                         temperature=temperature, max_tokens=max_tokens, stop=stop,
                                         seed=self.seed)
        with self._lock:
            response = self._loaded_server().handle_chat_completions(request)
        try:
            text = llamacpp_response_text(response)
        except LLMError as error:
            raise LLMError(f"{self.name}: {error.message}") from None
        return check_constrained_output(text, grammar, json_schema)
