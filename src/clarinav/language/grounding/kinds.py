"""Places named by their kind or function: "the hotel" for "Holiday Inn Express & Suites - Airport Rd.".

People name a place by what it is ("the hotel", "the bank", "the burger place", "the dorm", "security") while
maps from mapping services give proper names that do not say it ("Wells Fargo ATM", "Five Guys", "Pemberton
Hall (Residence Hall)"). The grounding rules of `matching` only see the map's own words, so such a phrase was
an unknown place, or worse, a confident wrong one ("the grocery store" was the only store: The UPS Store).

A kind lexicon, shipped as data (`kinds.yaml`), says what people call each kind of place and which words of
a name signal it: inn / suites / Marriott -> hotel, ATM / credit union / bank brands -> bank, "Residence
Hall" -> dorm. A phrase that ends with what people call a kind ("the airport hotel", "the rental car
center", "the pizza place") names the places whose names, aliases or `type` carry a signal of that kind or
of a narrower one (a burger restaurant is a restaurant). The decision (`matching.by_kind`, a reading
step beside the map's own rules, so this module stays below the phrase reader that uses it) is three-way:
- **ground** when exactly one place carries a strong signal and the modifiers fit it;
- **ask** when several places fit ("Do you mean ... or ...?"), or only a weak hint fits (a "Commons" may be
  a dining hall), or a modifier says something the map does not record;
- **unknown** when the lexicon knows the kind and nothing on the map carries it. A phrase the map's own
  rules read confidently by ignoring the kind word ("the grocery store" read as "the store") is asked
  about instead of grounded.
The map's own reading wins when the map itself names the kind ("the bank" for "PNC Bank" stays grounded),
unless the lexicon finds more places of that kind, when the robot asks.

Why a lexicon and not MiniLM alone (measured with benchmarks/kinds.py, docs/grounding.md): all-MiniLM-L6-v2
is a sentence model whose cosine between a kind noun and a brand name is low and flat ("the bank" vs "Wells
Fargo ATM"), so on data/referring/kinds*.jsonl it grounds far fewer phrases at any threshold that grounds none
wrong; the lexicon names brands and name words directly. WordNet (through nltk or wn) knows common nouns (inn
is a hotel) but no brands, and its data is a separate download, so it was not used. MiniLM stays the last
resort for phrases the lexicon does not know (`synonyms.similar`, asked about only).
"""

from __future__ import annotations

import re
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from functools import lru_cache
from importlib.resources import files

import yaml

from clarinav.language.text import Token, phrase_words
from clarinav.language.grounding.vocabulary import COMMON_WORDS, NON_PLACE_NOUNS, STOP_WORDS
from clarinav.world import World
from clarinav.world.derived import per_world

KIND_KEYS = ("type", "category", "kind", "function", "use", "amenity", "shop")
# Heads that only say "a business" ("the sneaker store"): the word before says the kind.
BUSINESS_HEADS = frozenset({"place", "spot", "joint", "shop", "store", "stand", "counter"})
# A place noun that may follow what a kind is called without changing it: "the pizza place", "the dentist
# office", "the cancer center".
LOOSE_TAILS = BUSINESS_HEADS | {"office", "building", "center", "centre", "department", "room", "area"}
MAX_KIND_WORDS = 4
BRAND = "brand "  # the key of a brand's own kind: "brand mcdonald's"
_MIN_SIGNAL = 3  # a one-word name signal of fewer letters ("bp", "er") says too little on its own


@dataclass(frozen=True)
class Kind:
    """One kind of place: what people call it, the name words that signal it, the kinds it is one of."""

    key: str
    say: frozenset[tuple[str, ...]]
    names: frozenset[tuple[str, ...]]
    weak: frozenset[tuple[str, ...]]
    broader: tuple[str, ...]


def _words(item: object) -> tuple[str, ...]:
    return phrase_words(str(item))


