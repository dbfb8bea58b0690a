"""Where each place of a lifted sentence stands relative to its cues: features for the mission model.

The model's n-grams see "whenever you reach pha" only as neighbouring words, and a bag of n-grams cannot
tell "go to pha whenever you have been to phz" from "go to phz whenever you have been to pha" by more than
the few words next to each role token. What decides the mission order (which place triggers, which is held,
which is kept out of) is which clause a cue is in and which place it governs. So every place occurrence,
named by its role (`a` the first place named, `z` the last, `m` between, as in `mission_model.role_text`),
gets: the cue classes said before it in its clause (`cond>a`: "whenever you reach ph0"), after it in its
clause (`a>next`: "be at ph0 at the next step"), the classes of the cues in the five words before it when no other
place comes between (`cond->a`), whether grounding-free negation scope covers it (`neg:a`, the recogniser's reading:
"never enter ph0 after ph1"), and whether it is in the sentence's first clause. Clauses end at punctuation
and at the words that join clauses. The classes are general English: conditions, "until" words, promptness,
later, staying, simultaneity, "only", start and end words, obligation.
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from functools import lru_cache

from clarinav.language.translate.recognise import PLACE, negated_occurrences, sentence_words

_BOUNDARIES = frozenset({",", ".", ";", ":", "!", "?", "but", "then", "while", "whilst", "so", "because",
                         "otherwise", "however", "and then", "though"})


_GOVERNS = 5  # words before a place in which a cue governs it ("whenever you have dropped by ph1")


def _class(pattern: str) -> re.Pattern[str]:
    return re.compile(rf"(?<![\w-])(?:{pattern})(?![\w-])")


CLASSES: dict[str, re.Pattern[str]] = {
    "cond": _class(r"whenever|every time|each time|any ?time|if|when|once|as soon as|upon|on every|after each"
                   r"|after every|after any|each visit|every visit|in response to|should you|the moment|the instant"
                   r"|means|implies|triggers?|each arrival|every arrival"),
    "after": _class(r"after|following|afterwards?|since"),
    "before": _class(r"before|prior to|ahead of|earlier than|preced\w*"),
    "until": _class(r"until|till|unless|as long as|yet|up to the point"),
    "next": _class(r"next|immediately|right (?:after|away|then)|at once|the step after|following (?:step|moment"
                   r"|instant)|instantly|promptly|directly|without delay|straight|one step"),
    "later": _class(r"later|eventually|at some point|sometime|some time|thereafter|from then on|in the future"
                    r"|subsequently|down the line|at a later"),
    "stay": _class(r"stay\w*|remain\w*|wait\w*|keep being|keep to|linger\w*|hold\w*|leave|leaving|left|depart\w*"
                   r"|wander\w*|move away|go anywhere"),
    "now": _class(r"now|same (?:time|moment|step|instant)|simultaneous\w*|at that moment|together|coincid\w*"
                  r"|at the time|while"),
    "only": _class(r"only|exclusively|just"),
    "start": _class(r"first|firstly|start\w*|begin\w*|initially|kick\w*"),
    "end": _class(r"finally|last|lastly|end|ending|finish\w*|conclude\w*"),
    "modal": _class(r"must|have to|has to|need to|needs to|should|required|shall|ought to|make sure|ensure"),
    "visit": _class(r"visit\w*|go|goes|going|went|head\w*|reach\w*|get|gets|getting|got|arriv\w*|enter\w*"
                    r"|stop\w*|swing\w*|drop\w*|hit|check\w*|inspect\w*|pass\w*|tour\w*|make it"),
}
ROLES = ("a", "m", "z")
FEATURE_NAMES = tuple(sorted(
    {f"{c}>{r}" for c in CLASSES for r in ROLES} | {f"{r}>{c}" for c in CLASSES for r in ROLES}
    | {f"{c}->{r}" for c in CLASSES for r in ROLES} | {f"neg:{r}" for r in ROLES}
    | {f"first:{r}" for r in ROLES}))


def _clauses(words: Sequence[str]) -> list[range]:
    spans, start = [], 0
    for i, word in enumerate(words):
        if word in _BOUNDARIES:
            if i > start:
                spans.append(range(start, i))
            start = i + 1
    if start < len(words):
        spans.append(range(start, len(words)))
    return spans


def _classes_in(text: str) -> set[str]:
    return {name for name, pattern in CLASSES.items() if pattern.search(text)}


@lru_cache(maxsize=4096)
def relation_names(lifted: str) -> frozenset[str]:
    """The relation features of a lifted sentence ("cond>a", "z>next", "neg:z", ...)."""
    sentence = sentence_words(lifted)
    words = sentence.words
    order = list(dict.fromkeys(w for w in words if PLACE.match(w)))
    if not order:
        return frozenset()

    def role(word: str) -> str:
        index = order.index(word)
        return "a" if index == 0 else "z" if index == len(order) - 1 else "m"

    negated = negated_occurrences(sentence)
    names: set[str] = set()
    for number, span in enumerate(_clauses(words)):
        places = [i for i in span if PLACE.match(words[i])]
        for i in places:
            r = role(words[i])
            names.update(f"{c}>{r}" for c in _classes_in(" ".join(words[span.start:i])))
            names.update(f"{r}>{c}" for c in _classes_in(" ".join(words[i + 1:span.stop])))
            previous = max((p for p in places if p < i), default=span.start - 1)
            names.update(f"{c}->{r}" for c in _classes_in(" ".join(words[max(previous + 1, i - _GOVERNS):i])))
            if i in negated:
                names.add(f"neg:{r}")
            if number == 0:
                names.add(f"first:{r}")
    return frozenset(names)
