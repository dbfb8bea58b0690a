"""Checks on an instruction before analysis: clear answers for empty, huge, binary or non-English input."""

from __future__ import annotations

import re
import unicodedata

from clarinav.errors import InputError

MAX_CHARACTERS = 2000
ENGLISH_HINTS = frozenset(
    "a an the to go head visit room rooms and then avoid never always first after before via through by pass "
    "into in of at from back return enter stay keep please until while without but or with one any every all "
    "reach come move get make way walk drive find stop office kitchen hall corridor bedroom bathroom lab".split())


def clean_instruction(text: str) -> str:
    """The instruction with control characters replaced by spaces (offsets stay valid), surrounding space kept.

    Raises InputError for text that cannot be an instruction: empty, longer than MAX_CHARACTERS, or
    written in a non-Latin script (clarinav understands English only).
    """
    if len(text) > MAX_CHARACTERS:
        raise InputError(f"the instruction is {len(text)} characters long; the limit is {MAX_CHARACTERS}")
    cleaned = "".join(" " if unicodedata.category(ch) in ("Cc", "Cf", "Cs", "Co", "Cn") else ch for ch in text)
    if not cleaned.strip():
        raise InputError("the instruction is empty")
    letters = [ch for ch in cleaned if ch.isalpha()]
    if not letters:
        raise InputError("the instruction has no words")
    latin = sum(1 for ch in letters if "LATIN" in unicodedata.name(ch, ""))
    if latin < 0.5 * len(letters):
        raise InputError("clarinav understands instructions in English only")
    return cleaned


def looks_english(text: str) -> bool:
    """False for Latin-script text with none of the common words of English navigation instructions."""
    words = re.findall(r"[a-z]+", text.lower())
    return len(words) < 3 or any(word in ENGLISH_HINTS for word in words)
