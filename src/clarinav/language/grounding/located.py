"""A name narrowed by the street or place it is on: "the Peet's on Elm", "Dunkin at Fulton", "Peet's @ Oak".

Chains repeat a name and tell their branches apart by the street, so a mention followed by "on", "at", "@",
"by", "off" or "near" and a second mention whose words are all words of some of the first one's names is one
mention: those of the first mention's candidates whose names hold the second's words (street-type words such
as "St" or "Avenue" aside). When no candidate's name holds them, the two mentions stay apart ("the bakery
near the park" names two places).
"""

from __future__ import annotations

from dataclasses import replace

from clarinav.language.grounding.index import WorldIndex
from clarinav.language.grounding.matching import Reading
from clarinav.language.grounding.phrases import Phrase
from clarinav.language.text import Token
from clarinav.language.grounding.vocabulary import DEFINITE, STREET_WORDS

Settled = tuple[Phrase, Reading]
_JOINERS = frozenset({"on", "at", "by", "off", "near", "along"})
_ON = frozenset({"on", "off", "along"})  # joiners that say which street a place is on


def _joined(tokens: list[Token], text: str, first: Phrase, second: Phrase) -> bool:
    gap = tokens[first.stop : second.first]
    if tokens[second.first].boundary_before:
        return False
    if len(gap) == 1:
        return gap[0].lower in _JOINERS and not gap[0].boundary_before
    return not gap and text[tokens[first.stop - 1].end : tokens[second.first].start].strip() == "@"


def _narrowed(index: WorldIndex, tokens: list[Token], text: str, first: Settled, second: Phrase) -> Reading | None:
    phrase, reading = first
    if reading.status not in ("resolved", "ambiguous") or not _joined(tokens, text, phrase, second):
        return None
    words = {t.norm for t in tokens[second.first : second.stop] if t.lower not in DEFINITE} - STREET_WORDS
    if not words:
        return None
    kept = tuple(
        r for r in reading.candidates if any(words <= set(label) for label in index.by_id[r].labels)
    )
    if not kept:
        return _elsewhere(index, tokens, reading, second)
    return Reading(kept, "resolved" if len(kept) == 1 else "ambiguous", reading.preference_key)


def _elsewhere(index: WorldIndex, tokens: list[Token], reading: Reading, second: Phrase) -> Reading | None:
    """ "the Walgreens on 3rd" when the only Walgreens is on Oak Ave and "3rd" is part of another place's
    name ("Rite Aid - 3rd St."): the street said contradicts the name, so the robot asks, offering both; a
    place named in full after "on" ("the café on Main Street", a street of the map) stays a place of its own."""
    if tokens[second.first - 1].lower not in _ON or second.words in index.labels:
        return None
    others = index.parts.get(tuple(t.norm for t in tokens[second.first : second.stop] if t.lower not in DEFINITE))
    if not others or set(others) & set(reading.candidates):
        return None
    return Reading(index.sort((*reading.candidates, *others)), "unknown")


def _on_street(index: WorldIndex, tokens: list[Token], text: str, first: Settled, second: Settled) -> Reading | None:
    """ "the bank on Main Street", where Main Street is a street of the map (a free region) next to the bank:
    the street says where the place is, it is no stop of its own."""
    phrase, reading = first
    street, where = second
    if (
        reading.status not in ("resolved", "ambiguous")
        or where.status != "resolved"
        or tokens[street.first - 1].lower not in _ON
        or not _joined(tokens, text, phrase, street)
        or index.by_id[where.candidates[0]].kind != "free"
    ):
        return None
    kept = tuple(r for r in reading.candidates if where.candidates[0] in index.world.neighbours(r))
    if not kept:
        return None
    return Reading(kept, "resolved" if len(kept) == 1 else "ambiguous", reading.preference_key)


def merge_located(index: WorldIndex, tokens: list[Token], text: str, settled: list[Settled]) -> list[Settled]:
    """The mentions with "<name> on <street>" read as one mention of the branch on that street."""
    out: list[Settled] = []
    k = 0
    while k < len(settled):
        if k + 1 < len(settled):
            narrowed = _narrowed(index, tokens, text, settled[k], settled[k + 1][0]) or _on_street(
                index, tokens, text, settled[k], settled[k + 1])
            if narrowed is not None:
                out.append((replace(settled[k][0], stop=settled[k + 1][0].stop), narrowed))
                k += 2
                continue
        out.append(settled[k])
        k += 1
    return out
