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
from clarinav.language.text import Token
from clarinav.language.grounding.vocabulary import (
    ANAPHORIC_PLACE_NOUNS,
    LIST_ORDER_WORDS,
    LIST_PLACE_NOUNS,
    STOP_WORDS,
)

Settled = tuple[Phrase, Reading]
_OPEN = ("preference", "ambiguous")
_HOW_OFTEN = frozenset({"only", "once", "twice", "thrice", "exactly", "just", "at", "no", "not", "one", "1", "2",
                       "3", "4", "5", "a", "precisely", "strictly"})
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
        named = len(index.category(head[-1:])) <= 1 and all(w in LIST_ORDER_WORDS for w in phrase.words[:-1])
        if head != ("one",) and not named:  # "Subway, then the next one": a stop of the route, not a Subway
            phrase = replace(phrase, words=(*phrase.words[:-1], head[-1]))
    if who is not None and phrase.quantifier == "self":
        phrase = replace(phrase, words=(who, *phrase.words), quantifier="definite")
    return phrase


def _restates(tokens: list[Token], phrase: Phrase, nxt: Phrase) -> bool:
    """ "the bedroom, the big one" / "..., the one that is pink": a "one" right after a mention, set off by a
    comma, says which it is."""
    return (
        nxt.first == phrase.stop
        and tokens[nxt.first].boundary_before
        and nxt.stop - nxt.first >= 2
        and (tokens[nxt.stop - 1].lower in ("one", "ones") or tokens[nxt.first + 1].lower in ("one", "ones"))
    )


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
        if nxt is not None and _restates(tokens, phrase, nxt[0]):
            said = nxt[1] if nxt[1].status != "resolved" else _settle_to(reading, nxt[1].candidates[0])
            out.append((replace(phrase, stop=nxt[0].stop), said))  # "the bedroom, the big one"
            k += 2
            continue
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


def _refers_back(index: WorldIndex, tokens: list[Token], phrase: Phrase, earlier: list[Settled]) -> bool:
    """ "visit A, B and C, each landmark only once": "each"/"every" + a generic noun the map does not use as a
    name, followed by how often, after places the sentence names, is those places, not a new mention."""
    words = phrase.words
    return (
        phrase.quantifier in ("universal", "collective")
        and phrase.stop < len(tokens)
        and tokens[phrase.stop].lower in _HOW_OFTEN
        and len(words) == 1
        and words[0] in ANAPHORIC_PLACE_NOUNS
        and not index.endings.get(words)
        and any(reading.status == "resolved" for _, reading in earlier)
    )


_ONE = frozenset({"one", "1"})  # "one" as a noun ("the next one"), which the tokeniser may read as a number
_RELATIVE_ORDER = frozenset({"earlier", "later", "other", "1"})  # "an earlier one", "any one place"


def _points_into_list(index: WorldIndex, phrase: Phrase, reading: Reading, others: list[Settled]) -> bool:
    """ "the next place", "your first destination", "the place that follows it in this list", "each landmark",
    "the previous one", "never reach a place before its turn": a generic noun (or "one") for a stop of the
    route, with only order words before it and no describing clause, in a sentence that names its places
    otherwise. It points at those places; it is no place of its own."""
    words = phrase.words
    if reading.status == "resolved" or not words or index.endings.get(words[-1:]):
        return False
    if words[-1] in LIST_PLACE_NOUNS | _ONE:
        rest = words[:-1]
    elif _ONE & set(words):  # "the one listed before it"
        rest = tuple(w for w in words if w not in _ONE)
    elif len(words) == 1 and words[0].isdigit() and phrase.quantifier in ("universal", "collective"):
        rest = ()  # "all three", "each of the three"
    else:
        return False
    if not all(w in LIST_ORDER_WORDS | _RELATIVE_ORDER for w in rest):
        return False
    if phrase.quantifier not in ("definite", "self", "universal", "collective", "bare", "indefinite", "any"):
        return False
    if phrase.clause and not _about_the_list(index, phrase.clause):
        return False
    return any(r.status == "resolved" and p is not phrase for p, r in others)


