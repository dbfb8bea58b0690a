"""Checks on an instruction before analysis: clear answers for empty, huge, binary or non-English input (the
first three in `clarinav.language.text.instruction`, shared with the dialog; whether it reads as English here).

Words are the said words of the one tokenizer (`clarinav.language.text`), the instruction's and the map's
labels alike, so "don't" counts as "do not" here as everywhere else.
"""

from __future__ import annotations

import weakref

from clarinav.language.text import MAX_CHARACTERS, clean_instruction, tokenize
from clarinav.world import World

ENGLISH_HINTS = frozenset({
    "a", "an", "the", "to", "go", "head", "visit", "room", "rooms", "and", "then", "avoid", "never", "always",
    "first", "after", "before", "via", "through", "by", "pass", "into", "in", "of", "at", "from", "back",
    "return", "enter", "stay", "keep", "please", "until", "while", "without", "but", "or", "with", "one",
    "any", "every", "all", "reach", "come", "move", "get", "make", "way", "walk", "drive", "find", "stop",
    "office", "kitchen", "hall", "corridor", "bedroom", "bathroom", "lab", "me", "my", "you", "your", "it",
    "is", "on", "for", "up", "past", "around", "next", "last", "once", "wait", "leave", "take", "bring",
    "place", "area", "space", "where", "when", "there", "that", "this", "which", "like", "want", "need", "can",
    "could", "would", "should", "i", "we", "our", "both", "either", "each", "check", "swing", "drop", "pop",
    "pls", "navigate", "avoiding", "heading", "going", "visiting", "red", "blue", "green", "yellow", "orange",
    "purple", "white", "black", "big", "small", "large", "left", "right", "inside", "outside", "pick",
    "deliver", "don", "do", "not", "no", "stations", "station", "floor",
})
ENGLISH_SHARE = 0.25


def looks_english(text: str, map_words: frozenset[str] = frozenset()) -> bool:
    """False when under a quarter of the words are common English instruction words or words of the map."""
    words = _words(text)
    known = sum(word in ENGLISH_HINTS or word in map_words for word in words)
    return len(words) < 3 or known >= ENGLISH_SHARE * len(words)


_MAP_WORDS: weakref.WeakKeyDictionary[World, frozenset[str]] = weakref.WeakKeyDictionary()


def map_words(world: World) -> frozenset[str]:
    """Lower-case words of the map's region ids, names and aliases; kept per World object (worlds are
    immutable and compared by identity), as tokenizing every label on each analysis cost more than grounding."""
    words = _MAP_WORDS.get(world)
    if words is None:
        labels = [part for region in world.places for part in (region.id, region.name, *region.aliases)]
        words = _MAP_WORDS[world] = frozenset(_words(" ".join(labels).replace("_", " ")))
    return words


def _words(text: str) -> list[str]:
    """The words the text says, lower case, without numbers ("Don't go to room 2" -> do, not, go, to, room)."""
    return [word for token in tokenize(text) for word in token.said if word.isalpha()]
