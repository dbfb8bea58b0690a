"""Canonical preference keys, so "My Favorite  room" and "favourite room" name the same preference.

The rule, applied in this order:

1. Unicode NFKC, then case folding ("ROOM" -> "room").
2. A possessive "'s" at the end of a word is dropped ("robot's" -> "robot"); any other apostrophe is
   deleted ("don't" -> "dont"); every other character that is not a letter or a digit separates words
   ("favourite-room", "favourite_room" -> "favourite room").
3. Articles and possessive determiners are removed wherever they stand: a, an, the, my, your, our, his,
   her, their, its.
4. Spelling: words are compared as grounding compares them, by the one table of `clarinav.spelling` read
   in its one direction (British -> American: favourite and favorite, colour and color, grey and gray,
   centre and center are one word each), and written in British, the spelling of the keys the dialog asks
   about ("favourite room"), by the same table read backwards; the words of `AMERICAN_KEPT`, whose British
   forms are not always the same word (a meter is not a metre, a story not a storey), stay American.
5. Words are joined with single spaces.

Keys stored by the earlier rule, which had its own American -> British table and kept metre, storey,
organise and programme as typed, keep matching without a migration: the store looks a key up under each
of its `stored_spellings` and normalises what it reads. Synonyms and paraphrases ("the room I like the
most") are the caller's job: this only removes differences of form.
"""

from __future__ import annotations

import re
import unicodedata
from itertools import islice, product

from clarinav.errors import InputError
from clarinav.spelling import american, british

DROPPED_WORDS = frozenset({"a", "an", "the", "my", "your", "our", "his", "her", "their", "its"})
AMERICAN_KEPT = frozenset({"meter", "meters", "story", "stories", "organize", "program"})
"""Words of the table written in American; the earlier rule kept their British forms as typed, so a stored key
may hold either."""
MAX_SPELLINGS = 16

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
    words = [_written(american(word)) for word in _SEPARATOR.sub(" ", folded).split() if word not in DROPPED_WORDS]
    if not words:
        raise InputError(f"preference key {text!r} has no words left after normalisation")
    return " ".join(words)


def stored_spellings(key: str) -> list[str]:
    """The forms under which the normalised `key` may be stored: itself first, then as the earlier rule may
    have stored it ("meter room" -> ["meter room", "metre room"]); at most `MAX_SPELLINGS` of them."""
    options = [(word, british(word)) if word in AMERICAN_KEPT else (word,) for word in key.split(" ")]
    return list(islice((" ".join(words) for words in product(*options)), MAX_SPELLINGS))


def _written(word: str) -> str:
    """How a word, already in its American comparison form, is written in a key."""
    return word if word in AMERICAN_KEPT else british(word)
