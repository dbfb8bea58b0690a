"""Mark mentions inside the scope of "avoid", "never", "don't enter", "without passing through", "stay out of".

A cue scopes over the next mention when no clause boundary ("then", "and go", punctuation) lies between
them, and over mentions coordinated with it ("avoid the lab and the kitchen"). Negation never changes what a
mention denotes, only this flag.
"""

from __future__ import annotations

from clarinav.language.grounding.attachments import CLAUSE_ENDS
from clarinav.language.grounding.phrases import Phrase
from clarinav.language.grounding.tokens import Token
from clarinav.language.grounding.vocabulary import DEFINITE
from clarinav.language.text import negation_at

_CONNECTORS = frozenset({"and", "or", "nor", "either", "neither", "also"}) | DEFINITE


def _is_cue(tokens: list[Token], words: list[str], m: int) -> bool:
    return tokens[m].norm == "not" or negation_at(words, m)


def negated_flags(tokens: list[Token], phrases: list[Phrase]) -> list[bool]:
    """For each phrase, whether a negation cue scopes over it."""
    flags: list[bool] = []
    words = [t.lower for t in tokens]
    previous_stop = 0
    for phrase in phrases:
        gap = range(previous_stop, phrase.first)
        cues = [m for m in gap if _is_cue(tokens, words, m)]
        flag = False
        if cues:
            between = range(cues[-1] + 1, phrase.first)
            flag = not (
                any(tokens[m].lower in CLAUSE_ENDS for m in between)
                or any(tokens[m].boundary_before for m in range(cues[-1] + 1, phrase.first + 1))
            )
        elif flags and flags[-1]:
            flag = all(tokens[m].lower in _CONNECTORS for m in gap)
        flags.append(flag)
        previous_stop = phrase.stop
    return flags
