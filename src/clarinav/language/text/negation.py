"""The one negation vocabulary and reader: which words put what follows under a negation.

`NEGATION_CUES`, `NEGATION_PAIRS`, `negation_at`, `has_negation`: the words that put what follows under a
negation ("avoid", "never", "not", "without", "stay out of", "steer clear of"), read over the words of
`normalise_text` or the tokens' lower forms; grounding reads them into each mention's `negated` flag, which
the translator uses. `negates_description`: a phrase that describes its place by what it is not ("the room
that isn't red"). `NOT_WORDS`, `VERB_NEGATORS`, `NEGATION_WORDS`, `NEGATED_AUXILIARIES` and `alternation`: the
same vocabulary as the regex groups of the translator's cues (translate/recognise.py, translate/lexicon.py),
so a new way of saying "not" is one edit here. `PROHIBITED_WORDS`, `PROHIBITED_PHRASES`, `PASSIVE_WORDS`,
`PASSIVE_AFTER_NOT`: a prohibition said after its place ("X should be avoided"); `NEGATION_IDIOMS`: a negation
word that negates nothing ("not only", "no problem"); grounding's scope reader (grounding/negation.py) reads
them. Plain tables: the words are a closed class of English.
"""

from __future__ import annotations

from collections.abc import Sequence

from clarinav.language.text.tokens import normalise_text

# fmt: off

# The one negation vocabulary, in the words `normalise_text` writes. Grounding reads it through `negation_at`
# (NEGATION_CUES); the translator's cue patterns (translate/recognise.py, translate/lexicon.py) are regex groups
# built from these tuples with `alternation`, so a new way of saying "not" is one edit here.
NOT_WORDS = ("never", "not", "cannot")  # one word that negates the verb after it: "never enter", "cannot go back"
VERB_NEGATORS = (*NOT_WORDS, "can not")  # ... and "cannot" written as two words
NEGATING_DETERMINER = "no"  # "no entry", "no going back"
WITHOUT = "without"  # "without entering"
CORRELATIVE_NEGATORS = ("neither", "nor")
NEGATION_WORDS = (*NOT_WORDS, NEGATING_DETERMINER, WITHOUT, *CORRELATIVE_NEGATORS)  # each opens a negation
NEGATED_AUXILIARIES = ("do not", "does not", "dont", "must not", "should not", "may not")
NEGATION_CUES = frozenset({*NEGATION_WORDS, "dont", "avoid", "except", "excluding", "bypass", "skip", "outta"})
NEGATION_PAIRS = frozenset({("out", "of"), ("away", "from"), ("other", "than"), ("apart", "from"), ("clear", "of"),
                            ("distance", "from")})
# The cues that negate a description rather than an action ("the room that is not red", "any room other
# than the lab", "the non-smoking room"): what a place is not, so the place is every other one.
DESCRIPTION_NEGATIONS = frozenset({"not", "non", "except", "excluding"})
DESCRIPTION_NEGATION_PAIRS = frozenset({("other", "than"), ("apart", "from")})

# After "never" / "don't" / "without": verbs whose negation asks to go on, not to keep out ("never stop
# visiting ph0", "don't forget the kitchen", "never leave the lab" is staying there).
_NOT_A_PROHIBITION = ("stop", "cease", "quit", "forget", "fail", "hesitate", "miss", "leav", "exit", "stay",
                      "remain", "chang", "switch")
_WAYS_OUT = frozenset({("out", "of"), ("away", "from")})
_DOUBLE_REACH = 3  # words between a "not" and the way out it negates ("never move outside of")
_NEGATION_FILLERS = frozenset({"ever", "even", "to", "you", "do", "does", "will", "ll"})
# A "not" in a condition about what has happened ("as long as you haven't been to Y", "if you did not see Y",
# "until we have not...") states when something holds; it keeps the robot out of nothing. The subordinator,
# then a subject, then auxiliaries: "as long as" + "you" + "have" + "not".
CONDITION_OPENERS = frozenset({("as", "long", "as"), ("so", "long", "as"), ("if",), ("unless",), ("until",),
                               ("till",), ("til",), ("while",), ("whilst",), ("when",), ("whenever",),
                               ("provided",), ("providing",), ("once",)})
_SUBJECTS = frozenset({"you", "we", "i", "it", "they", "he", "she", "robot", "u", "ya", "youve", "ive"})
_AUXILIARIES = frozenset({"have", "has", "had", "ve", "do", "does", "did", "are", "is", "was", "were", "am", "yet",
                          "still", "already", "will", "would", "ll", "d", "s", "re", "m"})

# A prohibition said after the place, in the passive ("X should be avoided", "X is off limits", "X must not be
# entered"): the words that may stand between the place and the prohibition, the prohibiting words and phrases,
# and what a "not" there negates. Grounding's scope reader (grounding/negation.py) reads them.
PASSIVE_WORDS = frozenset({"should", "must", "is", "are", "be", "will", "shall", "has", "have", "to", "always",
                           "remain", "remains", "stay", "stays", "strictly", "completely", "entirely", "can", "may",
                           "left", "kept", "totally", "fully"})
PROHIBITED_WORDS = frozenset({"avoided", "excluded", "forbidden", "prohibited", "banned", "skipped", "bypassed",
                              "off-limits", "disallowed", "unvisited", "untouched", "unentered"})
PROHIBITED_PHRASES = frozenset({("off", "limits"), ("out", "of", "bounds"), ("no", "go"), ("a", "no", "go"),
                                ("not", "allowed"), ("not", "permitted"), ("strictly", "forbidden")})