def _phrases(items: Iterable[object], short: bool = False) -> frozenset[tuple[str, ...]]:
    """Normalised phrases; one word of fewer than `_MIN_SIGNAL` letters only when `short` (what people say:
    "ER", "PT", kept for upper-case use, `kind_noun_end`). "l and d" is also ("l", "d"): "&" leaves no word."""
    found: set[tuple[str, ...]] = set()
    for item in items:
        words = _words(item)
        if "and" in words and len(words) > 2:
            found.add(tuple(w for w in words if w != "and"))
        found.add(words)
    return frozenset(w for w in found if w and (len(w) > 1 or len(w[0]) >= _MIN_SIGNAL or (short and w[0].isalpha())))


_LOADER = getattr(yaml, "CSafeLoader", yaml.SafeLoader)  # libyaml: the brand list parses in milliseconds


def _resource(name: str) -> dict:
    return yaml.load(files("clarinav.language.grounding").joinpath(name).read_text(encoding="utf-8"), _LOADER) or {}


def _brand_entries(raw: dict) -> list[tuple[str, str, tuple[str, ...], tuple[str, ...], tuple[str, ...]]]:
    """(kind, brand, its other spellings, nicknames, kinds it only hints at) per entry of `brands.yaml`."""
    out = []
    for kind, entries in raw.items():
        for entry in entries or ():
            if isinstance(entry, str | int):
                out.append((kind, str(entry), (), (), ()))
                continue
            if not isinstance(entry, dict) or "brand" not in entry:
                raise ValueError(f"brands.yaml: kind {kind!r}: an entry must be a name or have 'brand': {entry!r}")
            out.append((kind, str(entry["brand"]), tuple(entry.get("spelled", ())), tuple(entry.get("aka", ())),
                        tuple(entry.get("also", ()))))
    return out


@lru_cache(maxsize=1)
def lexicon() -> dict[str, Kind]:
    """The kinds of `kinds.yaml` with the brands of `brands.yaml` folded in: a brand's names are strong
    signals of its kinds and hints of its `also` kinds (a supermarket with a pharmacy is asked about as "the
    pharmacy"); a brand with nicknames is a kind of its own, narrower than its kinds, that people say by them
    ("Mickey D's", "the golden arches")."""
    raw = _resource("kinds.yaml")
    names = {key: set(_phrases(entry.get("names", ()))) for key, entry in raw.items()}
    weak = {key: set(_phrases(entry.get("weak", ()))) for key, entry in raw.items()}
    brands: dict[str, tuple[set[str], set[str], set[str]]] = {}  # brand -> spellings, nicknames, kinds
    for kind, brand, spelled, aka, also in _brand_entries(_resource("brands.yaml")):
        for key in (kind, *also):
            if key not in raw:
                raise ValueError(f"brands.yaml: {brand!r}: kind {key!r} is not defined in kinds.yaml")
        signals = _phrases((brand, *spelled), short=True)  # a brand of two letters is one: "BP", "EE"
        names[kind] |= signals
        for key in also:
            weak[key] |= signals
        found = brands.setdefault(brand, (set(), set(), set()))
        found[0].update((brand, *spelled))
        found[1].update(aka)
        found[2].add(kind)
    kinds = {
        key: Kind(key=key, say=_phrases((key, *entry.get("say", ())), short=True), names=frozenset(names[key]),
                  weak=frozenset(weak[key] - names[key]), broader=tuple(entry.get("broader", ())))
        for key, entry in raw.items()
    }
    for brand, (spelled, aka, of) in brands.items():
        if aka:
            kinds[BRAND + brand] = Kind(key=BRAND + brand, say=_phrases(aka, short=True),
                                           names=_phrases(spelled, short=True), weak=frozenset(),
                                           broader=tuple(sorted(of)))
    unknown = {b for kind in kinds.values() for b in kind.broader} - set(kinds)
    if unknown:
        raise ValueError(f"kinds.yaml: broader kinds that are not defined: {sorted(unknown)}")
    return kinds


