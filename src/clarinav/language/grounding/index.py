"""The words of one map, indexed once per `World`: labels, category phrases and descriptive words per region.

Every region contributes its name, aliases and id (as words) as exact labels, every contiguous part of those
labels and of its `type` attribute as a category phrase ("meeting room" names both meeting rooms), and the
words of all labels and attribute values as descriptors a modifier can test ("big", "blue", "ana", "a").
The index is cached per World object (`world.derived.per_world`: worlds are immutable and compared by identity), so
grounding a sentence costs only dictionary look-ups.
"""

from __future__ import annotations

import re
from collections import defaultdict
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, replace
from itertools import pairwise

from clarinav.language.grounding.clippings import full_word
from clarinav.language.grounding.colours import COLOUR_NOUNS, COLOUR_SUFFIXES, SHADE_WORDS, colour_name, framed, joined_name, lab_of
from clarinav.language.grounding.kinds import said_words
from clarinav.language.grounding.spelling import MIN_TYPO_LENGTH, TypoCorrector
from clarinav.language.text import Token, phrase_words, tokenize
from clarinav.language.grounding.vocabulary import (
    CLOSED_CLASS,
    COLOURS,
    COMMON_WORDS,
    FAVOURITE_WORDS,
    GENERIC_PLACE_NOUNS,
    HABIT_WORDS,
    LEVEL_KEYS,
    LOWER_LEVEL_WORDS,
    NON_PLACE_NOUNS,
    ORDINALS,
    PLACE_NOUNS,
    SHAPE_NOUNS,
    SIZE_SYNONYMS,
    SIZE_WORD,
    SYNONYM_KINSHIP,
    STOP_WORDS,
    STREET_WORDS,
    SYNONYM_HEADS,
    SYNONYM_WORDS,
    SYNONYMS,
    UPPER_LEVEL_WORDS,
)
from clarinav.world import Place, World
from clarinav.world.derived import per_world

COLOUR_KEYS = ("color", "colour")
STEM = 4  # letters two words must share to be of one stem ("dent-ist", "dent-al")
COLOUR_WORDS = COLOUR_NOUNS | COLOUR_SUFFIXES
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


def _describes(word: str) -> bool:
    """True for a colour or size word that is no place noun."""
    return word not in PLACE_NOUNS and (word in SIZE_WORD or colour_name(word) is not None)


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
    shades: tuple[str, ...] = ()  # colour-table names of its colours, for perceptual distance
    name_words: frozenset[str] = frozenset()  # the words of its names and aliases (not of its id)

    @property
    def categories_words(self) -> frozenset[str]:
        return frozenset(word for category in self.categories for word in category)


# Abbreviations in place names and the words they stand for; "st" and "dr" first in a name are "saint" and
# "doctor" ("St. Olaf's Church", "Dr. Ng's office"), as they are after "and" or "at" ("St. Anne and St.
# Joachim"); elsewhere "street" and "drive" ("Stuart St").
_ABBREVIATED = {
    "ave": "avenue", "av": "avenue", "rd": "road", "blvd": "boulevard", "ln": "lane", "mt": "mount",
    "ctr": "center", "pkwy": "parkway", "hwy": "highway", "sq": "square", "ft": "fort", "bros": "brother",
    "bro": "brother", "univ": "university", "hosp": "hospital", "med": "medical", "natl": "national",
    "intl": "international", "apts": "apartment", "apt": "apartment", "pl": "place", "ct": "court",
    "hts": "height", "mkt": "market", "jct": "junction", "sta": "station", "bldg": "building", "ste": "suite",
    "sec": "section", "dept": "department", "rm": "room", "lvl": "level", "ofc": "office",
    "maint": "maintenance", "div": "division",
}
_FIRST_ABBREVIATED = {"st": "saint", "dr": "doctor"}
_LATER_ABBREVIATED = {"st": "street", "dr": "drive"}
_SPELLED_OUT = {full: short for short, full in (*_ABBREVIATED.items(), *_FIRST_ABBREVIATED.items(),
                                                 *_LATER_ABBREVIATED.items())}


