"""The LLM layer: one `ChatModel` interface over OpenAI-compatible servers and local GGUF files.

clarinav works offline without any model; `get_chat_model(spec)` returns None then. Everything a model says
is untrusted input: backends check grammar- and schema-constrained answers, and callers parse answers
through `complete_validated`, which gives the model one chance to fix a bad answer and then raises
`LLMOutputError` so the caller can fall back to the embedded default; a model that cannot be used at all is
an `LLMError` (exit 3) unless the user asked for the fallback (`may_fall_back`). See docs/llm.md.
"""

from clarinav.llm.base import ChatModel, Message
from clarinav.llm.errors import LLMError, LLMOutputError, may_fall_back
from clarinav.llm.gbnf import GbnfChecker, GbnfSyntaxError, gbnf_checker, gbnf_to_lark
from clarinav.llm.grammar import ltl_answer_gbnf, ltl_answer_schema, ltl_formula_rules, ltl_gbnf
from clarinav.llm.spec import (
    LLM_ENV_VAR,
    add_llm_fallback_option,
    add_llm_option,
    chat_model_from_args,
    get_chat_model,
)
from clarinav.llm.validation import complete_validated, parse_json_answer

__all__ = [
    "LLM_ENV_VAR",
    "ChatModel",
    "GbnfChecker",
    "GbnfSyntaxError",
    "LLMError",
    "LLMOutputError",
    "Message",
    "add_llm_fallback_option",
    "add_llm_option",
    "chat_model_from_args",
    "complete_validated",
    "gbnf_checker",
    "gbnf_to_lark",
    "get_chat_model",
    "ltl_answer_gbnf",
    "ltl_answer_schema",
    "ltl_formula_rules",
    "ltl_gbnf",
    "may_fall_back",
    "parse_json_answer",
]