@lru_cache(maxsize=1)
def _said() -> dict[tuple[str, ...], frozenset[str]]:
    """What people say -> the kinds it may mean ("lounge" is an airport lounge or a break room)."""
    table: dict[tuple[str, ...], set[str]] = {}
    for kind in lexicon().values():
        for words in kind.say:
            table.setdefault(words, set()).add(kind.key)
    return {words: frozenset(keys) for words, keys in table.items()}


@lru_cache(maxsize=1)
def said_words() -> frozenset[str]:
    """Every word of what people call a kind: English words, never typos of a map word ("shoe", "info")."""
    return frozenset(word for words in _said() for word in words)


# Words that say a kind but are verbs or everyday words when said without a determiner: "go to stop",
# "remember to check", "go to bed", "to park".
NOT_BARE = frozenset({"stop", "park", "exit", "check", "lift", "post", "train", "shop", "store", "stage", "dock",
                       "claim", "court", "field", "market", "house", "lodge", "rest", "wait", "play", "work", "bus",
                       "gas", "food", "rec", "info", "information", "lot", "bar", "pub", "green", "common",
                       "square", "plaza", "gate", "stand", "cart", "booth", "branch", "plant", "mill", "assembly",
                       "unit", "ward", "emergency", "surgery", "doctor", "office", "admin", "lobby", "flat",
                       "residence", "housing", "union", "garden", "gardens", "boat", "cab", "taxi", "stairs",
                       "entry", "screening", "dining", "storage", "receiving", "uber",
                       "lyft", "sleep", "bed", "home", "school", "class", "lunch", "dinner", "breakfast", "brunch",
                       "coffee", "movies", "pictures", "gallery", "print", "printer", "wc", "ladies", "gents",
                       "mess", "stores", "works", "fab", "cafe", "bank", "reception"})


# One word that names a kind but, alone, is more often a thing or a notion: "grab a coffee", "a checkpoint".
_THINGS = COMMON_WORDS | NON_PLACE_NOUNS


# Words after which a bare kind noun is the next item of a list or a sequence: "the atrium and radiology",
# "After that, baggage claim."
_LIST_WORDS = frozenset({"and", "or", "nor", "then"})
_SEQUENCE_WORDS = frozenset({"that", "then", "next", "first", "finally", "lastly", "afterwards", "afterward", "last"})


def listed(tokens: Sequence[Token], i: int) -> bool:
    """Whether a bare word at i comes where a list or a sequence puts its next place."""
    if i == 0:
        return False
    before = tokens[i - 1].lower
    return (before in _LIST_WORDS and not tokens[i].boundary_before) or (
        before in _SEQUENCE_WORDS and tokens[i].boundary_before)


def kind_noun_end(tokens: Sequence[Token], j: int, determined: bool = False) -> int:
    """End of the run of words from j that ends with what people call a kind ("security", "baggage claim";
    after a determiner also with words before it: "the freshman dorm"); j when none. Without a determiner a
    single word that is also a verb or an everyday word ("stop", "park", "bed") is no place."""
    table = _said()
    run: list[Token] = []
    for token in tokens[j : j + MAX_KIND_WORDS]:
        if (run and token.boundary_before) or not token.raw.isalpha() or (
                token.lower in STOP_WORDS and not (len(token.raw) > 1 and token.raw.isupper())):  # "the OR"
            break
        run.append(token)
    for length in range(len(run), 0, -1):
        words = tuple(t.norm for t in run[:length])
        for k in range(len(words) if determined else 1):
            said = words[k:]
            if len(said) == 1 and len(said[0]) < _MIN_SIGNAL and not run[k].raw.isupper() and not (
                    determined and said[0] not in STOP_WORDS):
                continue  # "er", "or" are words; "the ER", "the er", "the OR", "PT" are places
            if len(said) == 1 and not run[k].raw[:1].isupper() and all(
                    key.startswith(BRAND) for key in table.get(said, ())):
                continue  # a brand's one-word nickname is a name: "Spoons", "Timmies", not "the spoons"
            if said in table and (len(said) > 1 or (said[0] not in _THINGS and (determined or said[0] not in NOT_BARE))):
                return j + length
            tail = said[:-1]
            if determined and len(said) > 1 and said[-1] in LOOSE_TAILS and tail in table:
                return j + length
    return j


