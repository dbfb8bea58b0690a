"""Which translator a command uses: an LLM when one is configured (--llm or CLARINAV_LLM), else embedded."""

from __future__ import annotations

from clarinav.language.translate.types import Translator


def translator_for(llm_spec: str | None, fallback_when_unavailable: bool | None = None) -> Translator | None:
    """None means the default embedded translator: no spec, no $CLARINAV_LLM, or "none"/"" to switch an
    LLM in the environment off. An LLM that cannot be used is exit 3 unless `fallback_when_unavailable`."""
    from clarinav.llm import get_chat_model

    model = get_chat_model(llm_spec, fallback_when_unavailable=fallback_when_unavailable)
    if model is None:
        return None
    from clarinav.language.translate.llm import LLMTranslator

    return LLMTranslator(model)
