"""The words of one map, indexed once per `World`: labels, category phrases and descriptive words per region.

Every region contributes its name, aliases and id (as words) as exact labels, every contiguous part of those
labels and of its `type` attribute as a category phrase ("meeting room" names both meeting rooms), and the
words of all labels and attribute values as descriptors a modifier can test ("big", "blue", "ana", "a").
The index is cached per World object (a WeakKeyDictionary: worlds are immutable and compared by identity), so
grounding a sentence costs only dictionary look-ups.
"""

from __future__ import annotations

import weakref
from collections import defaultdict
from collections.abc import Iterable
from dataclasses import dataclass, replace
from itertools import pairwise

from clarinav.language.grounding.spelling import MIN_TYPO_LENGTH, TypoCorrector
from clarinav.language.grounding.tokens import Token, phrase_words
from clarinav.language.grounding.vocabulary import (
    CLOSED_CLASS,
    COLOURS,
    COMMON_WORDS,
    FAVOURITE_WORDS,
    GENERIC_PLACE_NOUNS,
    HABIT_WORDS,
    NON_PLACE_NOUNS,
    PLACE_NOUNS,
    SHAPE_NOUNS,
    SIZE_SYNONYMS,
    SIZE_WORD,
    STOP_WORDS,
    SYNONYMS,
)
from clarinav.world import Place, World

COLOUR_KEYS = ("color", "colour")
SIZE_KEYS = ("size",)
_GLUED = ("and", "then")
TYPE_KEYS = ("type", "category", "kind", "function", "use")


def _core(label: tuple[str, ...]) -> tuple[str, ...]:
    """A label without what follows its head noun: numbers, letters and "of ..." ("meeting room A" ->
    meeting room, "office of Ana" -> office)."""
    words = list(label[: label.index("of")] if "of" in label[1:] else label)
    while len(words) > 1 and is_designator(words[-1]):
        words.pop()
    return tuple(words)


def _head_of(label: tuple[str, ...]) -> str:
    """The noun a label is about ("" for a bare number or letter)."""
    core = _core(label)
    return "" if is_designator(core[-1]) else core[-1]


def is_designator(word: str) -> bool:
    """Numbers and single letters that tell apart places with one name: "room 101", "meeting room A"."""
    return word.isdigit() or (len(word) == 1 and word.isalpha())


def is_generic(word: str) -> bool:
    """Nouns that name a place without saying which: "room", "area", "one", a coloured "box"."""
    return word in GENERIC_PLACE_NOUNS or word in SHAPE_NOUNS or word == "one"


def _attribute_words(value: object) -> Iterable[str]:
    values = value if isinstance(value, tuple | list) else (value,)
    for item in values:
        if isinstance(item, bool):
            continue
        yield from phrase_words(str(item))


@dataclass(frozen=True)
class RegionWords:
    """What one region is called and how it can be described."""

    id: str
    kind: str
    labels: tuple[tuple[str, ...], ...]
    categories: tuple[tuple[str, ...], ...]
    descriptors: frozenset[str]
    colours: frozenset[str]
    size: str | None
    keyed: frozenset[str] = frozenset()


def _region_words(region: Place) -> RegionWords:
    labels = tuple(
        dict.fromkeys(words for words in (phrase_words(label) for label in (*region.labels, region.id)) if words)
    )
    categories = tuple(
        phrase_words(str(v)) for key in TYPE_KEYS for v in _listify(region.attributes.get(key)) if phrase_words(str(v))
    )
    descriptors: set[str] = {word for label in labels for word in label}
    descriptors.update(word for category in categories for word in category)
    for key, value in region.attributes.items():
        if value is True:
            descriptors.update(phrase_words(key))
        descriptors.update(_attribute_words(value))
    colours = frozenset(w for key in COLOUR_KEYS for w in _attribute_words(region.attributes.get(key, ())))
    colours |= frozenset(w for w in descriptors if w in COLOURS)
    size = next(
        (SIZE_WORD[w] for key in SIZE_KEYS for w in _attribute_words(region.attributes.get(key, ())) if w in SIZE_WORD),
        None,
    )
    if size is not None:
        descriptors.update(SIZE_SYNONYMS[size])
    keyed = frozenset(
        keyed_value(key, word) for key, value in region.attributes.items() for word in _attribute_words(value)
    )
    return RegionWords(
        id=region.id,
        kind=region.kind,
        labels=labels,
        categories=categories,
        descriptors=frozenset(descriptors),
        colours=colours,
        size=size,
        keyed=keyed,
    )


