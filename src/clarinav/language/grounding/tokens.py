"""Tokens with character spans, and the word normalisation shared by the map index and the text.

Both sides go through `normalise_word`, so a map label and a sentence meet in one canonical form: lower case,
no accents, American spelling, possessive stripped, plural made singular, number words as digits. A regex tokenizer is
enough here (spaCy is not installed and would need a model download); the chunker only needs word
boundaries, spans and whether punctuation separates two words.
"""

from __future__ import annotations

import re
import unicodedata
from dataclasses import dataclass, replace

from clarinav.language.grounding.vocabulary import (
    BRITISH_TO_AMERICAN,
    COLOUR_FORMS,
    IRREGULAR_SINGULARS,
    NUMBER_WORDS,
    ORDINAL_ABBREVIATIONS,
)

_WORD = re.compile(r"[^\W_]+(?:['’][^\W\d_]+|(?<=[sS])['’](?![^\W_]))?")
_BREAK = re.compile(r"[.,;:!?()\[\]{}\"“”]")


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

    @property
    def is_upper_letter(self) -> bool:
        return len(self.raw) == 1 and self.raw.isupper()


def singular(word: str) -> str:
    """A plural noun's singular by the regular English rules; other words come back unchanged."""
    if word in IRREGULAR_SINGULARS:
        return IRREGULAR_SINGULARS[word]
    if len(word) <= 3 or not word.endswith("s") or word.endswith(("ss", "us", "is", "ous", "ics")):
        return word
    if word.endswith("ies") and len(word) > 4:
        return word[:-3] + "y"
    if word.endswith(("ches", "shes", "xes", "zes", "sses")):
        return word[:-2]
    return word[:-1]


def _without_accents(word: str) -> str:
    """ "café" -> "cafe", so a name typed without its accents still matches."""
    if word.isascii():
        return word
    return "".join(c for c in unicodedata.normalize("NFKD", word) if not unicodedata.combining(c))


def normalise_word(word: str) -> tuple[str, bool, bool]:
    """(canonical form, was plural, was possessive) of one word."""
    lower = _without_accents(word.lower().replace("’", "'"))
    possessive = False
    if lower.endswith("'s"):
        lower, possessive = lower[:-2], True
    elif lower.endswith("'"):
        lower, possessive = lower[:-1], True
    elif lower.endswith("n't"):
        return "not", False, False
    elif "'" in lower:
        lower = lower.split("'")[0]
    lower = BRITISH_TO_AMERICAN.get(lower, ORDINAL_ABBREVIATIONS.get(lower, COLOUR_FORMS.get(lower, lower)))
    if lower in NUMBER_WORDS:
        return NUMBER_WORDS[lower], False, possessive
    single = singular(lower)
    return single, single != lower, possessive


_ABBREVIATIONS = frozenset({"dr", "mr", "mrs", "ms", "prof", "st", "mt", "no", "nr", "rm", "fl", "bldg"})
_SPLIT_NEGATIONS = {
    "isn": "is",
    "aren": "are",
    "wasn": "was",
    "weren": "were",
    "don": "do",
    "doesn": "does",
    "didn": "did",
    "can": "can",
    "won": "will",
    "shouldn": "should",
    "mustn": "must",
}


def tokenize(text: str) -> list[Token]:
    """Word tokens of `text` in order, each with its span and whether punctuation precedes it.

    A contraction whose apostrophe was lost ("isn t", "don t") becomes the verb and "not".
    """
    tokens: list[Token] = []
    previous_end = 0
    for match in _WORD.finditer(text):
        raw = match.group()
        norm, plural, possessive = normalise_word(raw)
        if raw.lower() == "t" and tokens and tokens[-1].lower in _SPLIT_NEGATIONS:
            tokens[-1] = replace(tokens[-1], norm=_SPLIT_NEGATIONS[tokens[-1].lower])
            norm = "not"
        gap = text[previous_end : match.start()]
        if gap.strip() == "." and tokens and tokens[-1].lower in _ABBREVIATIONS:
            gap = " "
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
            )
        )
        previous_end = match.end()
    return tokens


def phrase_words(phrase: str) -> tuple[str, ...]:
    """The canonical words of a map label or attribute value ("Ana's office" -> ("ana", "office"))."""
    return tuple(token.norm for token in tokenize(phrase.replace("_", " ")))
