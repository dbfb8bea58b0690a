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

A last pass (`unplaced_spans`) makes sure no place a sentence names is dropped: a noun phrase in a place
position that no phrase covers is handed back to the chunker, which reads it as a map name when it is part of
one ("patrol the deli" for "Greenleaf Deli & Bakery"), else as an unknown place. Place positions: the object
of a motion, visit, patrol or avoidance word or preposition ("patrol", "until", "stay in", "finish at"), a
member of a list whose neighbour is a place ("visit security, the deli and track 9"), the subject of a
prohibition or of a reached trigger ("the kiosk should never be visited", "once the kiosk is reached"), and
the next step after a sequence word ("First, the lounge. After that, the pier."). Not places there: the
subject of an event clause after "until" / "before" ("until the meeting is over", "before the bell rings"),
the storey itself ("tour the floor"), a mistyped verb ("and wit"); a phrase that reads as a map place once its
short typos are put right ("the living rpom") is that place (`phrases._respelt`).
"""

from __future__ import annotations

from collections.abc import Iterator

from rapidfuzz.distance import OSA

from clarinav.language.grounding.attachments import CLAUSE_ENDS
from clarinav.language.grounding.index import WorldIndex
from clarinav.language.grounding.kinds import kind_phrase, said_words
from clarinav.language.text import Token
from clarinav.language.grounding.vocabulary import (
    CLOSED_CLASS,
    COLOURS,
    COMMON_WORDS,
    DEFINITE,
    FAVOURITE_WORDS,
    GENERIC_PLACE_NOUNS,
    HABIT_WORDS,
    HANDLING_VERBS,
    INDEFINITE,
    MOTION_CUES,
    NON_PLACE_NOUNS,
    ORDINALS,
    PLACE_NOUNS,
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
# What a command says about itself, never a region: "in the order given", "before the list gets done".
_NOTIONS = _ABSTRACT_HEADS | frozenset({"list", "visit", "route", "ordering", "count", "plan", "schedule", "rule",
                                        "instruction", "process", "sequence"})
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
_PREPOSITIONS = frozenset({"per", "for", "within", "throughout", "upon", "amid", "despite"})  # "one visit per place"
_PHRASE_BREAKS = _PREPOSITIONS | DEFINITE | INDEFINITE | UNIVERSAL | SELF_POSSESSIVE | RELATIVE_WORDS | SUBJECT_PRONOUNS | CLAUSE_ENDS
_OBJECT_REACH = 4
_STOREY = frozenset({"floor", "level", "storey"})  # "tour the floor": the storey the robot is on, the whole map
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
    if len(words) == 1 and words[0] in _STOREY or _notion_first(index, tokens[j:end]):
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


_FILLERS = frozenset({"uh", "um", "er", "erm", "uhm", "hmm", "ah", "eh", "umm", "uhh"})
_LIST_WORDS = frozenset({"and", "or", "then", "nor", "plus", "also"})
_SEQUENCE_WORDS = frozenset({"then", "next", "finally", "lastly", "afterwards", "first", "later", "last"})
_POSITION_CUES = _PLACE_OBJECT_CUES | frozenset({
    "patrol", "patrols", "patrolling", "guard", "guarding", "monitor", "monitoring", "inspect", "tour",
    "circle", "frequent", "survey", "revisit", "until", "till", "leave", "leaving", "exit", "exiting", "past",
    "reached", "entered", "visited", "avoided", "onto", "round", "around",
})
# "finish at X", "wait at X": "at" after these names a place; elsewhere it is "at least", "at any point"...
_AT_VERBS = frozenset({"arrive", "arriving", "stop", "stopping", "wait", "waiting", "stay", "staying", "remain",
                       "be", "start", "begin", "end", "finish", "finishing", "ending", "park", "pause", "halt",
                       "look", "call", "up"})
_BY_VERBS = frozenset({"stop", "drop", "swing", "come", "pop", "pass", "go", "passing", "going"})
_AUXILIARIES = frozenset({"should", "must", "shall", "will", "can", "may", "is", "are", "has", "have", "been",
                          "be", "never", "not", "no", "ever", "at", "all", "to", "get", "gets", "cannot", "ought",
                          "t", "nt", "dont", "shouldnt", "mustnt", "isnt", "arent"})
_PLACE_PREDICATES = frozenset({"visited", "entered", "avoided", "reached", "observed", "seen", "approached",
                               "crossed", "off", "forbidden", "prohibited", "banned", "closed", "restricted",
                               "patrolled", "skipped", "touched", "detected"})
_NOT_NAMES = frozenset({"patrol", "patrolling", "forever", "indefinitely", "repeatedly", "continuously", "twice",
                        "thrice", "once", "times", "time", "again", "please", "pls", "plz", "thanks", "ok",
                        "okay", "first", "last", "next", "second", "third", "each", "every", "rest", "other",
                        "same", "whole", "entire", "nonstop", "ever", "anyway", "instead", "sometime", "someday",
                        # what a speaker says around a correction: "the deli, sorry, the bookshop"
                        "sorry", "wait", "actually", "rather", "mean", "meant", "oops", "yes", "yeah", "correction",
                        "scratch",
                        # how many times: "the newsagent more than four times"
                        "more", "less", "fewer", "most", "least", "than", "max", "min",
                        # no place of their own: "and none is fine too", "one visit apiece", "cheers"
                        "none", "nothing", "anything", "everything", "somewhere", "anywhere", "everywhere",
                        "nowhere", "elsewhere", "apiece", "cheers", "thx", "ta", "quick", "quickly", "asap",
                        "now", "today", "tonight", "tomorrow", "soon",
                        "clock", "corner", "bend"})  # "around the clock", "round the corner"
# Lower-case words that a list goes on with as verbs, not places: "then the pier, and repeat indefinitely".
_VERBS = frozenset({"repeat", "continue", "loop", "circle", "cycle", "finish", "begin", "start", "resume", "hit",
                    "swing", "pop", "hurry", "hover", "remain", "linger", "wander", "roam", "explore", "exit",
                    "patrol", "guard", "monitor", "inspect", "tour", "revisit", "end", "rest", "head", "reach",
                    "enter", "avoid", "visit", "leave", "return", "come", "go", "wait", "stay"})
# Lower-case words after a motion word that are activities, not places: "go to sleep", "get to work".
_ACTIVITIES = frozenset({"work", "sleep", "rest", "charge", "lunch", "dinner", "breakfast", "it", "sit"})
_CLAUSE_OPENERS = frozenset({"once", "when", "whenever", "after", "before", "until", "till", "if", "unless", "as",
                             "and", "but", "then", "soon", "because", "while", "time", "moment"})
_ITEM_FOLLOWERS = _LIST_WORDS | _NOT_NAMES | _CLAUSE_OPENERS | frozenset({
    "in", "at", "on", "by", "for", "from", "to", "with", "without", "within", "during", "so", "no", "i", "all",
    "both", "each", "too", "should", "must", "are", "is", "has", "have", "will", "can", "may", "need", "needs"})
# Who does the task, never where: "as long as the robot has not reached the lab".
_AGENTS = frozenset({"robot", "bot", "drone", "rover", "vehicle", "machine", "unit", "agent", "system", "user"})
# "Do not enter A before B": a place after these words when it ends there ("before the shift ends" is no place).
_ENDED_CUES = frozenset({"before", "after", "between"})
# "until the meeting is over", "until the call ends": after these a phrase that does not end the clause is the
# subject of an event clause, no place ("until the kiosk is reached" is read as a subject, see the module doc).
_UNTIL = frozenset({"until", "till"})


def _skip_back(tokens: list[Token], k: int) -> int:
    """The token before k, past fillers and a determiner left dangling before one ("the, uh, the stadium");
    -1 at the start."""
    m = k - 1
    while m >= 0 and (tokens[m].lower in _FILLERS or (tokens[m].lower in DEFINITE and m + 1 < len(tokens)
                                                      and tokens[m + 1].lower in _FILLERS)):
        m -= 1
    return m


def _broken(tokens: list[Token], m: int, k: int) -> bool:
    """Whether punctuation separates token m from token k."""
    return any(tokens[t].boundary_before for t in range(m + 1, k + 1))


def _verb_cued(index: WorldIndex, tokens: list[Token], k: int, stop: int) -> bool:
    """The phrase [k, stop) is the object of a place word: "patrol X", "until X", "finish at X", "stop by X",
    "before X," (ending there)."""
    m = _skip_back(tokens, k)
    if m < 0 or (_broken(tokens, m, k) and m == k - 1):
        return False
    cue = tokens[m].lower
    before = tokens[m - 1].lower if m >= 1 else ""
    if cue in _ENDED_CUES | _UNTIL:
        return _clause_ends(tokens, stop) and not _subject_and_verb(index, tokens, k, stop)
    if cue == "at":
        return before in _AT_VERBS
    if cue == "by":
        return before in _BY_VERBS
    if cue in _PAIRED_CUES:
        return before in _PAIRED_CUES[cue]
    if cue == "to" and before in _NOT_DESTINATION_BEFORE_TO:
        return False
    if cue in _CONTAINER_CUES and _after_container_verb(tokens, m):
        return False
    return cue in _POSITION_CUES


def _subject_and_verb(index: WorldIndex, tokens: list[Token], k: int, stop: int) -> bool:
    """ "before the bell rings", "before the cleaners arrive": the phrase's last word is a verb in the present
    tense after its subject (an -s form after a word without one, or a plain form after a plural; no place noun:
    "before the loading docks" is a place), so the phrase is a clause, not a name."""
    words = [t for t in tokens[k:stop] if t.lower not in DEFINITE]
    if len(words) < 2 or not words[-1].raw.islower() or words[-1].norm in said_words() or words[-1].norm in PLACE_NOUNS or (
            words[-1].norm in index.descriptors):  # "before the rail sidings": a word of the map's names
        return False
    if words[-2].plural and not words[-1].plural:
        return words[-2].raw.islower()  # "before the cleaners arrive": a plural subject and its verb
    return words[-1].plural and not words[-2].plural


def _sequence_cued(tokens: list[Token], k: int) -> bool:
    """ "First, the lounge. After that, the pier. Then security.": the next step of a route."""
    m = _skip_back(tokens, k)
    if m < 0:
        return False
    if tokens[m].lower == "that" and m >= 1 and tokens[m - 1].lower == "after":
        m -= 1
    elif tokens[m].lower not in _SEQUENCE_WORDS:
        return False
    return m == 0 or tokens[m].boundary_before or tokens[m - 1].lower in _LIST_WORDS


def _predicate_follows(tokens: list[Token], stop: int) -> bool:
    """ "X should never be visited", "X is off limits", "once X is reached": a place said as a subject."""
    while stop < len(tokens) and tokens[stop].boundary_before and tokens[stop].raw[:1].isupper() and (
            _name_token(tokens[stop])):
        stop += 1  # "Smith & Sons (East) is reached"
    for m in range(stop, min(stop + 6, len(tokens))):
        if m > stop and tokens[m].boundary_before:
            return False
        if tokens[m].lower in _PLACE_PREDICATES:
            said = {t.lower for t in tokens[stop:m]}
            active = {"has", "have"} & said and not {"be", "been", "is", "are", "get", "gets"} & said
            return m > stop and not active  # "the robot has reached the lab"; not "X has to be visited"
        if tokens[m].lower not in _AUXILIARIES and not tokens[m].lower.endswith("n't"):
            return False
    return False


def _list_link(tokens: list[Token], stop: int, start: int) -> bool:
    """Whether the words between a phrase ending at `stop` and one starting at `start` join two members of
    a list: "and", "or", "then" (with fillers), or a comma alone when the second member ends there too
    ("starbucks, the food court, P3."); the end of a sentence or a colon joins no members ("Checklist: A, B",
    "A and B. Repeat forever")."""
    between = tokens[stop:start]
    if any(t.lower not in _LIST_WORDS | _FILLERS | DEFINITE for t in between):
        return False
    if any(t.lower in _LIST_WORDS for t in between):
        return True
    return _broken(tokens, stop - 1, start) and not any(t.sentence_before for t in tokens[stop:start + 1])


def _item_ends(tokens: list[Token], stop: int) -> bool:
    """A list member ends at `stop`: the sentence, punctuation, a list word, an adverb of the routine
    ("forever") or a word that starts another clause follows; not a verb ("the robot should...")."""
    if stop >= len(tokens) or tokens[stop].boundary_before or tokens[stop].lower in _ITEM_FOLLOWERS:
        return True
    return len(tokens[stop].lower) > 4 and tokens[stop].lower.endswith("ly")  # "security fairly"


def _name_token(token: Token) -> bool:
    word = token.lower
    return (
        token.raw.isalnum()
        and word not in STOP_WORDS
        and word not in _PHRASE_BREAKS
        and not (word in _FILLERS and token.raw.islower())  # "uh", not "the ER"
        and word not in _NOT_NAMES
        and word not in _CALENDAR
        and not (len(word) > 4 and word.endswith("ly"))
    )


def _proper_word(token: Token) -> bool:
    return token.raw[:1].isupper() or any(c.isdigit() for c in token.raw)


def _extent(index: WorldIndex, tokens: list[Token], k: int, taken: set[int]) -> tuple[int, int] | None:
    """(start of the words, end) of the noun phrase at k, or None when none can be a place there."""
    j = k + 1 if tokens[k].lower == "the" else k
    proper = j == k and _proper_word(tokens[k])  # "Ridley", "P9": no determiner, so a name goes on in capitals
    end = j
    while (end < len(tokens) and end not in taken and end - j < MAX_NAME_WORDS
           and (end == j or not tokens[end].boundary_before) and _name_token(tokens[end])
           and (not proper or _proper_word(tokens[end]))):
        end += 1
    if end == j or j in taken or (j > k and tokens[j].boundary_before):
        return None
    while end > j + 1 and tokens[end - 1].norm in _NOT_HEADS and not tokens[end - 1].raw[:1].isupper():
        end -= 1  # "reach the arcade right after ...": the name ends before a modifier
    span = tokens[j:end]
    words = [t.norm for t in span]
    if words[-1] in NON_PLACE_NOUNS | _NOT_HEADS | _ABSTRACT_HEADS or words[0].isdigit():
        return None
    if _notion_first(index, span):
        return None
    if tuple(words) == index.world_words or _PREFERENCE_WORDS & set(words) or words[-1] in _AGENTS:
        return None
    if len(words) == 1 and words[0] in _STOREY:
        return None
    if j == k and not proper and len(span) > 2:
        return None  # "make sure platform 6": a bare lower-case name is short
    if j == k and not any(t.raw[:1].isupper() or any(c.isdigit() for c in t.raw) for t in span):
        if len(span) > 2 or words[0] in _ACTIVITIES | _VERBS or any(w.endswith(("ing", "ed")) for w in words):
            return None
        if len(span) == 1 and _misspelt_verb(words[0]):
            return None  # "and wit", "you to drp by": a verb mistyped, no place
        if not _says_place(index, tokens, j, end) and not _destination(tokens, j):
            return None  # "in perpetuity", "next in line", "has to happen", "and vice versa"
        if not _item_ends(tokens, end):  # "to hit the deli": a verb before its object
            return None
    if any(_handled(tokens, word) for word in words) or _not_a_place_after(tokens, end):
        return None
    return j, end


def _notion_first(index: WorldIndex, span: list[Token]) -> bool:
    """ "in the order given", "before the list gets done", "any order works": lower-case words that open with a
    notion of the command (an order, a list, a visit) and go on without a place word are that notion and what is
    said of it, not a place ("the order desk" goes on with one)."""
    if not span or span[0].norm not in _NOTIONS or any(_proper_word(t) for t in span):
        return False
    return not any(t.norm in index.head_words or t.norm in index.descriptors for t in span[1:])


def _says_place(index: WorldIndex, tokens: list[Token], j: int, end: int) -> bool:
    """Whether a lower-case phrase said without a determiner can name a place: a word of the map's names or a
    typo of a known word ("go to kitchn"), a place noun a person says bare ("reception", not "place" in "in
    place"), or a kind or brand of the lexicon ("school", "security", "baggage claim", "costco").
    English names few places by a bare common noun, and those the lexicon knows; any other bare word in a place
    position is an idiom or a verb ("in perpetuity", "in line", "hand in hand", "to happen")."""
    words = [t.norm for t in tokens[j:end]]
    if any(word in index.descriptors or _typo_of_place(index, word) for word in words):
        return True
    if any(word in PLACE_NOUNS - GENERIC_PLACE_NOUNS for word in words):
        return True
    for n in range(len(words), 0, -1):  # a kind or a brand, typed in lower case too ("walk to costco")
        said = kind_phrase(words[:n])
        if said is not None and not (len(said.said) == 1 and said.said[0] in GENERIC_PLACE_NOUNS):
            return True
    return False


_TOWARD = frozenset({"to", "into", "toward", "towards"})
_VISIT_VERBS = frozenset({"visit", "reach", "enter", "avoid", "patrol"})
_COUNTED = DEFINITE | INDEFINITE | UNIVERSAL | frozenset({"one", "single", "no", "first", "second", "last", "next"})
_ON_THE_WAY = frozenset({"over", "way", "straight", "directly", "back", "me", "us", "going", "heading", "walking",
                         "driving", "moving", "coming", "returning", "getting", "navigating", "proceeding"})


def _destination(tokens: list[Token], j: int) -> bool:
    """Whether the words at j are where a motion goes or what a visit reaches: "go to wawa", "take me to quincy
    market", "make your way over to reception", "visit tate's" (a name typed in lower case), not "in perpetuity",
    "has to happen" or "one visit per place"."""
    if j < 2 or _broken(tokens, j - 2, j):
        return False
    cue, before = tokens[j - 1], tokens[j - 2]
    if cue.lower in _TOWARD:
        return before.norm in MOTION_CUES - {"to"} or before.lower in _ON_THE_WAY
    return cue.lower in _VISIT_VERBS and before.lower not in _COUNTED


def _typo_of_place(index: WorldIndex, word: str) -> bool:
    fixed = index.respelt(word) if index.looks_misspelt(word) else None
    return fixed is not None and (fixed in index.descriptors or fixed in index.head_words)


def _misspelt_verb(word: str) -> bool:
    """One edit from a verb of motion or handling ("wit" for "wait", "drp" for "drop") and no word in its own
    right (not "tower", "pier")."""
    if len(word) < 3 or word in COMMON_WORDS or word in said_words():
        return False
    return any(OSA.distance(word, verb, score_cutoff=1) <= 1 for verb in _VERBS | HANDLING_VERBS)


def unplaced_spans(index: WorldIndex, tokens: list[Token],
                   found: list[tuple[int, int]]) -> list[tuple[int, int, int]]:
    """(first, start of the words, end) of each noun phrase in a place position that no phrase in `found`
    (token ranges) covers, in text order: the chunker reads it as a name or an unknown place, so no place
    the sentence names is dropped (see the module doc)."""
    taken = {t for first, stop in found for t in range(first, stop)}
    pending = list(_candidates(index, tokens, taken))
    places = list(found)
    extra: list[tuple[int, int, int]] = []
    while True:  # a list is read member by member: "X, left luggage, and Smith & Sons" from X on
        others = [(k, stop) for k, _, stop in pending]
        found_one = next((span for span in pending if _in_place_position(index, tokens, span, places, others)), None)
        if found_one is None:
            return sorted(extra)
        pending.remove(found_one)
        extra.append(found_one)
        places.append((found_one[0], found_one[2]))


def _candidates(index: WorldIndex, tokens: list[Token], taken: set[int]) -> Iterator[tuple[int, int, int]]:
    """The noun phrases no phrase covers, left to right, none inside another."""
    k = 0
    while k < len(tokens):
        inside = k > 0 and not _broken(tokens, k - 1, k) and (k - 1 in taken or tokens[k - 1].lower == "the")
        extent = None if k in taken or inside else _extent(index, tokens, k, taken)
        if extent is None:
            k += 1
            continue
        yield k, *extent
        k = extent[1]


def _in_place_position(index: WorldIndex, tokens: list[Token], span: tuple[int, int, int], places: list[tuple[int, int]],
                       others: list[tuple[int, int]]) -> bool:
    """Whether the phrase stands where a place goes (see the module doc). A bare lower-case word is a place
    in a list only after a place and before another list member (`others`: the phrases not read yet), or
    after "and" / "or" / "then" at the end of the sentence or clause ("visit the deli and security"): "the
    library, cheers", "then crash in the bedroom" are no places."""
    k, j, stop = span
    before = any(end <= k and _list_link(tokens, end, k) for _, end in places)
    after = any(start >= stop and _list_link(tokens, stop, start) for start, _ in places)
    subject = (k == 0 or tokens[k].boundary_before or tokens[k - 1].lower in _CLAUSE_OPENERS) and (
        _predicate_follows(tokens, stop))
    if j == k and not any(_proper_word(t) for t in tokens[j:stop]):
        member_after = after or any(start >= stop and _list_link(tokens, stop, start) for start, _ in others)
        listed = (before and member_after) or (before and _joined(tokens, k) and _clause_ends(tokens, stop))
        return listed or subject or _verb_cued(index, tokens, k, stop)
    listed = _item_ends(tokens, stop) and (before or after)
    return listed or subject or _verb_cued(index, tokens, k, stop) or _sequence_cued(tokens, k)


def _clause_ends(tokens: list[Token], stop: int) -> bool:
    """Nothing but punctuation, a list word, an adverb of the routine or a new clause follows `stop`."""
    if stop >= len(tokens) or tokens[stop].boundary_before:
        return True
    word = tokens[stop].lower
    return word in _LIST_WORDS | _NOT_NAMES | _CLAUSE_OPENERS or (len(word) > 4 and word.endswith("ly"))


def _joined(tokens: list[Token], k: int) -> bool:
    """A list word ("and", "or", "then") right before token k, fillers aside."""
    m = _skip_back(tokens, k)
    return m >= 0 and tokens[m].lower in _LIST_WORDS