def keyed_value(key: str, value: str) -> str:
    """One attribute as a single descriptor, "floor=2", for phrases that name the key ("on floor 2")."""
    return f"{' '.join(phrase_words(key))}={value}"


def _listify(value: object) -> tuple[object, ...]:
    if value is None:
        return ()
    return tuple(value) if isinstance(value, tuple | list) else (value,)


class WorldIndex:
    """Look-up tables for grounding phrases against one world."""

    def __init__(self, world: World) -> None:
        self.world = world
        self.entries = tuple(_region_words(region) for region in world.places)
        self.by_id = {entry.id: entry for entry in self.entries}
        self.order = {entry.id: i for i, entry in enumerate(self.entries)}
        self.enterable = world.reachable() - world.forbidden
        self.rooms = frozenset(entry.id for entry in self.entries if entry.kind == "room")
        labels: dict[tuple[str, ...], list[str]] = defaultdict(list)
        parts: dict[tuple[str, ...], set[str]] = defaultdict(set)
        endings: dict[tuple[str, ...], set[str]] = defaultdict(set)
        descriptors: dict[str, set[str]] = defaultdict(set)
        for entry in self.entries:
            for label in entry.labels:
                labels[label].append(entry.id)
            for phrase in (*entry.labels, *entry.categories):
                for i in range(len(phrase)):
                    for j in range(i + 1, len(phrase) + 1):
                        parts[phrase[i:j]].add(entry.id)
                core = _core(phrase)
                for i in range(len(core)):
                    endings[core[i:]].add(entry.id)
            for word in entry.descriptors:
                descriptors[word].add(entry.id)
        self.labels = {key: tuple(dict.fromkeys(ids)) for key, ids in labels.items()}
        self.longest_label = max((len(label) for label in self.labels), default=0)
        self.parts = {key: frozenset(ids) for key, ids in parts.items()}
        self.endings = {key: frozenset(ids) for key, ids in endings.items()}
        for entry in self.entries:
            for word in entry.keyed:
                descriptors[word].add(entry.id)
        self.descriptors = {key: frozenset(ids) for key, ids in descriptors.items()}
        self.world_words = phrase_words(world.name)
        self.attribute_keys = frozenset(word.split("=")[0] for e in self.entries for word in e.keyed)
        self.head_words = frozenset(
            {_head_of(label) for label in (*self.labels, *(c for e in self.entries for c in e.categories))}
            | PLACE_NOUNS
        ) - {""}
        self.vocabulary = (
            frozenset(self.descriptors)
            | PLACE_NOUNS
            | COLOURS
            | frozenset(SIZE_WORD)
            | SHAPE_NOUNS
            | FAVOURITE_WORDS
            | HABIT_WORDS
        )
        self.compounds = {
            a + b: (a, b) for label in self.labels for a, b in pairwise(label) if a.isalpha() and b.isalpha()
        }
        self._typos = TypoCorrector(frozenset(self.descriptors) | (CLOSED_CLASS - COMMON_WORDS))
        self._known = TypoCorrector(self.vocabulary | NON_PLACE_NOUNS)

    def sort(self, ids: Iterable[str]) -> tuple[str, ...]:
        """Region ids in map order, without repeats."""
        return tuple(sorted(set(ids), key=self.order.__getitem__))

    def category(self, head: tuple[str, ...], alone: bool = False) -> frozenset[str]:
        """Regions a head noun phrase can denote.

        Those whose labels or type end with it ("room" names "meeting room A"), or contain it (see `_named`),
        else those of a synonym ("corridor" for a map's "hall"); for a generic noun every room
        as well, except a bare generic noun other than "room" that names rooms of this map ("the zone" with
        zones A and B).
        """
        found = self._named(head)
        if not found and len(head) == 1:
            found = frozenset().union(*(self._named((other,)) for other in SYNONYMS.get(head[0], ())))
        if len(head) == 1 and is_generic(head[0]) and not (alone and head[0] != "room" and found & self.rooms):
            found |= self.rooms
        return found

    def _named(self, head: tuple[str, ...]) -> frozenset[str]:
        """Regions whose labels end with `head`, unless most regions use it only as a modifier ("ward" in
        "ward A room 1"): then all that contain it, so the reference stays open."""
        ending, containing = self.endings.get(head, frozenset()), self.parts.get(head, frozenset())
        return ending if 2 * len(ending) >= len(containing) else containing

    def looks_misspelt(self, word: str) -> bool:
        """True when `word` is one edit from a word this map or the grammar knows ("rpom", "odrer"), unless
        it is a frequent English word in its own right ("roof")."""
        return word not in COMMON_WORDS and self._known.near(word)

    def is_head(self, word: str) -> bool:
        return word in self.head_words

    def canonical(self, tokens: list[Token]) -> list[Token]:
        """Tokens with glued conjunctions split ("roomand"), open/closed compounds matched ("bed room",
        "livingroom") and typos corrected ("kitchn"; four-letter words only before a place noun: "bule room")."""
        out: list[Token] = []
        i = 0
        tokens = [part for token in tokens for part in self._unglue(token)]
        while i < len(tokens):
            token = tokens[i]
            if i + 1 < len(tokens) and not tokens[i + 1].boundary_before:
                nxt = tokens[i + 1]
                joined = token.norm + nxt.norm
                if joined in self.vocabulary and joined not in STOP_WORDS and token.norm not in self.descriptors:
                    out.append(
                        replace(
                            token,
                            raw=token.raw + " " + nxt.raw,
                            norm=joined,
                            end=nxt.end,
                            plural=nxt.plural,
                            possessive=nxt.possessive,
                        )
                    )
                    i += 2
                    continue
            if token.norm in self.compounds and token.norm not in self.vocabulary:
                first, second = self.compounds[token.norm]
                out.extend((replace(token, norm=first, plural=False, possessive=False), replace(token, norm=second)))
            else:
                before_head = i + 1 < len(tokens) and self.is_head(tokens[i + 1].norm)
                out.append(self._corrected(token, MIN_TYPO_LENGTH - 1 if before_head else MIN_TYPO_LENGTH))
            i += 1
        return out

    def _unglue(self, token: Token) -> list[Token]:
        """ "roomand" -> "room", "and" when the first part is a word of this map."""
        for conjunction in _GLUED:
            stem = token.lower[: -len(conjunction)]
            if (
                token.lower.endswith(conjunction)
                and len(stem) >= 3
                and token.norm not in self.vocabulary
                and (stem in self.descriptors or stem in CLOSED_CLASS)
            ):
                cut = token.start + len(stem)
                return [
                    replace(
                        token,
                        raw=token.raw[: len(stem)],
                        lower=stem,
                        norm=stem,
                        end=cut,
                        plural=False,
                        possessive=False,
                    ),
                    replace(token, raw=token.raw[len(stem) :], lower=conjunction, norm=conjunction, start=cut),
                ]
        return [token]

    def _corrected(self, token: Token, min_length: int) -> Token:
        if token.lower in CLOSED_CLASS or token.norm in self.vocabulary:
            return token
        fixed = self._typos.correct(token.norm, min_length)
        if fixed is None:
            return token
        if fixed in CLOSED_CLASS:
            return replace(token, norm=fixed, lower=fixed, corrected=True)
        return replace(token, norm=fixed, corrected=True)


_CACHE: weakref.WeakKeyDictionary[World, WorldIndex] = weakref.WeakKeyDictionary()


def index_of(world: World) -> WorldIndex:
    """The (cached) index of `world`."""
    found = _CACHE.get(world)
    if found is None:
        found = _CACHE[world] = WorldIndex(world)
    return found
