"""What can be an instruction at all: clear answers for empty, huge, binary or non-English input.

Checked once where text enters (the dialog's instruction, the detector's `analyze`), before any word is read.
"""

from __future__ import annotations

import unicodedata

from clarinav.errors import InputError

MAX_CHARACTERS = 2000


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
