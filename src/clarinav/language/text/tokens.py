"""The one tokenizer: words with character spans, and the sentence they make.

`tokenize` scans the text once into `Token`s; each has its span, its canonical form for matching (`norm`, from
`normalise_word`: how grounding compares a map label and the text) and the words it says (`said`, from
`said_words`). `normalise_text` is the same tokens' said words with the sentence marks between them, the input
of the translation lexicon, the template and mission models, the pattern recogniser and the negation reader;
so "isn't", "isn t" and "isnt", "Ana's", "St. Brendan's", "H&M" or "drop-off" are cut and read one way by every
component.

A regex tokenizer is enough here: spaCy's blank English tokenizer would give the same word boundaries but not
the flag for punctuation between two words, and its `PhraseMatcher` cannot match labels across the
punctuation a name itself holds ("Conv. Ctr."), so the chunker keeps its own scan (docs/grounding.md).
"""

from __future__ import annotations

import re
from dataclasses import dataclass, replace
from collections.abc import Iterator
from functools import lru_cache

from clarinav.language.text.words import SPLIT_NEGATIONS, negated_verb, normalise_word, said_words

_WORD = re.compile(r"[^\W_]+(?:['’][^\W\d_]+)*(?:(?<=[sS])['’](?![^\W_]))?")
_QUOTES = re.compile(r"[\"“”]")
_BREAK = re.compile(r"[.,;:!?()\[\]{}\"“”>→⇒➔]")  # ">" ends "->" and "=>": "A -> B -> C" is a list
_SENTENCE_MARKS = re.compile(r"[.;!?]+|,")
_SENTENCE_BREAK = re.compile(r"[.:!?]")
# A polite frame around a request is a "please", not a condition: "I'd love it if you could go to X",
# "it would be great if you could ...", "I'd be grateful if you would ..." ask for X outright.
_POLITE_FRAME = re.compile(
    r"\b(?:i (?:d|would|will) (?:really )?(?:love|like|appreciate|prefer) it|it (?:d|would|will) be (?:really |so |very )?"
    r"(?:great|nice|lovely|awesome|good|helpful|ideal|perfect|wonderful|fantastic|cool|brilliant|amazing)"
    r"|i (?:d|would) be (?:really |so |very )?(?:grateful|glad|happy|thrilled|delighted|pleased)) if you (?:could|would|can|will|d)\b")
_ABBREVIATIONS = frozenset({"dr", "mr", "mrs", "ms", "prof", "st", "mt", "no", "nr", "rm", "fl", "bldg"})


@dataclass(frozen=True)
class Token:
    """One word of the text: `norm` is its canonical form, `said` the words it says in a sentence ("isn't" ->
    ("is", "not")), `start:end` its span in the original text."""

    raw: str
    lower: str
    norm: str
    start: int
    end: int
    plural: bool = False
    possessive: bool = False
    corrected: bool = False
    boundary_before: bool = False
    sentence_before: bool = False  # a mark that ends a sentence or opens a list (. : ! ?) precedes the word
    quoted: bool = False  # inside quotation marks: 'go to "the Commons"' says it is a name
    said: tuple[str, ...] = ()

    @property
    def is_upper_letter(self) -> bool:
        return len(self.raw) == 1 and self.raw.isupper()


def _in_initialism(text: str, letter: re.Match[str], gap: str) -> bool:
    """True when the dot after a single letter is part of an initialism, not the end of a sentence: "P.S. 118",
    "U.S. Post Office" (a dot right before the next letter, or the last dot of letters joined by dots)."""
    raw = letter.group()
    if len(raw) != 1 or not raw.isalpha():
        return False
    return gap == "." or text[max(letter.start() - 1, 0) : letter.start()] == "."


def _scan(text: str) -> Iterator[tuple[re.Match[str], str]]:
    """Each written word of `text` and the text between it and the word before; a dot that ends an
    abbreviation ("St.", "Dr.") or belongs to an initialism ("P.S.") is no gap."""
    previous: re.Match[str] | None = None
    for match in _WORD.finditer(text):
        gap = text[previous.end() if previous else 0 : match.start()]
        if gap.strip() == "." and previous is not None and (
                previous.group().lower() in _ABBREVIATIONS or _in_initialism(text, previous, gap)):
            gap = " "
        yield match, gap
        previous = match


def _split_negation(before: str, gap: str, word: str) -> tuple[str, ...] | None:
    """The words of "isn" + "t" (a contraction whose apostrophe was lost), None for other pairs."""
    return negated_verb(before) if word.lower() == "t" and before in SPLIT_NEGATIONS and not gap.strip() else None


def _marks(gap: str) -> tuple[str, ...]:
    """The sentence marks of the text between two words: a run of ".;!?" is one ".", each comma a ","."""
    return tuple("," if mark == "," else "." for mark in _SENTENCE_MARKS.findall(gap))


def tokenize(text: str) -> list[Token]:
    """Word tokens of `text` in order, each with its span and whether punctuation precedes it.

    A contraction whose apostrophe was lost ("isn t", "don t") becomes the verb and "not".
    """
    tokens: list[Token] = []
    quoting = False
    for match, gap in _scan(text):
        raw = match.group()
        norm, plural, possessive = normalise_word(raw)
        said = said_words(raw)
        split = _split_negation(tokens[-1].lower, gap, raw) if tokens else None
        if split is not None:
            tokens[-1] = replace(tokens[-1], norm=SPLIT_NEGATIONS[tokens[-1].lower], said=split[:1])
            norm, said = "not", split[1:]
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
                sentence_before=bool(tokens) and bool(_SENTENCE_BREAK.search(gap)),
                quoted=quoting,
                said=said,
            )
        )
    return tokens


@lru_cache(maxsize=8192)  # the readers of one translation each ask for the same sentence
def normalise_text(text: str) -> str:
    """The sentence as the translator reads it: the said words of `tokenize`'s words, lower case, with "."
    for a run of ".;!?" and "," for a comma between them; every other mark (quotes, brackets, hyphens, "&",
    "#") only separates words; a polite frame ("I'd love it if you could") is "please".

    "Isn't it Ana's?" -> "is not it ana s ."; "go to St. Brendan's, then the drop-off" -> "go to st brendan s ,
    then the drop off" (a dot that ends an abbreviation ends no sentence).
    """
    out: list[str] = []
    before, end = "", 0
    for match, gap in _scan(text):
        out.extend(_marks(gap))
        word = match.group()
        split = _split_negation(before, gap, word)
        if split is not None:  # "isn t": the verb already said, now its "not" ("can t": "cannot" replaces "can")
            out[-1:] = split
        else:
            out.extend(said_words(word))
        before, end = word.lower(), match.end()
    out.extend(_marks(text[end:]))
    return _POLITE_FRAME.sub("please", " ".join(out))


def phrase_words(phrase: str) -> tuple[str, ...]:
    """The canonical words of a map label or attribute value ("Ana's office" -> ("ana", "office"))."""
    return tuple(token.norm for token in tokenize(phrase.replace("_", " ")))
