"""Places no word list knows: "go to the parking lot", "avoid the loading ramp", "stop by the kiosk".

The place nouns of the vocabulary and of the map cannot cover every place a person may name. A determined noun
phrase is still a place when its position says so: the object of a preposition of motion ("to", "into",
"through", "in"...), of a verb whose object is a place ("visit", "reach", "enter", "avoid"), or of "stop by" /
"stay out of" / "keep away from". Such a phrase, made of words neither the map nor the grammar knows, is an
unknown place, so the robot asks instead of ignoring it. Phrases that are clearly not places are left alone:
times ("in the morning"), directions ("to the left"), order words ("in the same order"), numbers, pronouns,
the building itself ("in the house"), doors and things ("through the door", "any other objects"), a
thing that the sentence also handles ("go to the chair and push the chair into the blue room"),
and words one edit from a known word ("the green rpom" is a misspelt room, not a new place).
"""

from __future__ import annotations

from clarinav.language.grounding.attachments import CLAUSE_ENDS
from clarinav.language.grounding.index import WorldIndex
from clarinav.language.text import Token
from clarinav.language.grounding.vocabulary import (
    CLOSED_CLASS,
    COLOURS,
    COMMON_WORDS,
    DEFINITE,
    FAVOURITE_WORDS,
    HABIT_WORDS,
    HANDLING_VERBS,
    INDEFINITE,
    NON_PLACE_NOUNS,
    ORDINALS,
    RELATIVE_WORDS,
    SELF_POSSESSIVE,
    SIZE_WORD,
    STOP_WORDS,
    SUBJECT_PRONOUNS,
    UNIVERSAL,
    VAGUE_MODIFIERS,
    WHOLE_MAP_NOUNS,
)

MAX_WORDS = 3
MAX_NAME_WORDS = 5
_LIST_GOES_ON = frozenset({"then", "and", "or"})
_CALENDAR = frozenset({"monday", "tuesday", "wednesday", "thursday", "friday", "saturday", "sunday", "january",
                       "february", "march", "april", "may", "june", "july", "august", "september", "october",
                       "november", "december", "christmas", "easter"})
_ABSTRACT_HEADS = frozenset({"order", "sequence", "way", "manner", "fashion", "point", "arrangement", "rotation",
                             "succession", "extent", "degree", "pattern", "loop", "cycle"})
_EVENT_OBJECT_PREPOSITIONS = frozenset({"with", "to", "for", "toward", "towards", "into", "onto"})
_PLACE_OBJECT_CUES = frozenset(
    {
        "to",
        "into",
        "through",
        "thru",
        "via",
        "toward",
        "towards",
        "in",
        "inside",
        "visit",
        "visits",
        "visiting",
        "reach",
        "reaches",
        "reaching",
        "enter",
        "enters",
        "entering",
        "avoid",
        "avoids",
        "avoiding",
        "explore",
        "approach",
        "cross",
    }
)
# Two-word cues: "stop by the kiosk", "stay out of the yard", "keep away from the ramp".
_PAIRED_CUES = {
    "by": frozenset({"stop", "drop", "swing", "come", "pop"}),
    "of": frozenset({"out"}),
    "from": frozenset({"away"}),
}
# "talk to the guard", "listen to the radio": "to" that does not mark a destination.
_NOT_DESTINATION_BEFORE_TO = frozenset(
    {"talk", "speak", "say", "listen", "belong", "belongs", "according", "due", "reply", "answer", "thanks"}
)
# "put the cup in the dishwasher": after these verbs "in"/"into" names a container, not where to go.
_CONTAINER_VERBS = frozenset({"put", "place", "drop", "throw", "store", "stow", "hide", "pack", "load", "insert"})
_CONTAINER_CUES = frozenset({"in", "inside", "into"})
_MODIFIERS_ONLY = VAGUE_MODIFIERS | COLOURS | frozenset(ORDINALS) | frozenset(SIZE_WORD)
_NOT_HEADS = _MODIFIERS_ONLY | WHOLE_MAP_NOUNS
_PREFERENCE_WORDS = FAVOURITE_WORDS | HABIT_WORDS
_PHRASE_BREAKS = DEFINITE | INDEFINITE | UNIVERSAL | SELF_POSSESSIVE | RELATIVE_WORDS | SUBJECT_PRONOUNS | CLAUSE_ENDS
_OBJECT_REACH = 4
_GRAMMAR = CLOSED_CLASS - COMMON_WORDS


