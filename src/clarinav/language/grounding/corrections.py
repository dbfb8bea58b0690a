"""Self-corrections: the words a speaker takes back ("the pink — sorry, the blue room", "the kitchen, I mean
the dining room", "go to the garage, actually no, go to the lounge") are blanked before grounding and lifting.

A correction marker ("sorry", "I mean", "no wait", "actually no", ", no,", "or rather", "scratch that") set off
by a comma or a dash, after words that can be a place and before the words that replace them, retracts:

- the noun phrase just before it, back to its determiner or possessive ("the pink", "Kai's"), when a noun
  phrase follows ("the pink — sorry, the blue room": the blue room is meant);
- the whole clause before it, back to the last clause boundary, when a verb follows ("go to the garage,
  actually no, go to the lounge": only the second clause is meant).

Blanking replaces the retracted characters by spaces, so every offset into the instruction stays valid: the
grounding's mentions, the lifted sentence and the analyzer all read the same corrected words. A marker with
nothing retractable before it ("sorry to bother you, go to the den") retracts nothing. Rules, not a model: the
markers are a small closed class of spoken English, and a wrong retraction would drop a place, so each rule is
narrow and explainable.
"""

from __future__ import annotations

import re

_SET_OFF = r"(?:\s*(?:,|—|–|--?|\.{1,3}|…)\s*)"
_HESITATION = r"(?:(?:um+|uh+|er+m?|oh|oops|whoops|hmm+)\s*,?\s*)*"
_MARKER = (r"(?:sorry|no\s+wait|wait\s*,?\s+no|actually\s*,?\s+no|no\s*,?\s+actually|no\s*,?\s+sorry|"
           r"i\s+mean|i\s+meant|or\s+rather|scratch\s+that|make\s+that|correction|my\s+bad|no(?=\s*[,—–-]))")
_AFTER = r"(?:\s*(?:,|—|–|--?)?\s*(?:i\s+mean|i\s+meant|i\s+meant\s+to\s+say)\b)?"
CORRECTION = re.compile(rf"{_SET_OFF}{_HESITATION}\b{_MARKER}\b{_AFTER}\s*(?:,|—|–|--?)?\s*", re.IGNORECASE)

_WORD = re.compile(r"[\w'’]+")
_DETERMINERS = frozenset({"the", "a", "an", "this", "that", "my", "your", "our", "his", "her", "their"})
# Words a retracted noun phrase does not reach back over: the verb or preposition that governs it.
_GOVERNORS = frozenset({
    "to", "into", "in", "at", "on", "by", "from", "through", "via", "past", "toward", "towards", "onto", "out",
    "of", "and", "or", "then", "after", "before", "until", "till", "unless", "visit", "avoid", "enter", "see",
    "check", "skip", "go", "head", "reach", "hit", "is", "are", "be", "clear", "for", "with", "without",
})
# Words that open a new clause after the marker: the whole clause before it is retracted.
_CLAUSE_OPENERS = frozenset({
    "go", "head", "visit", "avoid", "enter", "stay", "keep", "drop", "pop", "swing", "stop", "check", "make",
    "get", "take", "move", "travel", "walk", "drive", "come", "hit", "see", "never", "don't", "dont", "do",
    "please", "just", "steer", "reach", "run", "let's", "lets", "we", "you", "i'd", "instead",
})
_CLAUSE_BOUNDARY = re.compile(r"[.;:!?]|,\s*(?:and\s+)?then\b|\bthen\b|,\s*and\b|^", re.IGNORECASE)
_MAX_PHRASE_WORDS = 6
# Words after a marker that refer back instead of replacing ("I mean it", "sorry to ask"): no correction.
_NOT_REPLACEMENTS = frozenset({"it", "that", "this", "so", "really", "seriously", "literally", "to", "for", "about",
                               "business", "but", "though"})


def _phrase_start(text: str, end: int) -> int | None:
    """Where the noun phrase ending at `end` starts (at its determiner, else after the word that governs it),
    or None when no words end there."""
    start = None
    for count, word in enumerate(reversed(list(_WORD.finditer(text, 0, end)))):
        lower = word.group().lower()
        between = text[word.end():end if start is None else start]
        if lower in _GOVERNORS or count >= _MAX_PHRASE_WORDS or between.strip(" -"):
            break
        start = word.start()
        if lower in _DETERMINERS:
            break
    return start


def _clause_start(text: str, end: int) -> int:
    """Where the clause ending at `end` starts: after the last sentence or clause boundary before it."""
    start = 0
    for boundary in _CLAUSE_BOUNDARY.finditer(text, 0, end):
        start = boundary.end()
    return start


def retracted_spans(text: str) -> tuple[tuple[int, int], ...]:
    """The (start, end) character spans of `text` that a self-correction takes back, markers included."""
    spans: list[tuple[int, int]] = []
    for marker in CORRECTION.finditer(text):
        following = _WORD.search(text, marker.end())
        if following is None or marker.start() == 0:
            continue
        opener = following.group().lower()
        if opener in _NOT_REPLACEMENTS:
            continue
        if opener in _CLAUSE_OPENERS:
            start = _clause_start(text, marker.start())
        elif text[marker.start():following.start()].split()[0] == ".":
            continue  # "... the den. Sorry, also the study": a new sentence adds, it replaces only a clause
        else:
            start = _phrase_start(text, marker.start())
        if start is None or not _WORD.search(text, start, marker.start()):
            continue
        if spans and start < spans[-1][1]:
            start = spans[-1][0]
            spans.pop()
        spans.append((start, marker.end()))
    return tuple(spans)


def without_retractions(text: str) -> str:
    """`text` with every retracted span blanked by spaces (same length, so offsets stay valid)."""
    for start, end in retracted_spans(text):
        text = text[:start] + " " * (end - start) + text[end:]
    return text
