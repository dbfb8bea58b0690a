"""Choosing the model: `--llm SPEC` beats the CLARINAV_LLM environment variable, which beats no LLM at all.

A spec is `openai:MODEL` (any OpenAI-compatible server, configured by OPENAI_API_KEY / OPENAI_BASE_URL),
`gguf:PATH` (a local GGUF file run in-process), or `none` / empty for the embedded default. Tuning for the
OpenAI backend can also come from CLARINAV_LLM_TIMEOUT (seconds), CLARINAV_LLM_MAX_RETRIES,
CLARINAV_LLM_RPM (requests per minute), CLARINAV_LLM_STRUCTURED_OUTPUT (auto, native, prompt) and
CLARINAV_LLM_GRAMMAR_FIELD (request field for the grammar); keyword options passed in code win over them.
"""

from __future__ import annotations

import argparse
import inspect
import os
from collections.abc import Callable, Mapping
from typing import Any

from clarinav.errors import InputError, Location
from clarinav.llm.base import ChatModel
from clarinav.llm.errors import FALLBACK_ATTRIBUTE

LLM_ENV_VAR = "CLARINAV_LLM"
FALLBACK_ENV_VAR = "CLARINAV_LLM_FALLBACK"
DISABLED_SPECS = frozenset({"", "none", "off"})
ENV_OPTIONS: dict[str, tuple[str, Callable[[str], Any]]] = {
    "CLARINAV_LLM_TIMEOUT": ("timeout", float),
    "CLARINAV_LLM_MAX_RETRIES": ("max_retries", int),
    "CLARINAV_LLM_RPM": ("requests_per_minute", float),
    "CLARINAV_LLM_STRUCTURED_OUTPUT": ("structured_output", str),
    "CLARINAV_LLM_GRAMMAR_FIELD": ("grammar_field", str),
}
SPEC_HELP = "openai:MODEL (OpenAI-compatible server) or gguf:PATH (local model file), or none"


def _openai_model(target: str, options: dict[str, Any]) -> ChatModel:
    from clarinav.llm.openai_backend import OpenAIChatModel

    return _construct(OpenAIChatModel, target, options)


def _gguf_model(target: str, options: dict[str, Any]) -> ChatModel:
    from clarinav.llm.gguf_backend import GGUFChatModel

    return _construct(GGUFChatModel, target, options)


BACKENDS: dict[str, Callable[[str, dict[str, Any]], ChatModel]] = {"openai": _openai_model, "gguf": _gguf_model}


def _construct(backend: type, target: str, options: dict[str, Any]) -> ChatModel:
    accepted = set(inspect.signature(backend).parameters) - {"model", "path"}
    unknown = sorted(set(options) - accepted)
    if unknown:
        raise InputError(f"unknown option(s) {', '.join(unknown)} for {backend.__name__}; "
                         f"known: {', '.join(sorted(accepted))}")
    return backend(target, **options)


def env_options(environ: Mapping[str, str] | None = None) -> dict[str, Any]:
    """Backend options set through CLARINAV_LLM_* variables, each checked."""
    environ = os.environ if environ is None else environ
    options: dict[str, Any] = {}
    for variable, (option, convert) in ENV_OPTIONS.items():
        raw = environ.get(variable, "").strip()
        if raw:
            try:
                options[option] = convert(raw)
            except ValueError:
                raise InputError(f"{variable} must be a {convert.__name__}, not {raw!r}",
                                 Location(field=variable)) from None
    return options


def resolve_spec(spec: str | None, environ: Mapping[str, str] | None = None) -> tuple[str | None, str]:
    """The spec in force and where it came from ('--llm' or the environment variable)."""
    environ = os.environ if environ is None else environ
    if spec is not None:
        return spec.strip(), "--llm"
    return environ.get(LLM_ENV_VAR, "").strip() or None, LLM_ENV_VAR


def get_chat_model(spec: str | None = None, *, fallback_when_unavailable: bool | None = None,
                   **options: Any) -> ChatModel | None:
    """The chat model a spec names, or None for the embedded default (no LLM).

    `spec=None` falls back to $CLARINAV_LLM; an explicit "" or "none" means no LLM even when it is set.
    Bad specs and options raise InputError (exit 2). Backends import their libraries only here.
    `fallback_when_unavailable` (None: $CLARINAV_LLM_FALLBACK is 1/true/yes) lets callers answer with the
    embedded default when the model cannot be used; otherwise that is an LLMError (exit 3).
    """
    model = _chat_model(spec, options)
    if model is not None:
        if fallback_when_unavailable is None:
            fallback_when_unavailable = os.environ.get(FALLBACK_ENV_VAR, "").strip().lower() in {"1", "true", "yes"}
        setattr(model, FALLBACK_ATTRIBUTE, fallback_when_unavailable)
    return model


def _chat_model(spec: str | None, options: dict[str, Any]) -> ChatModel | None:
    text, source = resolve_spec(spec)
    if text is None or text.lower() in DISABLED_SPECS:
        return None
    backend, separator, target = text.partition(":")
    where = Location(field=source)
    if not separator or backend not in BACKENDS:
        raise InputError(f"unknown LLM spec {text!r}: use {SPEC_HELP}", where)
    if not target.strip():
        raise InputError(f"LLM spec {text!r} names no {'model' if backend == 'openai' else 'file'} after "
                         f"'{backend}:'", where)
    merged = {**env_options(), **options} if backend == "openai" else dict(options)
    return BACKENDS[backend](target.strip(), merged)


def add_llm_option(parser: argparse.ArgumentParser) -> None:
    """The `--llm SPEC` flag, for commands that can use a language model."""
    parser.add_argument("--llm", metavar="SPEC", default=None,
                        help=f"language model to use: {SPEC_HELP}; default: ${LLM_ENV_VAR}, else none "
                             "(embedded, offline)")
    add_llm_fallback_option(parser)


def add_llm_fallback_option(parser: argparse.ArgumentParser) -> None:
    """`--llm-fallback`: answer with the embedded default when the LLM cannot be used, instead of exit 3."""
    parser.add_argument("--llm-fallback", action="store_true", default=None,
                        help="if the LLM cannot be used (unreachable, key refused, time-outs), answer with the "
                             f"embedded default and a warning instead of failing with exit 3 (default: "
                             f"${FALLBACK_ENV_VAR})")


def chat_model_from_args(args: argparse.Namespace, **options: Any) -> ChatModel | None:
    return get_chat_model(getattr(args, "llm", None), fallback_when_unavailable=getattr(args, "llm_fallback", None),
                          **options)
