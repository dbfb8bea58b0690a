"""Spoken self-corrections: "go to the stadium — no wait, the observatory", "patrol P3, wait, no, P7".

A place said and then taken back is not part of the instruction: it must be neither kept (the robot would go
somewhere nobody wants) nor asked about (the speaker already said what they meant). A retraction is a place
phrase, a correction cue ("no wait", "wait, no", "sorry", "I mean", "or rather", "actually", "scratch that",
a lone "no," between commas), with fillers ("uh", "um") around it, and right after it the place that
replaces it. No word list of corrections exists in the libraries we use, and the test is local (two
phrases and the words between them), so it is written here.
"""

from __future__ import annotations

from typing import Protocol

from clarinav.language.grounding.tokens import Token

_FILLERS = frozenset({"uh", "um", "er", "erm", "uhm", "hmm", "ah", "eh", "umm", "uhh", "oh", "oops", "like"})
_CUES = frozenset({
    ("no", "wait"), ("wait", "no"), ("no", "no"), ("sorry",), ("no", "sorry"), ("sorry", "no"), ("i", "mean"),
    ("i", "meant"), ("or", "rather"), ("rather",), ("actually",), ("no", "actually"), ("scratch", "that"),
    ("make", "that"), ("correction",), ("my", "bad"), ("not", "that"), ("no", "i", "mean"), ("wait",),
    ("or", "i", "mean"), ("no",),
})
_ARTICLES = frozenset({"the", "a", "an"})


class _Span(Protocol):
    first: int
    stop: int


def corrects(tokens: list[Token], stop: int, start: int, text: str | None = None) -> bool:
    """Whether the words between a phrase ending at `stop` and one starting at `start` take the first back
    ("— no wait,", ", sorry,", "I mean"). A lone "no" or "wait" counts between punctuation only (read from
    `text` when given: a dash is no token boundary), so "the deli no entry" is no correction."""
    between = [m for m in range(stop, start) if tokens[m].lower not in _FILLERS]
    while between and tokens[between[-1]].lower in _ARTICLES:
        between.pop()
    cue = tuple(tokens[m].lower for m in between)
    if cue not in _CUES:
        return False
    if cue in (("no",), ("wait",)):
        first = between[0]
        if text is None:
            return tokens[first].boundary_before or first + 1 < len(tokens) and tokens[first + 1].boundary_before
        return _punctuated(text, tokens, first) and _punctuated(text, tokens, first + 1)
    return True


def retracted(text: str, tokens: list[Token], phrases: list[_Span]) -> list[int]:
    """Indexes (into `phrases`, in text order) of the phrases a speaker takes back."""
    return [k for k in range(len(phrases) - 1) if corrects(tokens, phrases[k].stop, phrases[k + 1].first, text)]


def _punctuated(text: str, tokens: list[Token], m: int) -> bool:
    """Whether punctuation (a comma, a dash, dots) stands right before token m."""
    if m <= 0 or m >= len(tokens):
        return m >= len(tokens)
    return any(not c.isspace() and not c.isalnum() for c in text[tokens[m - 1].end:tokens[m].start])
