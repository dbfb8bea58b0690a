"""Find the place phrases of a sentence with a deterministic chunker over canonical tokens.

No parser is needed (spaCy is not installed and would need a model download, and a statistical parser
would still not know this map's names): at each word the chunker tries, in order,
1. an optional quantifier or determiner ("the", "a", "both", "one of the", "my", "all the"...),
2. modifiers sharing one head ("the red and blue rooms"),
3. the longest exact map label ("meeting room A", "office of Ana", "front door"), or else a run of words
   ending in a place noun ("the big meeting room", "the illuminated space"), with a trailing number or
   capital letter ("room 101"), then what may follow the head (see `attachments`): "of Ben", "on floor 2",
   "on the left", a relative clause, "next to <place>", or "of/in <place>" as an alternative reading,
4. otherwise a bare colour or possessor used as a place ("go through blue to reach green", "Ana's"),
   a headless "where I usually read" after a motion verb, or "there" with no place before it.
Unknown words are admitted only after a determiner, so sentences without places yield no phrases.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, replace

from clarinav.language.grounding.attachments import (
    attribute_end,
    clause_end,
    clause_starts,
    count_words,
    described_end,
    favourite_attribute_end,
    possessor_end,
    relative_copula,
    side_end,
)
from clarinav.language.grounding.colours import colour_name
from clarinav.language.grounding.index import WorldIndex, is_designator
from clarinav.language.grounding.kinds import kind_noun_end, listed
from clarinav.language.grounding.short_names import name_set_end
from clarinav.language.grounding.unlisted import unlisted_name_end, unlisted_place_end, unplaced_spans
from clarinav.language.text import Token
from clarinav.language.grounding.vocabulary import (
    COLOURS,
    DEFINITE,
    GENERIC_PLACE_NOUNS,
    HANDLING_VERBS,
    HONORIFICS,
    INDEFINITE,
    LOOSE_HEADS,
    MOTION_CUES,
    NON_PLACE_NOUNS,
    ORDINALS,
    OWNERSHIP_VERBS,
    PARTITIVE,
    PLACE_NOUNS,
    SELF_POSSESSIVE,
    SHAPE_NOUNS,
    SIZE_WORD,
    START_HEADS,
    START_WORDS,
    STOP_WORDS,
    SUBJECT_PRONOUNS,
    SYNONYMS,
    UNIVERSAL,
)

MAX_UNKNOWN_WORDS = 3
_CHOICE_KINDS = frozenset({"any", "universal", "indefinite"})
_QUANTIFIERS = UNIVERSAL | INDEFINITE | {"no", "some", "any"}
_UNKNOWN_PERSON = "other"  # "my colleague's office": someone the map does not name, so one of several
_NEAR_WORDS = frozenset(
    {
        "next",
        "to",
        "near",
        "nearest",
        "closest",
        "close",
        "beside",
        "adjacent",
        "right",
        "just",
        "neighbouring",
        "neighboring",
    }
)
_NEAR_HEADS = frozenset(
    {"next", "near", "nearest", "closest", "close", "beside", "adjacent", "neighbouring", "neighboring"}
)
_CONTAINERS = frozenset({"in", "inside", "within", "of", "on"})
_COORDINATING = frozenset({"either", "neither", "both"})
BARE_PLACE_CUES = frozenset(
    {
        "to",
        "into",
        "through",
        "thru",
        "via",
        "past",
        "from",
        "toward",
        "towards",
        "reach",
        "visit",
        "enter",
        "avoid",
        "avoiding",
        "in",
        "at",
        "leave",
        "pass",
        "than",
        "inside",
        "reaching",
        "entering",
        "visiting",
        "leaving",
    }
)
BARE_COLOUR_CUES = BARE_PLACE_CUES | {
    "except",
    "excluding",
    "and",
    "or",
    "then",
    "either",
    "neither",
    "nor",
    "by",
    "up",
    "the",
    "go",
    "move",
    "head",
    "walk",
    "drive",
    "travel",
    "proceed",
    "navigate",
    "return",
    "come",
}


@dataclass(frozen=True)
class Phrase:
    """A chunk that may refer to places: token range [first, stop) and its parts."""

    first: int
    stop: int
    quantifier: str
    words: tuple[str, ...]
    plural: bool
    clause: tuple[Token, ...] = ()
    headless: bool = False
    modifier_only: bool = False
    alternatives: tuple[tuple[str, ...], ...] = ()
    conjunction: str = ""
    anchor: Phrase | None = None
    part_of: Phrase | None = None
    favourite_attribute: str | None = None
    possessor: bool = False
    stranger: bool = False  # whose place it is names no one the map knows ("the nurse's office")
    unlisted: bool = False
    said: tuple[str, ...] = ()  # the words of a short form read as a full name ("the hotel" -> "Grand Hotel")
    head_stop: int | None = None  # where the noun phrase ends, before what follows it ("of Ben", "that is red")
    named: frozenset[str] = frozenset()  # the places whose names hold every word said, in another order ("the rail siding")

    def __post_init__(self) -> None:
        if self.head_stop is None:  # the whole phrase is its noun phrase; a later extension ("..., the big one") is not
            object.__setattr__(self, "head_stop", self.stop)


def _another_clause(tokens: list[Token], end: int) -> bool:
    """ "... and that belongs to Ana", "... and which is upstairs": a second describing clause of one place."""
    return (end + 1 < len(tokens) and tokens[end].lower == "and" and not tokens[end].boundary_before
            and tokens[end + 1].lower in ("that", "which", "who") and clause_starts(tokens, end + 1) and (
                relative_copula(tokens, end + 1) is not None
                or any(t.lower.startswith(OWNERSHIP_VERBS) for t in tokens[end + 1 : end + 5])))


def _prefix(tokens: list[Token], i: int) -> tuple[str, int]:
    """(quantifier kind, index after it): 'definite', 'indefinite', 'universal', 'self', 'any', 'collective'
    (partitives "one of the", "all of the") or 'bare'."""
    n = len(tokens)
    word = tokens[i].lower
    said = [t.lower for t in tokens[i : i + 4]]
    if word in ("every", "each") and (said[1:3] == ["one", "of"] or said[1:4] == ["single", "one", "of"]):
        j = i + said.index("of") + 1  # "every one of the bathrooms", "each single one of Leo's rooms"
        return "collective", j + (j < n and tokens[j].lower in DEFINITE | SELF_POSSESSIVE)
    if word in PARTITIVE and i + 1 < n and tokens[i + 1].lower == "of":
        j = i + 2
        if j < n and tokens[j].lower in DEFINITE | SELF_POSSESSIVE:
            return PARTITIVE[word], j + 1
        return PARTITIVE[word], j
    if word in UNIVERSAL or word in INDEFINITE:
        kind = "universal" if word in UNIVERSAL else "indefinite"
        j = i + 1
        if j < n and tokens[j].lower in DEFINITE | SELF_POSSESSIVE:
            j += 1
        return kind, j
    if word in SELF_POSSESSIVE:
        return "self", i + 1
    if word in DEFINITE:
        return "definite", i + 1
    return "bare", i


def _label_end(index: WorldIndex, tokens: list[Token], j: int) -> int:
    """End of the longest exact map label starting at token j (j itself when none)."""
    for length in range(min(index.longest_label, len(tokens) - j), 0, -1):
        span = tokens[j : j + length]
        words = tuple(t.norm for t in span)
        if words not in index.labels or words in index.acronyms and not span[0].raw.isupper():
            continue
        allowed = index.label_breaks.get(words, frozenset())
        if all(k in allowed for k, t in enumerate(span) if k and t.boundary_before):
            return j + length
    return j


_ONE_IDIOMS = frozenset({"after", "by", "at", "more", "last", "time", "visit", "apiece", "each", "per", "another"})


def _anaphoric_one(index: WorldIndex, tokens: list[Token], m: int) -> bool:
    """ "one" standing for a place ("the big one", "the one that is pink", "the one in pink"), not a number
    after a noun ("landmark one")."""
    if tokens[m].lower not in ("one", "ones") or m == 0:
        return False
    if m + 1 < len(tokens) and not tokens[m + 1].boundary_before and tokens[m + 1].lower in _ONE_IDIOMS:
        return False  # "X, Y one after another", "one by one", "one at a time": how, not which
    before = tokens[m - 1]
    if before.lower in ("the", "that"):
        return _described_after(index, tokens, m + 1)
    return before.lower not in STOP_WORDS and not index.is_head(before.norm)


def _described_after(index: WorldIndex, tokens: list[Token], k: int) -> bool:
    """True when what follows `k` says which place is meant: a clause, a colour frame, a storey or attribute."""
    return (
        (clause_starts(tokens, k) and relative_copula(tokens, k) is not None)
        or described_end(tokens, k)[0] > k
        or attribute_end(index, tokens, k)[0] > k
    )


def _content_end(index: WorldIndex, tokens: list[Token], j: int, determined: bool) -> int:
    """End of the longest run of words from j that ends in a place noun (j when none)."""
    head_end, unknown = j, 0
    for m in range(j, len(tokens)):
        token = tokens[m]
        if m > j and token.boundary_before:
            break
        if token.lower in STOP_WORDS:
            break
        known = (token.norm in index.vocabulary or token.possessive or colour_name(token.norm) is not None
                 or _titles(index, tokens, m))
        if _anaphoric_one(index, tokens, m) and (m > j or tokens[m - 1].lower in ("the", "that")):
            head_end = m + 1
            break
        if not known:
            unknown += 1
            if not determined or unknown > MAX_UNKNOWN_WORDS or not token.raw.isalpha():
                break
        coloured_shape = token.norm in SHAPE_NOUNS and m > j and tokens[m - 1].norm in COLOURS
        start = token.norm in START_HEADS and (
            token.norm in START_WORDS or (m > j and tokens[m - 1].norm in START_WORDS)
        )
        if (index.is_head(token.norm) and not token.possessive) or coloured_shape or start:
            head_end = m + 1
    return head_end


_CODE = re.compile(r"[A-Z]{1,3}-?\d+[A-Za-z]?|\d+[A-Z]")  # "B3", "L1-08", "12B": a code, like a number


def _designator_end(tokens: list[Token], end: int) -> int:
    """After a head noun, a number, a code or a capital letter completes a name: "room 101", "lab B3",
    "room C"."""
    if end < len(tokens) and not tokens[end].boundary_before:
        token = tokens[end]
        if token.lower == "one" and end + 1 < len(tokens) and tokens[end + 1].lower in _ONE_IDIOMS:
            return end  # "meeting room A one after another" is no room "A 1"
        if token.norm.isdigit() or _CODE.fullmatch(token.raw) or (
                token.is_upper_letter and token.raw != "I" and _ends_phrase(tokens, end + 1)):
            return end + 1
    return end


_COMMAND_VERBS = frozenset({"start", "begin", "finish", "end", "stop", "rest", "wait", "stay", "return", "head",
                            "exit", "leave", "park", "charge", "patrol", "circle", "loop", "repeat"})


def _commanded(tokens: list[Token], i: int) -> bool:
    """A verb of the route said first in its clause and followed by more of it ("Start by visiting ...",
    "and then wait at ..."), which a map name or alias ("start area", "Waiting Room") does not make a place."""
    opens = i == 0 or tokens[i].boundary_before or tokens[i - 1].lower in ("and", "then")
    return (opens and tokens[i].lower in _COMMAND_VERBS and i + 1 < len(tokens) and not tokens[i + 1].boundary_before
            and tokens[i + 1].lower in STOP_WORDS)


# Fixed pairs whose last word a map may hold in a name ("Union Square Fountain", "Forth Bridge", "Now Deli")
_BINOMIALS = frozenset({("fair", "and", "square"), ("back", "and", "forth"), ("to", "and", "fro"),
                        ("up", "and", "down"), ("here", "and", "there"), ("now", "and", "then"),
                        ("over", "and", "over"), ("safe", "and", "sound"), ("by", "and", "large"),
                        ("more", "or", "less"), ("sooner", "or", "later"), ("give", "or", "take"),
                        ("once", "and", "for"), ("far", "and", "wide"), ("high", "and", "low"),
                        ("round", "and", "round"), ("again", "and", "again"), ("on", "and", "off")})


def _binomial(tokens: list[Token], i: int, phrase: Phrase) -> bool:
    """ "fair and square", "back and forth": the last word of a fixed pair is no place."""
    return i >= 2 and phrase.first == i and (tokens[i - 2].lower, tokens[i - 1].lower, tokens[i].lower) in _BINOMIALS


_RESTART_BEFORE = frozenset({"again", "over", "afresh", "anew"})
_RESTART_AFTER = frozenset({"again", "over", "every", "each"})
_LIST_NOUNS = frozenset({"list", "route", "loop", "sequence", "round", "cycle", "circuit", "order", "tour"})


def _restarted(tokens: list[Token], i: int, phrase: Phrase) -> bool:
    """ "then again from the start", "cycling back to the beginning every time", "the top of the list": the
    start of the list or the round, not the region the robot started in ("go back to the start" still is)."""
    if phrase.words not in (("start",), ("beginning",), ("top",)) or i == 0:
        return False
    before = [t.lower for t in tokens[max(0, i - 2):i]]
    after = [t.lower for t in tokens[phrase.stop:phrase.stop + 3] if not t.boundary_before or t is tokens[phrase.stop]]
    following = tokens[phrase.stop] if phrase.stop < len(tokens) else None
    return ((before[-1:] == ["from"] and bool(set(before[:-1]) & _RESTART_BEFORE))
            or (following is not None and not following.boundary_before and (
                following.lower in _RESTART_AFTER or (after[:1] == ["of"] and bool(set(after[1:]) & _LIST_NOUNS)))))


_EVENT_OPENERS = frozenset({"after", "before", "until", "till", "once", "when", "whenever", "while", "if", "unless"})


def _event_subject(index: WorldIndex, tokens: list[Token], i: int, j: int, end: int) -> bool:
    """ "after the cleaners finish", "before the porters arrive": a determined phrase of no word of the map,
    right after a word that opens an event clause and followed by its verb (a lower-case word neither the map
    nor the grammar knows), is who acts, not a place."""
    return (
        0 < i < j < end < len(tokens)
        and tokens[i - 1].lower in _EVENT_OPENERS
        and not tokens[end].boundary_before
        and tokens[end].raw.isalpha() and tokens[end].raw.islower()
        and tokens[end].lower not in _NO_VERBS
        and tokens[end].norm not in index.descriptors and tokens[end].norm not in PLACE_NOUNS
        and not any(t.norm in index.descriptors for t in tokens[j:end])
    )


# Words that never start the verb of a clause: "before the lab and the office" is no "the lab" acting.
_NO_VERBS = frozenset({"and", "or", "nor", "then", "of", "in", "on", "at", "to", "for", "with", "from", "by", "near",
                       "next", "the", "a", "an", "that", "which", "who", "where", "first", "again", "too", "also",
                       "please", "now", "as", "but", "so", "if", "than", "into", "onto", "through", "via", "past",
                       "without", "twice", "once", "more", "last"})


def _ends_phrase(tokens: list[Token], k: int) -> bool:
    """True when no noun phrase continues at k (so a capital "A" before it is a name, not an article)."""
    return k >= len(tokens) or tokens[k].boundary_before or tokens[k].lower in STOP_WORDS


def _recorded(index: WorldIndex, token: Token) -> bool:
    """True when the map records what `token` says of a place (a word of its attributes, a colour, a storey)."""
    return token.norm in index.descriptors or colour_name(token.norm) is not None or index.level(token.lower) is not None


def _titles(index: WorldIndex, tokens: list[Token], k: int) -> bool:
    """True when token k is a title before a name the map knows ("Mr" in "Mr Okafor's classroom")."""
    return (
        tokens[k].lower in HONORIFICS
        and tokens[k].norm not in index.descriptors
        and k + 1 < len(tokens)
        and not tokens[k + 1].boundary_before
        and tokens[k + 1].raw[:1].isupper()
        and tokens[k + 1].norm in index.descriptors
    )


def _compared(index: WorldIndex, tokens: list[Token], i: int, memo: dict[int, Phrase | None]) -> Phrase | None:
    """ "the larger of the two navy meeting rooms", "the smaller of the restrooms": one place of that set, the
    size word said of it."""
    if not (i + 3 < len(tokens) and tokens[i].lower in DEFINITE and tokens[i + 1].norm in SIZE_WORD
            and tokens[i + 2].lower == "of" and not any(t.boundary_before for t in tokens[i + 1 : i + 4])):
        return None
    inner = _parse_at(index, tokens, i + 3, memo)
    if inner is None or inner.alternatives or inner.anchor is not None or inner.unlisted or not inner.plural:
        return None
    return replace(inner, first=i, quantifier="definite", plural=False, words=(tokens[i + 1].norm, *inner.words))


def _parse_at(index: WorldIndex, tokens: list[Token], i: int, memo: dict[int, Phrase | None]) -> Phrase | None:
    """The phrase starting at token i, parsed once: nested phrases ("the room in the room in ...") are
    looked at again from several places."""
    if i not in memo:
        phrase = _parse_uncached(index, tokens, i, memo)
        if phrase is not None and (_event_subject(index, tokens, i, _prefix(tokens, i)[1], phrase.stop)
                                   or _restarted(tokens, i, phrase) or _binomial(tokens, i, phrase)):
            phrase = None
        memo[i] = phrase
    return memo[i]


def _parse_uncached(index: WorldIndex, tokens: list[Token], i: int, memo: dict[int, Phrase | None]) -> Phrase | None:
    compared = _compared(index, tokens, i, memo)
    if compared is not None:
        return compared
    if tokens[i].lower in _COORDINATING and i + 1 < len(tokens) and tokens[i + 1].lower in DEFINITE | SELF_POSSESSIVE:
        return None
    kind, j = _prefix(tokens, i)
    if j >= len(tokens) or tokens[j].boundary_before and j > i:
        return None
    if kind == "bare" and tokens[i].norm in ORDINALS and i > 0 and not tokens[i].boundary_before and index.is_head(
            tokens[i - 1].norm):
        return None  # "check Li's office first and Ana's office": "first" says when, not which office
    if kind == "bare" and _commanded(tokens, i):
        return None  # "Start by visiting the blue room": the verb of the command, not the start area
    determined = kind != "bare"
    coordinated = _coordination(index, tokens, i, j, kind)
    if coordinated is not None:
        return coordinated
    label_end = _label_end(index, tokens, j)
    end = max(label_end, _content_end(index, tokens, j, determined))
    if end == j:
        return (
            _modifier_phrase(index, tokens, i, j, kind)
            or _name_part(index, tokens, i, j, kind)
            or _kind_noun(tokens, i, j, kind)
            or _headless(index, tokens, i)
            or _unlisted(index, tokens, i, j, kind)
        )
    if end < len(tokens) and not tokens[end].boundary_before:
        named = _name_part(index, tokens, i, j, kind)
        if named is not None and named.stop > end:  # "St. Anne's" is the hospital, not a street ("st")
            return named
    if end > label_end:
        named = _name_part(index, tokens, i, j, kind)
        if named is not None and named.stop == end and tuple(named.words) in index.labels:
            return named  # "pier 39 real quick": Pier 39 Ferry Terminal, not a pier numbered 39
    as_set = _name_set(index, tokens, i, j, kind, end, label_end)
    if as_set is not None:
        return as_set
    is_label = end == label_end
    end = _designator_end(tokens, end)
    is_label = is_label and end == label_end
    strangers = {
        k for k, t in enumerate(tokens[j:end], start=j)
        if t.possessive and t.raw.islower() and t.norm not in index.descriptors
        and tuple(u.norm for u in tokens[k : end]) not in SYNONYMS  # "the baby's room": a nursery
        and not index.kin(t.norm)  # "the dentist's office": a kind of place, not a person
    }
    words = [
        _UNKNOWN_PERSON if k in strangers else t.norm
        for k, t in enumerate(tokens[j:end], start=j) if not _titles(index, tokens, k)
    ]
    if _anaphoric_one(index, tokens, end - 1):
        words[-1] = "one"
    if tuple(words) == index.world_words and not index.parts.get(tuple(words)):
        return None
    if tuple(words) in index.acronyms and not tokens[j].raw.isupper():
        return None  # "the caps" is no "College Ave & Pine St"; "CAPS" is
    if len(words) == 1 and words[0] in NON_PLACE_NOUNS and not is_label and (
            kind in _CHOICE_KINDS or (i > 0 and tokens[i - 1].lower in _QUANTIFIERS)):
        return None  # "at any point", "every time", "a moment": "point" as in "Harbor Point" is no place here
    if (
        len(words) == 1 and j > 0 and tokens[j - 1].lower in ("a", "an") and not tokens[j].possessive
        and words[0] not in PLACE_NOUNS and words[0] not in index.type_heads
    ):
        return None  # "grab a coffee at Blue Bottle": a thing, though "Starbucks Coffee #4471" ends with it
    cued = i > 0 and tokens[i - 1].lower in BARE_PLACE_CUES
    guessed = any(t.corrected for t in tokens[j:end]) or not (
        any(w in index.descriptors for w in words) or tuple(words) in index.acronyms)
    if kind == "bare" and guessed and not cued:
        return None
    if (
        len(words) == 1
        and words[0] in GENERIC_PLACE_NOUNS
        and end + 1 < len(tokens)
        and tokens[end].lower in _CONTAINERS
        and not tokens[end].boundary_before
        and attribute_end(index, tokens, end)[0] == end  # "every room in the east wing" is one set of places
        and described_end(tokens, end)[0] == end  # "the room in burgundy" is the burgundy room
        and _contains_a_place(index, tokens, end + 1, memo)
    ):
        return None
    count = 0 if is_label else count_words(tokens, j, end)
    if count:
        words = words[count:]
    # "the Commons", "Sisters": a plural word that a name holds as it is is that name, not several places
    plural = tokens[end - 1].plural and not (kind in ("definite", "bare") and tokens[end - 1].lower in index.plural_names)
    head_stop = end
    end, owner = possessor_end(index, tokens, end)
    located: tuple[str, ...] = ()
    described: tuple[str, ...] = ()
    while True:  # "the restroom in the east wing on the second floor", "the meeting room in navy blue upstairs"
        at = end
        joined = (described or located) and at + 1 < len(tokens) and tokens[at].lower == "and" and not tokens[
            at].boundary_before  # "the kitchen on the first floor and painted brown": one description
        for start in ((at, at + 1) if joined else (at,)):
            more, also = attribute_end(index, tokens, start)
            colour: tuple[str, ...] = ()
            if not also:
                more, colour = described_end(tokens, start)
            if also or colour:
                break
        if not also and not colour:
            break
        described = (*described, *colour)
        end, located = more, (*located, *also)
    if (described or located) and (_another_clause(tokens, end) or (
            end + 1 < len(tokens) and tokens[end].lower == "and" and not tokens[end].boundary_before
            and clause_starts(tokens, end + 1) and relative_copula(tokens, end + 1) is not None)):
        end += 1  # "the room painted brown and that is big", "... green and that belongs to Tom": one description
    end, side = side_end(tokens, end)
    end, favourite = favourite_attribute_end(tokens, end)
    owner = (*described, *owner, *located, *side)
    clause: tuple[Token, ...] = ()
    describing = end < len(tokens) and clause_starts(tokens, end) and (
        relative_copula(tokens, end) is not None
        or any(t.lower.startswith(OWNERSHIP_VERBS) for t in tokens[end : end + 4])  # "that belongs to Ana"
    )
    chosen = tokens[i].lower == "whichever" and end + 1 < len(tokens) and tokens[end].lower in ("is", "are") and not tokens[
        end].boundary_before and _recorded(index, tokens[end + 1])  # "whichever restroom is upstairs", not "is free"
    describing = describing or chosen
    one_region = is_label and not owner and not describing and len(index.labels[tuple(words)]) == 1
    anchor = None if one_region else _anchor(index, tokens, end, memo)
    if anchor is not None:
        end = anchor.stop
    elif not one_region and (clause_starts(tokens, end) or chosen):
        stop = clause_end(index, tokens, end)
        clause, end = tuple(tokens[end:stop]), stop
        while _another_clause(tokens, end):  # "the kitchen that is big and that belongs to Ana": both describe it
            stop = clause_end(index, tokens, end + 1)
            clause, end = (*clause, *tokens[end:stop]), stop
        joined = end < len(tokens) and tokens[end].lower == "and" and not tokens[end].boundary_before
        more, colour = described_end(tokens, end + joined)  # "the den that is small (and) painted cream"
        if colour:
            owner, end = (*owner, *colour), more
    if not favourite and anchor is None and not clause:
        part_of = _part_of(index, tokens, end, memo)
    else:
        part_of = None
    return Phrase(
        first=i,
        stop=end,
        head_stop=head_stop,
        quantifier=kind,
        words=(*owner, *words),
        plural=plural or count > 0,
        clause=clause,
        anchor=anchor,
        part_of=part_of,
        favourite_attribute=favourite,
        possessor=any(t.possessive for t in tokens[j:end]),
        stranger=bool(strangers),
    )


def _contains_a_place(index: WorldIndex, tokens: list[Token], k: int, memo: dict[int, Phrase | None]) -> bool:
    """ "the room in the garden": a known place follows, so it is the mention (an unlisted one is not)."""
    inner = _parse_at(index, tokens, k, memo)
    return inner is not None and not inner.unlisted


def _part_of(index: WorldIndex, tokens: list[Token], end: int, memo: dict[int, Phrase | None]) -> Phrase | None:
    """ "the nurse station of ward A", "room 3 in ward B": a place named as part of another name."""
    if end + 1 >= len(tokens) or tokens[end].lower not in ("of", "in", "on", "at") or tokens[end].boundary_before:
        return None
    inner = _parse_at(index, tokens, end + 1, memo)
    return inner if inner is not None and not inner.modifier_only else None


def _anchor(index: WorldIndex, tokens: list[Token], end: int, memo: dict[int, Phrase | None]) -> Phrase | None:
    """The place after "next to", "near", "beside"...: "the bathroom near the kids' bedroom"."""
    k = end
    while k < len(tokens) and not tokens[k].boundary_before and tokens[k].lower in _NEAR_WORDS:
        k += 1
    if k == end or k >= len(tokens) or tokens[k].boundary_before or tokens[k - 1].lower in ("right", "close"):
        return None
    if not any(tokens[m].lower in _NEAR_HEADS for m in range(end, k)):
        return None
    return _parse_at(index, tokens, k, memo)


def _is_modifier(index: WorldIndex, token: Token) -> bool:
    if token.lower in STOP_WORDS:
        return False
    word = token.norm
    return (
        word in COLOURS
        or colour_name(word) is not None
        or word in SIZE_WORD
        or word in ORDINALS
        or (word in index.descriptors and not index.is_head(word) and not is_designator(word))
    )


def _coordination(index: WorldIndex, tokens: list[Token], i: int, j: int, kind: str) -> Phrase | None:
    """ "the red and blue rooms", "the first or third floor": modifiers sharing one head."""
    extra: list[str] = []
    conjunction = ""
    m = j
    while (
        m + 2 < len(tokens)
        and _is_modifier(index, tokens[m])
        and tokens[m + 1].lower in ("and", "or")
        and not tokens[m + 1].boundary_before
        and not tokens[m + 2].boundary_before
    ):
        extra.append(tokens[m].norm)
        conjunction = conjunction or tokens[m + 1].lower
        m += 2
    if not extra or not _is_modifier(index, tokens[m]):
        return None
    end = _content_end(index, tokens, m, determined=True)
    if end <= m + 1:
        return None
    words = tuple(t.norm for t in tokens[m:end])
    return Phrase(
        first=i,
        stop=end,
        quantifier=kind,
        words=words,
        plural=tokens[end - 1].plural,
        alternatives=tuple((word, *words[1:]) for word in extra),
        conjunction=conjunction,
    )


def _name_part(index: WorldIndex, tokens: list[Token], i: int, j: int, kind: str, cued: bool = False) -> Phrase | None:
    """ "go to O'Toole's" for "O'Toole's Tavern", "Quay Rd" for "Quay Rd @ Mill Ln": the longest run of words
    from j that is part of the names of one region only and holds a word no other region's names hold, right
    after a word that puts a place next ("to", "visit", "avoid", "then"...). It reads as that full name. A run that is a proper-name part of a few regions' names ("peets"
    for "Peet's Coffee @ Elm St" and "Peet's Coffee @ Oak Ave") is a mention of those regions: ambiguous, so
    the robot asks, unless what follows it ("on Elm") tells them apart (`located`). `cued`: the phrase is known
    to stand in a place position though no cue word is right before it (`unlisted.unplaced_spans`)."""
    if not cued and (i == 0 or tokens[i - 1].lower not in _NAME_CUES or tokens[i].boundary_before):
        return None
    as_set = name_set_end(index, tokens, j) if kind in ("definite", "bare") else None
    for length in range(min(index.longest_label, len(tokens) - j), 0, -1):
        span = tokens[j : j + length]
        if any(t.boundary_before for t in span[1:]) or any(t.corrected for t in span) or (
                length > 1 and span[-1].lower in STOP_WORDS):  # "the Holiday Inn Express and ...": not "and"
            continue
        if as_set is not None and as_set[0] > j + length:
            break
        words = tuple(t.norm for t in span)
        owners = index.parts.get(words, frozenset())
        said_as_name = i > 0 and tokens[i - 1].lower in _PLACE_VERBS and i == j  # "go to sisters", "avoid target"
        unique = len(owners) == 1 and any(
            index.distinctive(word, common=token.raw[:1].isupper() or token.quoted or said_as_name)
            for word, token in zip(words, span))
        shared = len(owners) > 1 and index.name_word(words[0])
        if not (unique or shared):
            continue
        after = j + length
        if after < len(tokens) and tokens[after].norm in LOOSE_HEADS and not tokens[after].boundary_before and not (
                _goes_on(tokens, after + 1)):
            after += 1  # "the engineering building" for "Harriet Lowell Hall of Engineering"
        if _goes_on(tokens, after, index, _proper(span)):
            return None  # "the parking lot": the phrase goes on, so it names something else
        if shared:
            return Phrase(first=i, stop=after, quantifier=kind, words=words, plural=False)
        (region,) = owners
        label = next((label for label in index.by_id[region].labels if _contains(label, words)), None)
        if label is None:  # part of a type ("master bedroom"), not of a name
            continue
        return Phrase(first=i, stop=after, quantifier=kind, words=label, plural=False, said=words)
    if as_set is not None:  # "Main and 3rd", "the Lake Ave Walgreens": the name's words in another order
        return _set_phrase(index, tokens, i, j, kind, *as_set)
    return None


def _set_phrase(index: WorldIndex, tokens: list[Token], i: int, j: int, kind: str, stop: int,
                regions: frozenset[str]) -> Phrase | None:
    """The phrase of a run of name words read as a set (`short_names.name_set_end`): one place's full name, or
    the few places whose names all hold the words, to ask about."""
    if _goes_on(tokens, stop, index, _proper(tokens[j:stop])):
        return None
    if len(regions) > 1:
        said = tuple(t.norm for t in tokens[j:stop])
        several = tokens[stop - 1].plural and tokens[stop - 1].lower not in index.plural_names
        return Phrase(first=i, stop=stop, quantifier=kind, words=said, plural=several, said=said, named=regions)
    label = _unique_label(index, next(iter(regions)))
    if label is None:
        return None
    return Phrase(first=i, stop=stop, quantifier=kind, words=label, plural=False)


def _name_set(index: WorldIndex, tokens: list[Token], i: int, j: int, kind: str, end: int,
              label_end: int) -> Phrase | None:
    """ "Oak & Elm" for "Elm St & Oak Blvd", "the airport Holiday Inn": a run of one region's name words in
    another order (`short_names`) that reaches at least as far as the phrase read word by word, and farther
    than an exact name; said as one definite place, after a cue when it has no determiner."""
    if kind not in ("definite", "bare") or (kind == "bare" and (i == 0 or tokens[i - 1].lower not in _NAME_CUES)):
        return None
    found = name_set_end(index, tokens, j)
    if found is None or found[0] < end or found[0] <= label_end:
        return None
    return _set_phrase(index, tokens, i, j, kind, *found)


def _unique_label(index: WorldIndex, region: str) -> tuple[str, ...] | None:
    """A label of `region` that names no other region."""
    return next((label for label in index.by_id[region].labels if index.labels.get(label) == (region,)), None)


_GRAMMAR_WORDS = STOP_WORDS | frozenset(ORDINALS) | {"last", "next", "twice", "thrice", "once", "forever", "again",
                                                     "repeatedly", "indefinitely", "continuously", "endlessly",
                                                     "nonstop", "later", "afterwards", "sorry", "more",
                                                     "less", "fewer", "now", "asap", "please", "pls", "plz",
                                                     "today", "tonight", "tomorrow", "soon", "thanks", "thx",
                                                     "ok", "okay"}  # "financial aid asap" ends the name
_ADVERB_PAIRS = frozenset({("real", "quick"), ("real", "quickly"), ("right", "away"), ("right", "now"),
                           ("straight", "away"), ("right", "after"), ("right", "before"), ("as", "soon")})


def _goes_on(tokens: list[Token], k: int, index: WorldIndex | None = None, named: bool = False) -> bool:
    """True when the noun phrase goes on at k ("the parking lot"), not when a grammar or order word follows
    ("O'Toole's first", "Main and 3rd then"). After a run that is `named` as proper names are (a capital or a
    number: "pier 39 real quick"), only a word of the map or a capitalised word goes on."""
    if k >= len(tokens) or tokens[k].boundary_before or tokens[k].lower in _GRAMMAR_WORDS:
        return False
    if k + 1 < len(tokens) and (tokens[k].lower, tokens[k + 1].lower) in _ADVERB_PAIRS:
        return False  # "the newsroom real quick", "the newsroom right away": how, not which
    if len(tokens[k].lower) > 4 and tokens[k].lower.endswith("ly"):
        return False  # "go to alvarez exactly twice": an adverb ends the name
    if named and index is not None:
        return tokens[k].norm in index.vocabulary or tokens[k].raw[:1].isupper()
    return True


def _proper(span: list[Token]) -> bool:
    """A run written as a proper name: a capitalised word or a number in it."""
    return any(t.raw[:1].isupper() or t.raw.isdigit() for t in span)


def _contains(label: tuple[str, ...], words: tuple[str, ...]) -> bool:
    return any(label[k : k + len(words)] == words for k in range(len(label) - len(words) + 1))


def _modifier_phrase(index: WorldIndex, tokens: list[Token], i: int, j: int, kind: str) -> Phrase | None:
    """A colour or possessor standing for its region: "through blue", "the red or the yellow room", "Ana's"."""
    token = tokens[j]
    if token.norm not in index.descriptors or not (token.norm in COLOURS or token.possessive):
        return None
    if kind == "bare" and i > 0 and tokens[i - 1].lower not in BARE_COLOUR_CUES:
        return None
    if j + 1 < len(tokens) and not tokens[j + 1].boundary_before and tokens[j + 1].lower not in STOP_WORDS:
        return None
    return Phrase(first=i, stop=j + 1, quantifier=kind, words=(token.norm,), plural=False, modifier_only=True)


_NAME_CUES = BARE_PLACE_CUES | {"and", "or", "then", "nor", "either", "neither", "go", "head", "walk", "drive", "except",
                                 "excluding", "by", "skip", "see", "hit", "up"}  # "drop by P.S. 41", "hit up Ben's"
# Words right after which a common word that is one place's name is that name ("go to sisters"): motion,
# visit and avoidance.
_PLACE_VERBS = frozenset({"to", "into", "visit", "visiting", "avoid", "avoiding", "enter", "entering", "reach",
                          "reaching", "skip", "by"})
SEQUENCE_CUES = frozenset({"then", "next", "finally", "lastly", "afterwards", "first"})


def _headless(index: WorldIndex, tokens: list[Token], i: int) -> Phrase | None:
    """ "go where I usually read": a relative clause standing for a place, after a motion word or a word
    that starts the next step of a route ("go to the lab and then where I usually read")."""
    if tokens[i].lower != "where" or i == 0 or tokens[i - 1].lower not in MOTION_CUES | SEQUENCE_CUES:
        return None
    if i + 1 >= len(tokens) or tokens[i + 1].lower not in SUBJECT_PRONOUNS:
        return None
    stop = clause_end(index, tokens, i)
    return Phrase(
        first=i,
        stop=stop,
        quantifier="definite",
        words=("room",),
        plural=False,
        clause=tuple(tokens[i:stop]),
        headless=True,
        head_stop=i,
    )


def _kind_noun(tokens: list[Token], i: int, j: int, kind: str) -> Phrase | None:
    """ "hit up the church real quick", "go to security", "Oncology.": what people call a kind of place
    (`kinds.kind_noun_end`) after a determiner; without one, right after a word that puts a place next, or as
    the whole sentence."""
    if kind == "bare":
        cued = (i > 0 and tokens[i - 1].lower in BARE_PLACE_CUES and not tokens[i].boundary_before) or listed(tokens, i)
        whole = i == 0 and (len(tokens) <= 4 and all(not t.boundary_before for t in tokens[1:]))
        if not (cued or whole):
            return None
    if i > 0 and not tokens[i].boundary_before and tokens[i - 1].norm in HANDLING_VERBS:
        return None  # "put the groceries in the kitchen", "deliver the test tubes": what is carried, no place
    end = kind_noun_end(tokens, j, determined=kind != "bare")
    if end == j:
        return None
    if kind in _CHOICE_KINDS and tokens[j].norm in NON_PLACE_NOUNS and kind_noun_end(tokens, j + 1, True) == end:
        return None  # "any order works", "every time works": "works" is a verb here, no factory
    words = tuple(t.norm for t in tokens[j:end])
    quantifier = "definite" if kind == "bare" else kind
    return Phrase(first=i, stop=end, quantifier=quantifier, words=words, plural=tokens[end - 1].plural)


def _unlisted(index: WorldIndex, tokens: list[Token], i: int, j: int, kind: str) -> Phrase | None:
    """ "go to the parking lot": a determined phrase after a motion word that no list or map word names."""
    end = unlisted_place_end(index, tokens, i, j) if kind != "bare" else unlisted_name_end(index, tokens, i)
    if end == j:
        return None
    words = tuple(t.norm for t in tokens[j:end])
    return Phrase(first=i, stop=end, quantifier=kind, words=words, plural=tokens[end - 1].plural, unlisted=True)


def _deictic(tokens: list[Token], i: int) -> Phrase | None:
    """ "go there" with no place named before it: some room the robot cannot tell."""
    if tokens[i].lower != "there" or i == 0 or tokens[i - 1].lower not in MOTION_CUES | {"it"}:
        return None
    return Phrase(first=i, stop=i + 1, quantifier="definite", words=("room",), plural=False, head_stop=i)


def head_span(tokens: list[Token], phrase: Phrase) -> tuple[int, int]:
    """The tokens [first, stop) of the phrase's head noun phrase: "meeting room" in "the meeting room on floor 2",
    "room" in "the room where I forgot my keys", nothing for "there" or "where I usually read"."""
    first = _prefix(tokens, phrase.first)[1]
    stop = phrase.stop if phrase.head_stop is None else min(phrase.head_stop, phrase.stop)
    return first, max(first, stop)


def find_phrases(index: WorldIndex, tokens: list[Token]) -> list[Phrase]:
    """Place phrases in text order; a phrase's `part_of` alternative may overlap the phrases after it."""
    phrases: list[Phrase] = []
    memo: dict[int, Phrase | None] = {}
    i = 0
    while i < len(tokens):
        phrase = _parse_at(index, tokens, i, memo) or (None if phrases else _deictic(tokens, i))
        if phrase is None:
            i += 1
        else:
            phrases.append(phrase)
            i = phrase.stop
    for first, j, stop in unplaced_spans(index, tokens, [(p.first, p.stop) for p in phrases]):
        respelt = _respelt(index, tokens, first, j, stop)
        if respelt is not None:
            phrases.append(respelt)
            continue
        kind = "definite" if j > first else "bare"
        named = _name_part(index, tokens, first, j, kind, cued=True)
        words = tuple(t.norm for t in tokens[j:stop])
        phrases.append(named if named is not None and named.stop <= stop else Phrase(
            first=first, stop=stop, quantifier=kind, words=words, plural=tokens[stop - 1].plural,
            unlisted=not any(index.looks_misspelt(word) for word in words)))  # "the green rpom": asked about
    return sorted(phrases, key=lambda phrase: phrase.first)


def _respelt(index: WorldIndex, tokens: list[Token], first: int, j: int, stop: int) -> Phrase | None:
    """ "stay in the living rpom", "enter the green rom": a phrase in a place position that reads as a place of
    the map once its misspelt words are put right (each to the one map word an edit away) is that place; the
    canonical pass leaves such short words alone where nothing says a place stands there."""
    fixed = list(tokens)
    for t in range(j, stop):
        if index.looks_misspelt(tokens[t].norm):
            word = index.respelt(tokens[t].norm)
            if word is None:
                return None
            fixed[t] = replace(tokens[t], norm=word, corrected=True)
    if fixed == tokens:
        return None
    phrase = _parse_at(index, fixed, first, {})
    return phrase if phrase is not None and phrase.stop == stop and not phrase.unlisted else None