def _cued(tokens: list[Token], i: int) -> bool:
    """True when the phrase starting at token i is the object of a motion/visit/avoid word."""
    if i == 0 or tokens[i].boundary_before:
        return False
    cue = tokens[i - 1].lower
    before = tokens[i - 2].lower if i >= 2 and not tokens[i - 1].boundary_before else ""
    if cue in _PAIRED_CUES:
        return before in _PAIRED_CUES[cue]
    if cue == "to" and before in _NOT_DESTINATION_BEFORE_TO:
        return False
    if cue in _CONTAINER_CUES and _after_container_verb(tokens, i - 1):
        return False
    return cue in _PLACE_OBJECT_CUES


def _after_container_verb(tokens: list[Token], m: int) -> bool:
    """True when a verb such as "put" starts the clause that token m belongs to."""
    while m > 0 and not tokens[m].boundary_before and tokens[m - 1].lower not in CLAUSE_ENDS:
        m -= 1
        if tokens[m].norm in _CONTAINER_VERBS:
            return True
    return False


def _phrase_word(token: Token) -> bool:
    """A word that can be part of a place's name: not a grammar word, number, time, direction or adverb."""
    word = token.norm
    return (
        token.raw.isalpha()
        and token.lower not in STOP_WORDS
        and token.lower not in _PHRASE_BREAKS
        and word not in NON_PLACE_NOUNS
        and not (len(word) > 4 and word.endswith("ly"))
    )


def _handled(tokens: list[Token], head: str) -> bool:
    """True when `head` is the direct object of a handling verb somewhere in the sentence ("go to the chair,
    then push the chair"): a thing, not a place."""
    for m, token in enumerate(tokens):
        if token.norm not in HANDLING_VERBS:
            continue
        for k in range(m + 1, min(m + 1 + _OBJECT_REACH, len(tokens))):
            if tokens[k].boundary_before or (tokens[k].lower in STOP_WORDS and tokens[k].lower not in DEFINITE):
                break
            if tokens[k].norm == head:
                return True
    return False


def unlisted_place_end(index: WorldIndex, tokens: list[Token], i: int, j: int) -> int:
    """End of an unknown place phrase whose determiner is at i and whose words start at j (j when none)."""
    if j == i or not _cued(tokens, i):
        return j
    end = j
    while end < len(tokens) and not (end > j and tokens[end].boundary_before) and _phrase_word(tokens[end]):
        end += 1
    words = [t.norm for t in tokens[j:end]]
    if not words or len(words) > MAX_WORDS or words[-1] in _NOT_HEADS or tuple(words) == index.world_words:
        return j
    unknown = [w for w in words if w not in index.vocabulary and w not in _GRAMMAR]
    if not unknown or _PREFERENCE_WORDS & set(words) or any(index.looks_misspelt(w) for w in unknown):
        return j
    if any(_handled(tokens, word) for word in words) or _not_a_place_after(tokens, end):
        return j
    return end


def unlisted_name_end(index: WorldIndex, tokens: list[Token], i: int) -> int:
    """End of a proper name the map does not have, said without a determiner: "go to Quincy Market", "then
    Harrow Lane Cafe", "visit Pier 39": capitalised words (and numbers after the first), cued like an unknown
    place or right after "then", "and" or "or" (a list goes on). It is asked about, never dropped; i when none."""
    if i == 0 or tokens[i].boundary_before or not _capitalised(tokens[i]):
        return i
    if not (_cued(tokens, i) or tokens[i - 1].lower in _LIST_GOES_ON):
        return i
    end = i
    while end < len(tokens) and end - i < MAX_NAME_WORDS and not (end > i and tokens[end].boundary_before):
        if not (_capitalised(tokens[end]) or (end > i and tokens[end].raw.isdigit())):
            break
        end += 1
    words = [t.norm for t in tokens[i:end]]
    unknown = [w for w in words if w not in index.vocabulary and w not in _GRAMMAR and not w.isdigit()]
    if not unknown or any(index.looks_misspelt(w) for w in unknown) or set(words) & _CALENDAR:
        return i
    return end


def _capitalised(token: Token) -> bool:
    return token.raw[:1].isupper() and token.lower not in STOP_WORDS and token.lower not in _PHRASE_BREAKS


def _not_a_place_after(tokens: list[Token], end: int) -> bool:
    """ "in that exact sequence", "any interaction with the lab", "a detour to the lab", "a beeline for it": the
    words stop before a noun that is no place, or name an action whose object is the place that follows."""
    if end >= len(tokens) or tokens[end].boundary_before:
        return False
    return tokens[end].norm in _ABSTRACT_HEADS or tokens[end].lower in _EVENT_OBJECT_PREPOSITIONS
