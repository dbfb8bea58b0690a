"""Tokens with character spans, and the word normalisation shared by the map index and the text.

Both sides go through `clarinav.language.text.normalise_word`, so a map label and a sentence meet in one
canonical form: lower case, no accents, American spelling, possessive stripped, plural made singular, number
words as digits. A regex tokenizer is enough here: spaCy's blank English tokenizer would give the same word
boundaries but not the flag for punctuation between two words, and its `PhraseMatcher` cannot match labels
across the punctuation a name itself holds ("Conv. Ctr."), so the chunker keeps its own scan.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, replace

from clarinav.language.text import SPLIT_NEGATIONS, normalise_word, singular

__all__ = ["Token", "normalise_word", "phrase_words", "singular", "tokenize"]

_WORD = re.compile(r"[^\W_]+(?:['’][^\W\d_]+)*(?:(?<=[sS])['’](?![^\W_]))?")
_QUOTES = re.compile(r"[\"“”]")
_BREAK = re.compile(r"[.,;:!?()\[\]{}\"“”>→⇒➔]")  # ">" ends "->" and "=>": "A -> B -> C" is a list


@dataclass(frozen=True)
class Token:
    """One word of the text: `norm` is its canonical form, `start:end` its span in the original text."""

    raw: str
    lower: str
    norm: str
    start: int
    end: int
    plural: bool = False
    possessive: bool = False
    corrected: bool = False
    boundary_before: bool = False
    quoted: bool = False  # inside quotation marks: 'go to "the Commons"' says it is a name

    @property
    def is_upper_letter(self) -> bool:
        return len(self.raw) == 1 and self.raw.isupper()


_ABBREVIATIONS = frozenset({"dr", "mr", "mrs", "ms", "prof", "st", "mt", "no", "nr", "rm", "fl", "bldg"})

def _in_initialism(text: str, letter: Token, gap: str) -> bool:
    """True when the dot after a single letter is part of an initialism, not the end of a sentence: "P.S. 118",
    "U.S. Post Office" (a dot right before the next letter, or the last dot of letters joined by dots)."""
    if len(letter.raw) != 1 or not letter.raw.isalpha():
        return False
    return gap == "." or text[max(letter.start - 1, 0) : letter.start] == "."


def tokenize(text: str) -> list[Token]:
    """Word tokens of `text` in order, each with its span and whether punctuation precedes it.

    A contraction whose apostrophe was lost ("isn t", "don t") becomes the verb and "not".
    """
    tokens: list[Token] = []
    previous_end = 0
    quoting = False
    for match in _WORD.finditer(text):
        raw = match.group()
        norm, plural, possessive = normalise_word(raw)
        if raw.lower() == "t" and tokens and tokens[-1].lower in SPLIT_NEGATIONS:
            tokens[-1] = replace(tokens[-1], norm=SPLIT_NEGATIONS[tokens[-1].lower])
            norm = "not"
        gap = text[previous_end : match.start()]
        if gap.strip() == "." and tokens and (tokens[-1].lower in _ABBREVIATIONS or _in_initialism(text, tokens[-1], gap)):
            gap = " "
        opens = False
        for mark in _QUOTES.findall(gap):
            opens = quoting = mark != "”" and (mark == "“" or not quoting)
        if opens and gap.lstrip().startswith(("\"", "“")) and not _BREAK.search(gap.strip()[1:].lstrip()):
            gap = " "  # 'go to "Sisters"': an opening quotation mark is no break before the name it opens
        tokens.append(
            Token(
                raw=raw,
                lower=raw.lower(),
                norm=norm,
                start=match.start(),
                end=match.end(),
                plural=plural,
                possessive=possessive,
                boundary_before=bool(tokens) and bool(_BREAK.search(gap)),
                quoted=quoting,
            )
        )
        previous_end = match.end()
    return tokens


def phrase_words(phrase: str) -> tuple[str, ...]:
    """The canonical words of a map label or attribute value ("Ana's office" -> ("ana", "office"))."""
    return tuple(token.norm for token in tokenize(phrase.replace("_", " ")))
