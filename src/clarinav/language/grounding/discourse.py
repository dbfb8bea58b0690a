"""What the rest of the sentence says about a mention.

A sentence can settle its own references, and grounding them one by one would ask needless questions:
- apposition: "go to my favourite room, the kitchen" is one mention, resolved to the kitchen;
- definition: "my favourite bathroom is the guest bathroom; go there" resolves the first mention;
- the speaker: "I'm Ben; take this to my office" is Ben's office; "I teach in classroom 2 ... my classroom"
  is classroom 2 (a first-person clause naming one of the candidates);
- "the third classroom, then the first one": "one" takes the head noun of the mention before it;
- "never enter any other room": the rooms the sentence does not name.
A reference settled this way is resolved but keeps its `preference_key`, so the caller can remember it.
"""

from __future__ import annotations

from dataclasses import replace

from clarinav.language.grounding.attachments import copula_at
from clarinav.language.grounding.index import WorldIndex
from clarinav.language.grounding.matching import Reading, split_head
from clarinav.language.grounding.phrases import Phrase
from clarinav.language.grounding.tokens import Token

Settled = tuple[Phrase, Reading]
_OPEN = ("preference", "ambiguous")
_INTRODUCTIONS = (("i", "am"), ("this", "is"), ("it", "is"), ("my", "name", "is"))


def speaker(index: WorldIndex, tokens: list[Token]) -> str | None:
    """The map word naming the speaker in "I'm Ben", "I am Ana", "this is Ana speaking", or None."""
    for m, token in enumerate(tokens):
        if token.lower in ("i'm", "i’m", "im") and m + 1 < len(tokens):
            name = tokens[m + 1]
        else:
            opening = next((o for o in _INTRODUCTIONS if tuple(t.lower for t in tokens[m : m + len(o)]) == o), None)
            if opening is None or m + len(opening) >= len(tokens):
                continue
            name = tokens[m + len(opening)]
        if name.norm in index.descriptors and not index.is_head(name.norm) and name.raw[:1].isalpha():
            return name.norm
    return None


def with_context(index: WorldIndex, phrase: Phrase, before: list[Settled], who: str | None) -> Phrase:
    """The phrase with what earlier words supply: the head for "one", the speaker for "my"."""
    if phrase.words and phrase.words[-1] == "one" and before:
        head, _ = split_head(index, before[-1][0].words)
        if head != ("one",):
            phrase = replace(phrase, words=(*phrase.words[:-1], head[-1]))
    if who is not None and phrase.quantifier == "self":
        phrase = replace(phrase, words=(who, *phrase.words), quantifier="definite")
    return phrase


def _settle_to(reading: Reading, region: str) -> Reading:
    return Reading((region,), "resolved", reading.preference_key)


def _first_person_before(tokens: list[Token], settled: list[Settled], k: int, pool: set[str]) -> str | None:
    """A region named earlier in a first-person clause ("I teach in classroom 2") among `pool`."""
    for phrase, reading in settled[:k]:
        if reading.status != "resolved" or reading.candidates[0] not in pool:
            continue
        m = phrase.first - 1
        while m >= 0 and not tokens[m + 1].boundary_before:
            if tokens[m].lower in ("i", "i'm", "im", "we"):
                return reading.candidates[0]
            m -= 1
    return None


def link(tokens: list[Token], settled: list[Settled]) -> list[Settled]:
    """Mentions after apposition, definitions, first-person statements and "other" are taken into account."""
    out: list[Settled] = []
    k = 0
    while k < len(settled):
        phrase, reading = settled[k]
        nxt = settled[k + 1] if k + 1 < len(settled) else None
        if (
            reading.status in _OPEN
            and nxt is not None
            and nxt[1].status == "resolved"
            and nxt[1].candidates[0] in reading.candidates
        ):
            gap = tokens[phrase.stop : nxt[0].first]
            if not gap and tokens[nxt[0].first].boundary_before:
                out.append((replace(phrase, stop=nxt[0].stop), _settle_to(reading, nxt[1].candidates[0])))
                k += 2
                continue
            copula = copula_at(gap, 0)
            if copula is not None and copula[0] == len(gap) and not copula[1]:
                reading = _settle_to(reading, nxt[1].candidates[0])
        if reading.status == "preference" and phrase.quantifier == "self":
            mine = _first_person_before(tokens, settled, k, set(reading.candidates))
            if mine is not None:
                reading = _settle_to(reading, mine)
        out.append((phrase, reading))
        k += 1
    named = {r.candidates[0] for _, r in out if r.status == "resolved"}
    return [(p, _without(r, named)) if r.excludes_others else (p, r) for p, r in out]


def _without(reading: Reading, named: set[str]) -> Reading:
    rest = tuple(r for r in reading.candidates if r not in named)
    if len(rest) > 1:
        return Reading(rest, reading.status)
    return Reading(rest, "resolved" if rest else "unknown")