def _spellings(words: tuple[str, ...]) -> tuple[tuple[str, ...], ...]:
    """Other ways to say a name: abbreviations spelled out ("Stuart St" -> stuart street, "St. Anne" -> saint
    anne) and full words abbreviated ("Mount Vernon Avenue" -> mt vernon ave)."""
    long = tuple(
        (_FIRST_ABBREVIATED if k == 0 or words[k - 1] in ("and", "at") else _LATER_ABBREVIATED).get(
            w, _ABBREVIATED.get(w, w))
        for k, w in enumerate(words)
    )
    short = tuple(_SPELLED_OUT.get(w, w) for w in words)
    return tuple(dict.fromkeys(v for v in (long, short) if v != words))


def _region_words(region: Place) -> RegionWords:
    written = [phrase_words(label) for label in region.labels]
    written += [phrase_words(label.replace("'", "").replace("’", "")) for label in region.labels]
    # "Salt & Pine" is also said "Salt and Pine", "Quay Rd @ Mill Ln" "Quay Rd at Mill Ln".
    joined = [phrase_words(label.replace("&", " and ").replace("@", " at "))
              for label in region.labels if "&" in label or "@" in label]
    named = [words for words in (*written, phrase_words(region.id), *joined) if words]
    said = [words for words in (*written, *joined) if words]  # its names, not its id
    for found in (named, said):
        found += [variant for words in found for variant in _spellings(words)]
        # "The Lofts at Mill Creek" is also "Lofts at Mill Creek": the text's "the" is read as a determiner.
        found += [words[1:] for words in found if len(words) > 2 and words[0] == "the"]
    labels = tuple(dict.fromkeys(named))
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
    shades = _shades(region)
    colours |= frozenset(shades)
    descriptors.update(shades)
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
        shades=shades,
        name_words=frozenset(word for words in said for word in words),
    )


def _shades(region: Place) -> tuple[str, ...]:
    """The colour-table names of a region's colour attributes ("navy blue" -> "navyblue"; a "#rrggbb" value
    as itself) and of colour words in its names ("Emerald Lounge" -> "emerald")."""
    found: list[str] = []
    for key in COLOUR_KEYS:
        for value in _listify(region.attributes.get(key)):
            text = str(value).strip().lower()
            words = tuple(text.replace("-", " ").split())
            name = text if lab_of(text) and text.startswith("#") else joined_name(words) or (
                colour_name(words[0], framed=True) if len(words) == 1 else None)
            if name is None:
                name = next((n for n in (colour_name(w, framed=True) for w in reversed(words)) if n), None)
            if name is not None:
                found.append(name)
    for label in region.labels:
        found.extend(n for n in (colour_name(w) for w in phrase_words(label)) if n)
    return tuple(dict.fromkeys(found))


def _label_breaks(world: World) -> tuple[dict[tuple[str, ...], frozenset[int]], frozenset[str]]:
    """Word positions where a label itself has punctuation ("Seabreeze Suites - Harbourside - Conv. Ctr."), so
    the same punctuation in the text does not cut the name short; and the plural words labels hold as written
    ("The Commons", "Five Guys", "Restrooms - North Wing"), which said so name that place, not several."""
    breaks: dict[tuple[str, ...], set[int]] = defaultdict(set)
    plurals: set[str] = set()
    for region in world.places:
        for label in region.labels:
            tokens = tokenize(label.replace("_", " "))
            breaks[tuple(t.norm for t in tokens)].update(k for k, t in enumerate(tokens) if t.boundary_before)
            plurals.update(t.lower for t in tokens if t.plural)
    return {words: frozenset(positions) for words, positions in breaks.items() if positions}, frozenset(plurals)


_NOT_INITIALLED = frozenset({"of", "the", "and", "for", "at", "in", "on", "a", "an"})