def _about_the_list(index: WorldIndex, clause: tuple[Token, ...]) -> bool:
    """A clause that speaks of the order of the route ("that follows it in this list", "you reach next"),
    not of the place ("where I read", "that is blue", "where you started")."""
    words = [t.norm for t in clause]
    if any(w in ("i", "we", "my", "our") or w.startswith(("start", "began", "begin")) for w in words):
        return False
    describing = [w for w in words if w in index.descriptors and w not in STOP_WORDS]
    return not describing


_LIST_JOINERS = frozenset({"and", "or", "nor"})
_EXCEPTIONS = (("except", "for"), ("except",), ("but", "not"), ("excluding",), ("other", "than"), ("apart", "from"),
               ("aside", "from"), ("not", "including"), ("save", "for"), ("with", "the", "exception", "of"),
               ("minus",))


def _exception_cue(tokens: list[Token], start: int, stop: int) -> bool:
    words = tuple(t.lower for t in tokens[start:stop])
    if words in (("but",), ("save",)):  # "all the bathrooms but the white one", with no comma before "but"
        return not tokens[start].boundary_before
    return any(words == cue for cue in _EXCEPTIONS)


def _left_out(reading: Reading, pool: set[str]) -> set[str] | None:
    """The places of `pool` an excepted mention leaves out: all it denotes when they are in the pool, the one
    of an ambiguous mention that is ("every room upstairs except the bathroom"), else None."""
    inside = set(reading.candidates) & pool
    if reading.status in ("resolved", "collective") and inside == set(reading.candidates) and inside:
        return inside
    if reading.status == "ambiguous" and len(inside) == 1:
        return inside
    return None


def subtract_exceptions(tokens: list[Token], settled: list[Settled]) -> list[Settled]:
    """ "all the bedrooms except the main bedroom", "every room but not the kitchen or the den", "any room but the
    kitchen" (one of the rest): a set of places
    without the places it leaves out is a mention of the rest; the places left out are no mention (the
    sentence neither sends the robot there nor forbids them), and the mention spans them ("every bedroom
    except Kai's" is one mention)."""
    out: list[Settled] = []
    k = 0
    while k < len(settled):
        phrase, reading = settled[k]
        m, pool = k + 1, set(reading.candidates)
        if reading.status in ("collective", "any") and m < len(settled) and _exception_cue(tokens, phrase.stop, settled[m][0].first):
            while m < len(settled):
                gone = _left_out(settled[m][1], pool)
                if gone is None or gone == pool:
                    break
                pool -= gone
                m += 1
                if m < len(settled) and not all(t.lower in _LIST_JOINERS for t in tokens[settled[m - 1][0].stop : settled[m][0].first]):
                    break
        if m > k + 1 and pool != set(reading.candidates):
            rest = tuple(r for r in reading.candidates if r in pool)
            phrase = replace(phrase, stop=settled[m - 1][0].stop)  # the mention spans its exceptions
            out.append((phrase, Reading(rest, "resolved" if len(rest) == 1 else reading.status, reading.preference_key)))
            k = m
            continue
        out.append((phrase, reading))
        k += 1
    return out


def drop_list_references(index: WorldIndex, settled: list[Settled]) -> list[Settled]:
    """The mentions without those that only point at stops of the route the sentence names otherwise."""
    return [item for item in settled if not _points_into_list(index, item[0], item[1], settled)]


def drop_back_references(index: WorldIndex, tokens: list[Token], settled: list[Settled]) -> list[Settled]:
    """The mentions without quantified generic nouns that only point back at places named before them."""
    return [item for k, item in enumerate(settled) if not _refers_back(index, tokens, item[0], settled[:k])]


def _without(reading: Reading, named: set[str]) -> Reading:
    rest = tuple(r for r in reading.candidates if r not in named)
    if len(rest) > 1:
        return Reading(rest, reading.status)
    return Reading(rest, "resolved" if rest else "unknown")
