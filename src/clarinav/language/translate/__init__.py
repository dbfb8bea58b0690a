"""Instructions -> LTL over a map's region ids: `translate(text, world)` with the embedded translator
(grounding + lifted-English grammar + learned template model) unless another `Translator` is given."""

from __future__ import annotations

from typing import TYPE_CHECKING

from clarinav.language.translate.embedded import EmbeddedTranslator
from clarinav.language.translate.types import Translation, TranslationError, Translator

if TYPE_CHECKING:
    from clarinav.language.grounding import Grounding
    from clarinav.world import World

__all__ = ["EmbeddedTranslator", "Translation", "TranslationError", "Translator", "checked", "default_translator",
           "translate"]

_DEFAULT: list[Translator] = []
MAX_INSTRUCTION_CHARS = 2000  # a spoken instruction is far shorter; longer input is a pasted document


def default_translator() -> Translator:
    """The embedded translator, shared so its model is trained or loaded once per process."""
    if not _DEFAULT:
        _DEFAULT.append(EmbeddedTranslator())
    return _DEFAULT[0]


def translate(text: str, world: World, *, translator: Translator | None = None,
              grounding: Grounding | None = None) -> Translation:
    """Translate one settled instruction; raises `TranslationError` naming words that do not ground and
    `InputError` for an empty or overly long instruction. `grounding` (the caller's grounding of `text`)
    spares the embedded translator grounding it again."""
    from clarinav.errors import InputError, Location

    if not text.strip():
        raise InputError("the instruction is empty", Location(field="TEXT"))
    if len(text) > MAX_INSTRUCTION_CHARS:
        raise InputError(f"the instruction is too long ({len(text)} characters, at most {MAX_INSTRUCTION_CHARS})",
                         Location(field="TEXT"))
    chosen = translator or default_translator()
    if isinstance(chosen, EmbeddedTranslator):  # its own final check (validation.problem) keeps every place
        return chosen.translate(text, world, grounding=grounding)
    return checked(chosen.translate(text, world), text, world, grounding)


def checked(translation: Translation, text: str, world: World, grounding: Grounding | None = None) -> Translation:
    """Any translator's answer, refused (`TranslationError`) when it drops a place the grounding found:
    no place the instruction names is ever left out of a plan (docs/translation.md, "No place is dropped")."""
    from clarinav.language import ground
    from clarinav.language.translate.validation import dropped_places

    if grounding is None or grounding.text != text:
        grounding = ground(text, world)
    reason = dropped_places(translation.formula, grounding, world)
    if reason is not None:
        raise TranslationError(f"could not translate the instruction '{text}' ({reason})")
    return translation
