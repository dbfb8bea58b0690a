"""Mark mentions inside the scope of "avoid", "never", "don't enter", "without passing through", "stay out of",
and of a prohibition after them ("X should be avoided", "A, B and C must never be visited").

A cue scopes over the next mention when no clause boundary ("then", "and go", punctuation) lies between
them, and over mentions coordinated with it ("avoid the lab and the kitchen"). Negation never changes what a
mention denotes, only this flag. The words are the one negation vocabulary's (`clarinav.language.text.negation`):
this module reads only their scope.
"""

from __future__ import annotations

from clarinav.language.grounding.attachments import CLAUSE_ENDS
from clarinav.language.grounding.phrases import Phrase
from clarinav.language.text import Token
from clarinav.language.grounding.vocabulary import DEFINITE
from clarinav.language.text.negation import (
    NEGATION_IDIOMS,
    PASSIVE_AFTER_NOT,
    PASSIVE_WORDS,
    PROHIBITED_PHRASES,
    PROHIBITED_WORDS,
    negation_at,
)

_CONNECTORS = frozenset({"and", "or", "nor", "either", "neither", "also"}) | DEFINITE
_POSTPOSED_REACH = 5


def _is_cue(tokens: list[Token], words: list[str], m: int) -> bool:
    if any(tuple(words[m:m + len(idiom)]) == idiom for idiom in NEGATION_IDIOMS):
        return False
    return negation_at(words, m)


def negated_flags(tokens: list[Token], phrases: list[Phrase], text: str = "") -> list[bool]:
    """For each phrase, whether a negation cue scopes over it."""
    flags: list[bool] = []
    words = ["not" if t.norm == "not" else t.lower for t in tokens]  # "isn t", "dont" read as "not"
    previous_stop, previous_cue = 0, -1
    for phrase in phrases:
        gap = range(previous_stop, phrase.first)
        cues = [m for m in gap if _is_cue(tokens, words, m)]
        flag = False
        if cues:
            flag = any(_in_scope(tokens, cue, phrase.first, text) for cue in cues)
        elif flags and flags[-1]:
            flag = all(tokens[m].lower in _CONNECTORS for m in gap)
        if not cues and flags and flags[-1] and _avoided_way(tokens, phrases[len(flags) - 1], phrase, previous_cue):
            flags[-1], flag = False, True  # "avoid going to A through B": B is what is avoided
        flags.append(flag)
        if cues:
            previous_cue = cues[-1]
        previous_stop = phrase.stop
    return _with_postposed(tokens, phrases, flags, text)


# Words that may stand between a cue and a comma without ending its scope ("Never, at any point, go to X",
# "Don't ever, under any circumstances, enter X", "Avoid, if you can, the lab").
_CUE_FILLERS = frozenset({"ever", "again", "ever again", "please", "robot", "you", "do", "not", "really", "ok"})
_ASIDE_WORDS = 6  # an aside set off by commas is this long at most
_ASIDE_ENDS = frozenset({"then", "and", "but", "or", "so", "after", "afterwards", "finally"})  # a clause, no aside


def _in_scope(tokens: list[Token], cue: int, first: int, text: str) -> bool:
    """Whether the cue at `cue` scopes over the mention starting at `first`: no clause word and no
    punctuation between them, except commas around a short aside right after the cue, whose words do not
    count ("Never, at any point, go to X", "Never, not even once, enter X", "Avoid, if you can, the lab")."""
    breaks = [m for m in range(cue + 1, first + 1) if tokens[m].boundary_before]
    outside = range(cue + 1, first) if not breaks else [*range(cue + 1, breaks[0]), *range(breaks[-1], first)]
    if any(tokens[m].lower in CLAUSE_ENDS for m in outside):
        return False
    if not breaks:
        return True
    if any(text and text[tokens[m - 1].end : tokens[m].start].strip() not in (",", "-", "--", "—") for m in breaks):
        return False
    if tokens[cue].lower == "no" or any(tokens[m].lower not in _CUE_FILLERS for m in range(cue + 1, breaks[0])):
        return False  # "No, actually, go to X" answers; it keeps out of nothing
    return len(breaks) >= 2 and all(b - a <= _ASIDE_WORDS for a, b in zip(breaks, breaks[1:])) and not any(
        tokens[m].lower in _ASIDE_ENDS for m in range(breaks[0], breaks[-1]))


_WAYS = frozenset({"through", "via", "thru", "across"})
_GOING = frozenset({"going", "travelling", "traveling", "moving", "heading", "getting", "driving", "walking",
                    "flying", "navigating", "reaching", "to", "enter", "entering", "reach", "go", "get"})


def _avoided_way(tokens: list[Token], goal: Phrase, way: Phrase, cue: int) -> bool:
    """True for "avoid going to <goal> through <way>": the negation is about the way, not the goal."""
    gap = [tokens[m].lower for m in range(goal.stop, way.first)]
    return gap in (["through"], ["via"], ["thru"], ["across"]) and any(
        tokens[m].lower in _GOING for m in range(cue + 1, goal.first))


def _postposed(tokens: list[Token], stop: int) -> bool:
    """ "X should be avoided", "X is off limits", "X must never be entered", "a detour to X should be excluded":
    a passive prohibition right after the mention, in the same clause."""
    k = stop
    while k < len(tokens) and k - stop < _POSTPOSED_REACH and not tokens[k].boundary_before:
        word = tokens[k].lower
        if word in PROHIBITED_WORDS or tuple(t.lower for t in tokens[k:k + 3]) in PROHIBITED_PHRASES or (
                tuple(t.lower for t in tokens[k:k + 2]) in PROHIBITED_PHRASES):
            return True
        if (word in ("not", "never") or tokens[k].norm == "not") and k + 1 < len(tokens) and (
            tokens[k + 1].lower in PASSIVE_AFTER_NOT
        ):
            return True
        if word not in PASSIVE_WORDS:
            return False
        k += 1
    return False


def _listed(tokens: list[Token], text: str, before: Phrase, after: Phrase) -> bool:
    """True when only "and", "or" and commas separate two mentions: items of one list."""
    words = all(tokens[m].lower in _CONNECTORS for m in range(before.stop, after.first))
    gap = text[tokens[before.stop - 1].end : tokens[after.first].start]
    return words and all(ch.isalnum() or ch.isspace() or ch == "," for ch in gap)


def _with_postposed(tokens: list[Token], phrases: list[Phrase], flags: list[bool], text: str) -> list[bool]:
    """The flags with postposed prohibitions, shared back over a list ("A, B and C should never be visited")."""
    out = list(flags)
    for n in range(len(phrases) - 1, -1, -1):
        if out[n] or not _postposed(tokens, phrases[n].stop):
            continue
        out[n] = True
        k = n
        while k > 0 and _listed(tokens, text, phrases[k - 1], phrases[k]):
            k -= 1
        if _opens_clause(tokens, phrases[k]):
            out[k:n] = [True] * (n - k)
    return out


def _opens_clause(tokens: list[Token], phrase: Phrase) -> bool:
    """True when nothing but a determiner comes before the mention in its clause: the subject of what follows
    ("A, B and C should never be visited"), not the object of a verb ("go to A, B is off limits")."""
    m = phrase.first
    while m > 0 and not tokens[m].boundary_before:
        m -= 1
        if tokens[m].lower not in _CONNECTORS and tokens[m].lower not in ("both", "all", "also", "but"):
            return False
    return True