@lru_cache(maxsize=None)
def narrower(key: str) -> frozenset[str]:
    """`key` and every kind that is one of it, directly or not (restaurant -> burger, pizza, ...)."""
    kinds = lexicon()
    found, todo = {key}, [key]
    while todo:
        current = todo.pop()
        for kind in kinds.values():
            if current in kind.broader and kind.key not in found:
                found.add(kind.key)
                todo.append(kind.key)
    return frozenset(found)


@dataclass(frozen=True)
class KindPhrase:
    """A phrase read as naming a kind: the kinds it may mean, the words that say it, the modifiers before."""

    kinds: frozenset[str]
    said: tuple[str, ...]
    modifiers: tuple[str, ...]
    loose: bool = False  # a loose head follows the kind ("the pizza place", "the museum shop")


def kind_phrase(words: Sequence[str], swap: bool = True) -> KindPhrase | None:
    """The longest final part of `words` that says a kind ("airport hotel" -> hotel, modifier "airport";
    "burger place" -> burger), or None. A loose head after a kind ("the dentist office", "the pizza place")
    is that kind, not the kind of the head alone (an office)."""
    table = _said()
    body = tuple(words)
    found = [KindPhrase(kinds=table[tail[k:]], said=body[k:], modifiers=tail[:k], loose=tail != body)
             for tail in (body, body[:-1] if len(body) > 1 and body[-1] in LOOSE_TAILS else ())
             for k in range(len(tail)) if tail[k:] in table][:2]  # the longest said part of each reading
    if len(found) == 2 and len(found[0].said) == 1 and found[0].said[0] in LOOSE_TAILS:
        return found[1]
    best = found[0] if found else None
    if swap and len(body) > 1 and body[-1] in BUSINESS_HEADS and (best is None or best.said == body[-1:]):
        for head in sorted(BUSINESS_HEADS - {body[-1]}):  # "the donut place" is what "donut shop" says
            other = kind_phrase((*body[:-1], head), swap=False)
            if other is not None and len(other.said) > 1:
                return other
    return best


@dataclass(frozen=True)
class Evidence:
    """Per region, the kinds its names, aliases or type signal: strongly, or only as a hint."""

    strong: dict[str, frozenset[str]]
    weak: dict[str, frozenset[str]]


_STREETS = frozenset({"st", "street", "ave", "avenue", "av", "rd", "road", "blvd", "boulevard", "ln", "lane", "dr",
                      "drive", "pkwy", "parkway", "hwy", "highway"})  # not "court", "square": a "Food Court"
_PART_BREAK = re.compile(r"\s[-–—|]\s|[,()#@/:;]")


def _parts(label: str) -> tuple[tuple[str, ...], ...]:
    """The parts of a name between its separators ("Hertz Car Rental, Terminal B" -> hertz car rental,
    terminal b), later parts that are street addresses left out ("Walgreens - Lake Ave."); the first part
    stays ("Courtyard by Marriott Dayton Street" is a hotel)."""
    found = []
    for part in _PART_BREAK.split(label):
        for variant in dict.fromkeys((part, part.replace("&", " and "), part.replace("'", ""))):
            words = phrase_words(variant)
            if words and not (found and len(words) > 1 and words[-1] in _STREETS):
                found.append(words)
    return tuple(found)


