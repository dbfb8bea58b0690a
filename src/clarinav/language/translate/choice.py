"""Which translator a command uses: an LLM when one is configured (--llm or CLARINAV_LLM), else embedded."""

from __future__ import annotations

import os

from clarinav.language.translate.types import Translator


def translator_for(llm_spec: str | None) -> Translator | None:
    """None means the default embedded translator."""
    spec = llm_spec or os.environ.get("CLARINAV_LLM")
    if not spec:
        return None
    from clarinav.language.translate.llm import LLMTranslator
    from clarinav.llm import get_chat_model

    return LLMTranslator(get_chat_model(spec))