PASSIVE_AFTER_NOT = frozenset({"be", "visited", "entered", "reached", "approached", "crossed", "allowed",
                               "permitted"})
# Idioms whose negation word negates nothing: "last but not least the den", "not only A but also B", "not to
# mention B", "no problem if you cross A", "without fail".
NEGATION_IDIOMS = (("not", "least"), ("not", "only"), ("not", "just"), ("not", "merely"), ("not", "to", "mention"),
                   ("not", "a", "problem"), ("no", "problem"), ("no", "doubt"), ("without", "a", "doubt"),
                   ("without", "fail"), ("without", "delay"), ("without", "hesitation"), ("no", "matter"))

# fmt: on


def alternation(*groups: str | Sequence[str], but: Sequence[str] = ()) -> str:
    """The words of `groups` (tuples or single words), less those in `but`, as one regex group: "(?:never|not|
    cannot)". How the translator's cue patterns take their negation words from the vocabulary above."""
    words = [w for g in groups for w in ((g,) if isinstance(g, str) else g)]
    return "(?:" + "|".join(w for w in words if w not in but) + ")"


def negation_at(words: Sequence[str], i: int) -> bool:
    """True when a negation cue starts at words[i] (lower-case words: "never", "avoiding", "n't", "out of"),
    except a "not" that negates no place: "never stop visiting", "don't forget to", "never leave"."""
    word = words[i]
    if word in ("hold", "holds", "holding") and _holding_off(words, i + 1):  # "hold your horses on X": not yet
        return True
    if word in ("give", "gives", "giving") and _a_miss(words, i + 1):  # "give X a miss", "give X a wide berth"
        return True
    if i + 1 < len(words) and (word, words[i + 1]) in NEGATION_PAIRS:  # "never step out of": stay in
        return not any(_plain_negation(words[k]) for k in range(max(0, i - _DOUBLE_REACH), i))
    if word.startswith("avoid"):
        return True
    if word == WITHOUT and _negated_before(words, i):  # "never be at X without being at Y": Y is required
        return False
    if _plain_negation(word):
        return not _cancelled(words, i + 1) and not _in_condition(words, i)
    return False


_CLAUSE_WORDS = frozenset({"then", "and", "but", "or", ",", ".", ";", ":", "!", "?"})
_DOUBLE_NEGATION_REACH = 8  # words back from a "without" to the negation it cancels


def _negated_before(words: Sequence[str], i: int) -> bool:
    """True when a "not" / "never" of the same clause comes shortly before words[i] ("never enter X without
    Y", "don't be in X without Y"): the two negations make Y a requirement, not a place to keep out of."""
    for k in range(i - 1, max(-1, i - 1 - _DOUBLE_NEGATION_REACH), -1):
        if words[k] in _CLAUSE_WORDS:
            return False
        if words[k] in NOT_WORDS or words[k].endswith(("n't", "n’t")) or words[k] == "dont":
            return True
    return False


def _in_condition(words: Sequence[str], i: int) -> bool:
    """True for the "not" of a condition clause with a subject: "as long as you haven't been to Y", "if you
    did not visit Y", "while you have not yet reached Y" (not "while not entering X", which keeps out of X)."""
    k = i - 1
    while k >= 0 and words[k] in _AUXILIARIES:
        k -= 1
    if k < 0 or words[k] not in _SUBJECTS:
        return False
    if k >= 1 and words[k] == "robot" and words[k - 1] == "the":
        k -= 1
    return any(tuple(words[max(0, k - len(opener)):k]) == opener for opener in CONDITION_OPENERS)


def _holding_off(words: Sequence[str], j: int) -> bool:
    """ "(hold) off on", "(hold) your horses on", "(hold) back on", "(hold) fire on": keep out of what follows."""
    for held in (("off",), ("back",), ("fire",), ("your", "horses")):
        if tuple(words[j : j + len(held)]) == held and j + len(held) < len(words):
            return words[j + len(held)] in ("on", "with")
    return False


def _a_miss(words: Sequence[str], j: int) -> bool:
    """ "(give) the den a miss", "(give) the lab a wide berth": what comes between is kept out of."""
    for k in range(j + 1, min(j + 7, len(words) - 1)):
        if words[k] == "a" and words[k + 1] in ("miss", "wide", "berth", "pass"):
            return True
    return False


def _plain_negation(word: str) -> bool:
    return word in NEGATION_CUES or word.endswith("n't") or word.endswith("n’t")


def _cancelled(words: Sequence[str], j: int) -> bool:
    """Whether the words from j turn a "not" into something else than keeping out of a place: a verb of
    going on or staying ("never stop visiting", "don't leave"), or a way out ("never move outside of X",
    "do not navigate away from X" is staying in X)."""
    while j < len(words) and words[j] in _NEGATION_FILLERS:
        j += 1
    if j < len(words) and words[j].startswith(_NOT_A_PROHIBITION):
        return True
    ahead = words[j:j + _DOUBLE_REACH + 1]
    return "outside" in ahead or any((a, b) in _WAYS_OUT for a, b in zip(ahead, ahead[1:]))


def negates_description(text: str) -> bool:
    """True when a referring phrase describes its place by what it is not ("the room that isn't red")."""
    words = normalise_text(text).split()
    return any(w in DESCRIPTION_NEGATIONS or (w, nxt) in DESCRIPTION_NEGATION_PAIRS
               for w, nxt in zip(words, [*words[1:], ""]))


def has_negation(text: str) -> bool:
    """True when the text holds any negation cue."""
    words = normalise_text(text).split()
    return any(negation_at(words, i) for i in range(len(words)))