@lru_cache(maxsize=1)
def _signal_index() -> dict[str, tuple[tuple[tuple[str, ...], frozenset[str], frozenset[str]], ...]]:
    """First word -> (signal, kinds it is a name signal of, kinds it hints at), longest signal first: a name
    is read once, left to right, so a lexicon of many brands costs a few dictionary look-ups per word."""
    table: dict[tuple[str, ...], tuple[set[str], set[str]]] = {}
    for kind in lexicon().values():
        for field, slot in (("names", 0), ("weak", 1)):
            for signal in getattr(kind, field):
                table.setdefault(signal, (set(), set()))[slot].add(kind.key)
    by_first: dict[str, list[tuple[tuple[str, ...], frozenset[str], frozenset[str]]]] = {}
    for signal, (strong, weak) in table.items():
        by_first.setdefault(signal[0], []).append((signal, frozenset(strong), frozenset(weak)))
    return {w: tuple(sorted(items, key=lambda item: -len(item[0]))) for w, items in by_first.items()}


@lru_cache(maxsize=1)
def _type_index() -> dict[tuple[str, ...], frozenset[str]]:
    """A `type` value -> the kinds it says or names."""
    table: dict[tuple[str, ...], set[str]] = {}
    for kind in lexicon().values():
        for words in kind.say | kind.names:
            table.setdefault(words, set()).add(kind.key)
    return {words: frozenset(keys) for words, keys in table.items()}


def _signalled(parts: Sequence[tuple[str, ...]]) -> tuple[set[str], set[str]]:
    """(kinds the parts' words name, kinds they hint at). The longest signal at a word wins and its words are
    not read again: "Hilton Garden Inn" is a hotel brand, not a garden; "Car Park" is no park."""
    index = _signal_index()
    strong: set[str] = set()
    weak: set[str] = set()
    for words in parts:
        i = 0
        while i < len(words):
            step = 1
            for signal, named, hinted in index.get(words[i], ()):
                if words[i : i + len(signal)] == signal:
                    strong |= named
                    weak |= hinted
                    step = len(signal)
                    break
            i += step
    return strong, weak


def _evidence(world: World) -> Evidence:
    """A name's first part says what the place is ("Hertz Car Rental"); a later part is where it is
    ("Terminal B", "(Food Court)"), so its signals are only hints, unless the first part signals nothing
    ("Pemberton Hall (Residence Hall)"). A `type` (or category, kind, function, use) value is a strong signal."""
    types_of = _type_index()
    strong: dict[str, frozenset[str]] = {}
    weak: dict[str, frozenset[str]] = {}
    for region in world.places:
        split = [_parts(label) for label in region.labels]
        heads = [parts[0] for parts in split if parts]
        rest = [part for parts in split for part in parts[1:]]
        types = [phrase_words(str(v)) for key in KIND_KEYS for v in _listify(region.attributes.get(key))]
        found, head_hints = _signalled(heads)
        found |= {k for t in types if t for k in types_of.get(t, ())}
        later, rest_hints = _signalled(rest)
        if not found:
            found, later = later, set()
        hinted = (later | head_hints | rest_hints) - found
        strong[region.id] = frozenset(found)
        weak[region.id] = frozenset(hinted)
    return Evidence(strong=strong, weak=weak)


def _listify(value: object) -> tuple[object, ...]:
    if value is None:
        return ()
    return tuple(value) if isinstance(value, tuple | list) else (value,)


@per_world
def evidence(world: World) -> Evidence:
    """The kind evidence of `world`'s regions, computed once per world."""
    return _evidence(world)


@dataclass(frozen=True)
class KindMatch:
    """The places of a map a kind phrase may mean: those with a strong signal, those with only a hint."""

    strong: frozenset[str]
    weak: frozenset[str]


def places_of(world: World, kinds: Iterable[str]) -> KindMatch:
    """The regions of `world` of any of `kinds` (or of a narrower kind)."""
    wanted = frozenset().union(*(narrower(k) for k in kinds))
    found = evidence(world)
    strong = frozenset(r for r, keys in found.strong.items() if keys & wanted)
    weak = frozenset(r for r, keys in found.weak.items() if keys & wanted) - strong
    return KindMatch(strong=strong, weak=weak)