def _initials(world: World, world_words: tuple[str, ...], words: frozenset[str]) -> dict[str, tuple[str, ...]]:
    """Initials that stand for a name, said in capitals: "MFA" for "Museum of Fine Arts Fairmont" (the map's
    own name left out), "OSHC" for "Okafor Student Health Center"; of the whole name and of its first part
    ("Fairmont Public Library - Main Branch" -> FPL), three to five letters, never a word the map or the
    grammar has; and of the words before a place noun that ends the name, from two letters ("QC" for "Quality
    Control Lab", "PT" for "Physical Therapy Gym")."""
    found: dict[str, list[str]] = defaultdict(list)
    for region in world.places:
        for label in region.labels:
            first = re.split(r"\s[-–]\s|[,(#@/]", label)[0]
            for part in dict.fromkeys((label, first)):
                said = [w for w in re.findall(r"[A-Za-z0-9]+(?:['’][A-Za-z]+)?", part) if w.lower() not in _NOT_INITIALLED]
                kinds = [(kept, 3) for kept in (said, [w for w in said if w.lower() not in world_words])]
                if len(said) >= 3 and said[-1].lower() in PLACE_NOUNS:  # "QC" for "Quality Control Lab"
                    kinds.append((said[:-1], 2))
                for kept, shortest in kinds:
                    letters = "".join(w if w.isupper() else w[0] for w in kept).lower()
                    if shortest <= len(letters) <= 5 and letters not in words and letters not in CLOSED_CLASS and letters.isalpha():
                        found[letters].append(region.id)
    return {letters: tuple(dict.fromkeys(ids)) for letters, ids in found.items()}


def _numbered(entries: Iterable[RegionWords]) -> dict[tuple[str, ...], frozenset[str]]:
    """Every part of a label whose other words are only numbers, letters or ordinals ("restroom" of "restroom 2"
    and of "second restroom"), with the regions so labelled: a plain name said beside such siblings is one of a
    series. Built once per map, so a definite mention costs one look-up."""
    found: dict[tuple[str, ...], set[str]] = defaultdict(set)
    for entry in entries:
        for label in entry.labels:
            for i in range(len(label)):
                for j in range(i + 1, len(label) + 1):
                    part = label[i:j]
                    if len(part) < len(label) and all(
                        w in ORDINALS or is_designator(w) for w in _without(label, part)
                    ):
                        found[part].add(entry.id)
    return {part: frozenset(ids) for part, ids in found.items()}


def _without(label: tuple[str, ...], part: tuple[str, ...]) -> tuple[str, ...]:
    """`label` without the first occurrence of `part`."""
    k = next(k for k in range(len(label) - len(part) + 1) if label[k : k + len(part)] == part)
    return (*label[:k], *label[k + len(part):])


