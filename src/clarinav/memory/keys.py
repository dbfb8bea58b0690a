"""Canonical preference keys, so "My Favorite  room" and "favourite room" name the same preference.

The rule, applied in this order:

1. Unicode NFKC, then case folding ("ROOM" -> "room").
2. A possessive "'s" at the end of a word is dropped ("robot's" -> "robot"); any other apostrophe is
   deleted ("don't" -> "dont"); every other character that is not a letter or a digit separates words
   ("favourite-room", "favourite_room" -> "favourite room").
3. Articles and possessive determiners are removed wherever they stand: a, an, the, my, your, our, his,
   her, their, its.
4. American spellings become British ones, word by word (favorite -> favourite, color -> colour, gray ->
   grey, center -> centre, theater -> theatre, and the other -or/-our words in `_OR_OUR_STEMS`).
5. Words are joined with single spaces.

Synonyms and paraphrases ("the room I like the most") are the caller's job: this only removes
differences of form. The spelling table is written here because no maintained library maps British and
American spellings word by word without pulling in a large dictionary; the table covers words people use
when naming places and preferences.
"""

from __future__ import annotations

import re
import unicodedata

from clarinav.errors import InputError

DROPPED_WORDS = frozenset({"a", "an", "the", "my", "your", "our", "his", "her", "their", "its"})

_OR_OUR_STEMS = ("arbor", "armor", "behavior", "color", "favor", "flavor", "harbor", "honor", "humor",
                 "labor", "neighbor", "odor", "parlor", "rumor", "savor", "vapor")
_OR_OUR_SUFFIXES = ("", "s", "ed", "ing", "ite", "ites", "ful", "able", "hood", "hoods")
_OTHER_SPELLINGS = {
    "center": "centre", "centers": "centres", "centered": "centred",
    "theater": "theatre", "theaters": "theatres",
    "gray": "grey", "grayish": "greyish",
}

BRITISH_SPELLING: dict[str, str] = {
    **{stem + suffix: stem[:-2] + "our" + suffix for stem in _OR_OUR_STEMS for suffix in _OR_OUR_SUFFIXES},
    **_OTHER_SPELLINGS,
}

_POSSESSIVE = re.compile(r"['\u2019]s\b")
_APOSTROPHE = re.compile(r"['\u2019]")
_SEPARATOR = re.compile(r"[^\w]|_")


def normalise_key(text: str) -> str:
    """The canonical form of a preference key (see the module docstring for the rule).

    Raises InputError when nothing is left, e.g. for "" or "the".
    """
    if not isinstance(text, str):
        raise InputError(f"a preference key must be text, got {type(text).__name__}")
    folded = unicodedata.normalize("NFKC", text).casefold()
    folded = _APOSTROPHE.sub("", _POSSESSIVE.sub("", folded))
    words = [BRITISH_SPELLING.get(word, word) for word in _SEPARATOR.sub(" ", folded).split()
             if word not in DROPPED_WORDS]
    if not words:
        raise InputError(f"preference key {text!r} has no words left after normalisation")
    return " ".join(words)
