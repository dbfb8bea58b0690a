"""Recognise references that hinge on the speaker's personal preference, and name them with a stable key.

Paraphrases share one key so the preference memory can recall an answer however it is asked again:
"my favourite room", "my favorite room", "the room I like best" and "my preferred room" are all
"favourite room"; "the room I like least" is "least liked room"; "where I usually read" is "reading room";
"my usual spot" is "usual spot"; a bare "my office" is "my office".
"""

from __future__ import annotations

from collections.abc import Sequence

from clarinav.language.text import Token
from clarinav.language.grounding.vocabulary import (
    DISLIKE_VERBS,
    FAVOURITE_WORDS,
    HABIT_ADVERBS,
    HABIT_WORDS,
    LIKE_VERBS,
    STOP_WORDS,
    SUBJECT_PRONOUNS,
)

_LEAST = frozenset({"least", "not", "never"})
_LIKED = frozenset({"liked", "loved", "preferred", "enjoyed"})
_VOWELS = "aeiou"
_LIGHT_VERBS = frozenset(
    {
        "have",
        "has",
        "take",
        "takes",
        "get",
        "gets",
        "grab",
        "grabs",
        "do",
        "does",
        "make",
        "makes",
        "drink",
        "drinks",
        "eat",
        "eats",
    }
)
_CHOOSE_VERBS = frozenset({"like", "want", "prefer", "choose", "pick", "wish", "fancy"})
_JUDGE_VERBS = frozenset({"find", "finds", "consider", "considers", "think", "thinks", "feel", "feels"})


def gerund(verb: str) -> str:
    """The -ing form of a regular English verb ("read" -> "reading", "sit" -> "sitting", "relax" ...)."""
    if verb.endswith("ing"):
        return verb
    if verb.endswith("ie"):
        return verb[:-2] + "ying"
    if verb.endswith("e") and not verb.endswith(("ee", "ye", "oe")) and len(verb) > 2:
        return verb[:-1] + "ing"
    if (
        len(verb) >= 3
        and verb[-1] not in _VOWELS + "wxy"
        and verb[-2] in _VOWELS
        and verb[-3] not in _VOWELS
        and len(verb) <= 4
    ):
        return verb + verb[-1] + "ing"
    return verb + "ing"


def modifier_preference(words: Sequence[str]) -> tuple[str | None, list[str]]:
    """(key prefix such as "favourite", "least liked" or "usual"; the words without the preference cue)."""
    rest: list[str] = []
    key: str | None = None
    for i, word in enumerate(words):
        before = words[i - 1] if i else ""
        if word in FAVOURITE_WORDS or (word in _LIKED and before in ("most", "best")):
            key = "least liked" if before == "least" else "favourite"
        elif word in _LIKED and before == "least":
            key = "least liked"
        elif word in HABIT_WORDS:
            key = "usual"
        else:
            rest.append(word)
            continue
        if before in ("least", "most", "best") and rest and rest[-1] == before:
            rest.pop()
    return key, rest


def leaves_the_choice(clause: Sequence[Token]) -> bool:
    """ "any room you like", "whichever room you want": the speaker lets the robot choose."""
    words = [t.lower for t in clause]
    return "you" in words and any(w.rstrip("s") in _CHOOSE_VERBS for w in words)


def clause_preference(clause: Sequence[Token], head: str) -> str | None:
    """The preference key of a relative clause ("I like the most", "where I usually read"), or None when
    it is not about the speaker ("where my sister usually reads")."""
    words = [t.lower for t in clause]
    subject = next((w for w in words if w in SUBJECT_PRONOUNS or w in ("my", "our")), None)
    if subject not in ("i", "we"):
        return None
    negative = any(w in _LEAST or w.endswith("n't") for w in words)
    if any(w in DISLIKE_VERBS or w.rstrip("sd") in DISLIKE_VERBS for w in words):
        return f"least liked {head}"
    if any(w in LIKE_VERBS or w in _LIKED or w.rstrip("s") in LIKE_VERBS for w in words):
        return f"{'least liked' if negative else 'favourite'} {head}"
    for i, word in enumerate(words[:-2]):
        if word in _JUDGE_VERBS and words[i + 1] in ("most", "least", "the"):
            rest = [w for w in words[i + 1 :] if w != "the"]
            if len(rest) >= 2 and rest[0] in ("most", "least"):
                return f"{rest[0]} {rest[1]} {head}"
    if subject == "i":
        for i, word in enumerate(words):
            if word in HABIT_ADVERBS:
                return _habit_key(words[i + 1 :], head)
    return None


def _habit_key(after: Sequence[str], head: str) -> str:
    """ "read" -> "reading room", "have lunch" -> "lunch room", "go to relax" -> "relaxing room"."""
    content = [w for w in after if w not in ("go", "come", "to") and (w not in STOP_WORDS or w in _LIGHT_VERBS)]
    if not content:
        return f"usual {head}"
    if content[0] in _LIGHT_VERBS:
        objects = [w for w in content[1:] if w not in _LIGHT_VERBS]
        if objects:
            return f"{objects[0]} {head}"
    return f"{gerund(content[0])} {head}"