def _storeys(entries: Iterable[RegionWords]) -> tuple[str, str] | None:
    """The keyed descriptors of the lowest and highest storey, when the map has two storeys or more."""
    for key in LEVEL_KEYS:
        values = sorted({int(w.split("=")[1]) for e in entries for w in e.keyed
                         if w.split("=")[0] == key and w.split("=")[1].isdigit()})
        if len(values) >= 2:
            return keyed_value(key, str(values[0])), keyed_value(key, str(values[-1]))
    return None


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
        # Every word of a region's names and aliases (not its id), in all their spellings: a short form's
        # words read as a set.
        self.name_words = {entry.id: entry.name_words for entry in self.entries}
        # "OR" for the operating room: an all-capital alias that is also an English word is only that alias
        # when written in capitals ("sooner or later" names no place).
        self.acronyms = frozenset(
            phrase_words(label) for region in world.places for label in region.labels
            if label.isupper() and len(label) > 1 and phrase_words(label) and phrase_words(label)[0] in STOP_WORDS
        )
        for initials, owners in _initials(world, phrase_words(world.name), frozenset(descriptors)).items():
            self.labels.setdefault((initials,), owners)
            self.acronyms |= {(initials,)}
        self.label_breaks, self.plural_names = _label_breaks(world)
        stems: dict[str, set[str]] = defaultdict(set)
        for words in self.name_words.values():
            for word in words:
                if len(word) >= STEM and word.isalpha() and word not in CLOSED_CLASS and word not in STREET_WORDS:
                    stems[word[:STEM]].add(word)
        self._stems = {key: tuple(sorted(found)) for key, found in stems.items()}
        self.longest_label = max((len(label) for label in self.labels), default=0)
        self.parts = {key: frozenset(ids) for key, ids in parts.items()}
        self.endings = {key: frozenset(ids) for key, ids in endings.items()}
        for entry in self.entries:
            for word in entry.keyed:
                descriptors[word].add(entry.id)
        self.descriptors = {key: frozenset(ids) for key, ids in descriptors.items()}
        self.world_words = phrase_words(world.name)
        self.attribute_keys = frozenset(word.split("=")[0] for e in self.entries for word in e.keyed)
        self._levels = _storeys(self.entries)
        self.numbered = _numbered(self.entries)
        # An id whose last word is one of its region's attribute values ("office_ana", "bath_teal") does not make
        # that word a noun, nor does a colour or size word last in a name: "Ana's reception" and "the teal
        # one" are a head with a modifier, not places called "ana" or "teal".
        said = {words for region in world.places for label in region.labels if (words := phrase_words(label))}
        valued = {
            words for region in world.places
            if (words := phrase_words(region.id)) not in said
            and words[-1:] and words[-1] in {w for v in region.attributes.values() for w in _attribute_words(v)}
        }
        self.head_words = frozenset(
            {head for label in (*self.labels, *(c for e in self.entries for c in e.categories))
             if label not in valued and (head := _head_of(label)) and not _describes(head)}
            | PLACE_NOUNS
            | SYNONYM_HEADS
        )
        self.type_heads = frozenset(c[-1] for e in self.entries for c in e.categories if c)
        self.vocabulary = (
            frozenset(self.descriptors)
            | PLACE_NOUNS
            | COLOURS
            | frozenset(SIZE_WORD)
            | SHAPE_NOUNS
            | FAVOURITE_WORDS
            | HABIT_WORDS
            | SYNONYM_WORDS
            | UPPER_LEVEL_WORDS
            | LOWER_LEVEL_WORDS
            | (frozenset(LEVEL_KEYS) & self.attribute_keys)
        )
        self.compounds = {
            a + b: (a, b) for label in self.labels for a, b in pairwise(label)
            if a.isalpha() and b.isalpha() and len(a) > 1 and len(b) > 1  # "children s wing" is no "swing"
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
        others = SYNONYMS.get(head, frozenset())
        for kinship in sorted({SYNONYM_KINSHIP[head, other] for other in others}, reverse=True):
            if found:  # "home office": the study before a room called "den" (a study or a living room)
                break
            found = frozenset().union(*(self._named(o) for o in others if SYNONYM_KINSHIP[head, o] == kinship))
        if len(head) == 1 and is_generic(head[0]) and not (alone and head[0] != "room" and found & self.rooms):
            found |= self.rooms
        return found

    def distinctive(self, word: str, common: bool = False) -> bool:
        """True when `word` names one region only and says something on its own ("olaf", "ruthie", "1887"),
        unlike grammar, generic nouns, colours, sizes and common words; with `common`, a common English word
        too ("Sisters" for "Sisters Bakery", when the text capitalises it)."""
        owners = self.descriptors.get(word, frozenset())
        return (
            len(owners) == 1
            and (len(word) >= 3 or word.isdigit())
            and (word not in CLOSED_CLASS or (common and word in COMMON_WORDS and word not in STOP_WORDS))
            and word not in NON_PLACE_NOUNS
            and word not in GENERIC_PLACE_NOUNS
            and word not in COLOURS
            and word not in self.world_words
        )

    def level(self, word: str) -> str | None:
        """The storey a word names on this map as a keyed descriptor ("upstairs" -> "floor=2" on a map whose
        rooms are on floors 1 and 2), or None when the map records no storeys or the word names none."""
        if self._levels is None:
            return None
        if word in UPPER_LEVEL_WORDS:
            return self._levels[1]
        if word in LOWER_LEVEL_WORDS:
            return self._levels[0]
        return None

    def levels(self, words: Sequence[str]) -> tuple[str, ...]:
        """`words` with storey words read as the storey ("ground floor" -> "floor=1", "upstairs" -> "floor=2",
        "second floor" -> "floor=2"); "floor" after such a word goes with it."""
        out: list[str] = []
        k = 0
        while k < len(words):
            found = self.level(words[k])
            following = words[k + 1] if k + 1 < len(words) else ""
            if words[k] in ORDINALS and following in LEVEL_KEYS and following in self.attribute_keys:
                found = keyed_value(following, str(ORDINALS[words[k]]))
            if found is None:
                out.append(words[k])
                k += 1
                continue
            out.append(found)
            k += 1 + (k + 1 < len(words) and words[k + 1] in LEVEL_KEYS)
        return tuple(out)

    def name_word(self, word: str) -> bool:
        """True when `word` is a proper-name part of a few regions' names ("peet" in "Peet's Coffee @ Elm St" and
        "Peet's Coffee @ Oak Ave"): what `distinctive` asks, except that several regions may share it."""
        owners = self.descriptors.get(word, frozenset())
        return (
            0 < len(owners) <= max(2, len(self.entries) // 3)
            and len(word) >= 3
            and not word.isdigit()
            and word not in CLOSED_CLASS
            and word not in NON_PLACE_NOUNS
            and word not in GENERIC_PLACE_NOUNS
            and word not in PLACE_NOUNS
            and word not in COLOURS
            and word not in self.world_words
            and not any(word in self.by_id[r].categories_words for r in owners)
        )

    def kin(self, word: str) -> frozenset[str]:
        """Regions with a name word of the same stem as `word`, a word the map does not have ("dentist" for
        "Dr. Patel's Family Dental", "baker" for "Sisters Bakery"): the two share their first `STEM` letters or
        more, and at most two letters of the shorter word are left over. A guess, so only ever asked about."""
        if len(word) < STEM or word in self.descriptors or not word.isalpha():
            return frozenset()
        found: set[str] = set()
        for other in self._stems.get(word[:STEM], ()):
            shared = next((k for k, (a, b) in enumerate(zip(word, other)) if a != b), min(len(word), len(other)))
            if shared >= min(len(word), len(other)) - 2:
                found |= self.descriptors[other]
        return frozenset(found)

    def proper_word(self, word: str) -> bool:
        """True when `word` is a word of a few regions' names that says which place, not what kind ("verizon",
        "navy" in "Old Navy" on a map that records no colours), so it cannot be ignored as a modifier."""
        owners = self.descriptors.get(word, frozenset())
        return (
            0 < len(owners) <= max(2, len(self.entries) // 3)
            and any(word in self.name_words[r] for r in owners)
            and word not in CLOSED_CLASS
            and word not in PLACE_NOUNS
            and not is_generic(word)
            and not any(word in self.by_id[r].categories_words for r in owners)
        )

    def names(self, head: tuple[str, ...]) -> bool:
        """True when the map's own labels or types use `head` (not only a synonym of it)."""
        return bool(self._named(head))

    def _named(self, head: tuple[str, ...]) -> frozenset[str]:
        """Regions whose labels end with `head`, unless most regions use it only as a modifier ("ward" in
        "ward A room 1"): then all that contain it, so the reference stays open."""
        ending, containing = self.endings.get(head, frozenset()), self.parts.get(head, frozenset())
        return ending if 2 * len(ending) >= len(containing) else containing

    def looks_misspelt(self, word: str) -> bool:
        """True when `word` is one edit from a word this map or the grammar knows ("rpom", "odrer"), unless
        it is a frequent English word in its own right ("roof")."""
        return word not in COMMON_WORDS and word not in said_words() and self._known.near(word)

    def respelt(self, word: str) -> str | None:
        """The one map or grammar word that `word` is a typo of, however short ("rom", "riom", "dek" in a
        place position), a place noun first ("rom" is "room", not "from"); None when there is none or several."""
        near = self._typos.nearest(word, MIN_TYPO_LENGTH - 2)
        heads = [w for w in near if self.is_head(w)]
        found = heads or near
        return found[0] if len(found) == 1 else None

    def is_head(self, word: str) -> bool:
        return word in self.head_words

    def canonical(self, tokens: list[Token]) -> list[Token]:
        """Tokens with glued conjunctions split ("roomand"), open/closed compounds matched ("bed room",
        "livingroom") and typos corrected ("kitchn"; four-letter words only before a place noun: "bule room")."""
        out: list[Token] = []
        i = 0
        tokens = self._colours([part for token in tokens for part in self._unglue(token)])
        while i < len(tokens):
            token = tokens[i]
            if i + 1 < len(tokens) and not tokens[i + 1].boundary_before:
                nxt = tokens[i + 1]
                joined = token.norm + nxt.norm
                if (
                    joined in self.vocabulary and joined not in STOP_WORDS and token.norm not in self.descriptors
                    and token.norm not in STOP_WORDS and len(nxt.norm) > 1  # "to P.S. 41" is not "top"
                ):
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

    def _colours(self, tokens: list[Token]) -> list[Token]:
        """Colour phrases as one token: "light pink" -> "lightpink", "green-toned" -> "green", "sand-coloured"
        -> "sand-colored" (a word that is a colour only in such a frame keeps the frame in its form); a shade
        word before a colour that the table does not name with it ("deep scarlet", "dark navy blue") is part of
        that colour's phrase and leaves the colour as it is."""
        tokens = self._shaded(tokens)
        out: list[Token] = []
        i = 0
        while i < len(tokens):
            token = tokens[i]
            for length in (3, 2):
                span = tokens[i : i + length]
                if len(span) < length or any(t.boundary_before for t in span[1:]):
                    continue
                name = joined_name(tuple(t.lower for t in span))
                if name is not None and tuple(t.norm for t in span) not in self.parts:
                    token = replace(token, raw=" ".join(t.raw for t in span), norm=name, end=span[-1].end,
                                    plural=False, possessive=span[-1].possessive)
                    i += length - 1
                    break
            following = tokens[i + 1] if i + 1 < len(tokens) else None
            if (
                following is not None
                and not following.boundary_before
                and following.lower in COLOUR_SUFFIXES
                and following.start - token.end <= 1
                and colour_name(token.norm, framed=True) is not None
            ):
                name = colour_name(token.norm, framed=True)
                norm = token.norm if colour_name(token.norm) else framed(str(name))
                token = replace(token, raw=token.raw + "-" + following.raw, norm=norm, end=following.end)
                i += 1
            out.append(token)
            i += 1
        return out

    def _shaded(self, tokens: list[Token]) -> list[Token]:
        out: list[Token] = []
        for k, token in enumerate(tokens):
            if out and out[-1].lower in SHADE_WORDS and not token.boundary_before and colour_name(
                    token.norm, framed=True) is not None and joined_name((out[-1].lower, token.lower)) is None and (
                    out[-1].norm not in self.descriptors):
                modifier = out.pop()
                token = replace(token, raw=modifier.raw + " " + token.raw, start=modifier.start)
            out.append(token)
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
        full = full_word(token.norm, token.raw, self.descriptors)
        if full is not None:  # "chem" for Chemistry, "peds" for Pediatrics: a clipping, not a typo
            return replace(token, norm=full, plural=False)
        if (
            token.lower in CLOSED_CLASS
            or token.norm in self.vocabulary
            or token.norm in COLOUR_WORDS
            or colour_name(token.norm, framed=True)
            or token.norm in said_words()  # "the shoe store", "the info desk": words of the kind lexicon
        ):
            return token
        fixed = self._typos.correct(token.norm, min_length)
        if fixed is None:
            return token
        if fixed in self.descriptors and (token.norm in NON_PLACE_NOUNS or token.norm in COMMON_WORDS):
            return token  # "any order works" is no "Customs & Border ...": an English word, not a misspelt name
        if fixed in STOP_WORDS and len(token.norm) < MIN_TYPO_LENGTH:
            return token  # "the band room" is no "the and room": a short word before a place noun describes it
        if fixed in CLOSED_CLASS:
            return replace(token, norm=fixed, lower=fixed, corrected=True)
        return replace(token, norm=fixed, corrected=True)


@per_world
def index_of(world: World) -> WorldIndex:
    """The (cached) index of `world`."""
    return WorldIndex(world)
