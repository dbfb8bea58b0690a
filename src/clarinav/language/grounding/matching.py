"""Decide what one place phrase denotes on a map: its candidate regions, its status and preference key.

A phrase is split into a head (the longest final part that is a category on this map, or a place noun) and
modifiers. The head gives the category (`WorldIndex.category`: regions whose labels or `type` end with it;
every room for a generic noun such as "room" or "area"); each modifier must then hold for a candidate: a word
of its labels or attribute values, with size synonyms ("big" = large). A modifier that describes nothing in
the category makes the reference unknown, except words no attribute of the category covers when the head
alone is unique ("the rectangular kitchen"). Quantifiers and plurals choose between collective, any and a
singular reference; clauses, anchors and "of <place>" refine the reading.
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from dataclasses import dataclass, replace

from clarinav.language.grounding.attachments import attribute_end, relative_copula
from clarinav.language.grounding.colours import HEDGES, choose, colour_name, framed, nearness
from clarinav.language.grounding.index import COLOUR_KEYS, WorldIndex, is_designator, is_generic
from clarinav.language.grounding.kinds import BUSINESS_HEADS, kind_phrase, lexicon, places_of
from clarinav.language.grounding.model import Status
from clarinav.language.grounding.phrases import Phrase
from clarinav.language.grounding.preferences import clause_preference, leaves_the_choice, modifier_preference
from clarinav.language.grounding.spatial import nearest
from clarinav.language.grounding.synonyms import similar
from clarinav.language.text import Token, british, phrase_words
from clarinav.language.grounding.vocabulary import (
    SYNONYMS,
    COLOURS,
    DEFINITE,
    LOOSE_HEADS,
    OWNER_KEYS,
    OWNERSHIP_VERBS,
    PLACE_NOUNS,
    SELF_POSSESSIVE,
    RELATIVE_SIZE,
    SIZE_RANK,
    SIZE_WORD,
    START_HEADS,
    START_WORDS,
    STOP_WORDS,
    VAGUE_MODIFIERS,
)

_CHOICE = frozenset({"indefinite", "any", "universal", "collective"})



@dataclass(frozen=True)
class Reading:
    """What a phrase denotes: candidate region ids (best first), status and preference key."""

    candidates: tuple[str, ...]
    status: Status
    preference_key: str | None = None
    excludes_others: bool = False


@dataclass(frozen=True)
class Selection:
    """The result of filtering a category by modifiers."""

    category: frozenset[str]
    candidates: frozenset[str]
    failed: bool
    vague: bool
    soft: bool = False


def split_head(index: WorldIndex, words: Sequence[str]) -> tuple[tuple[str, ...], tuple[str, ...]]:
    """(head, modifiers): the head is the longest final part of `words` that names a category."""
    body = list(words)
    trailing: list[str] = []
    while len(body) > 1 and is_designator(body[-1]):
        trailing.insert(0, body.pop())
    for k in range(len(body)):
        head = tuple(body[k:])
        if (
            head in index.endings
            or head in index.parts
            or (len(head) > 1 and head in SYNONYMS  # "the computer room" with no server room: a room of computers
                and (index.category(head) or not (index.is_head(head[-1]) or is_generic(head[-1]))))
            or (len(head) == 1 and (index.is_head(head[0]) or is_generic(head[0])))
        ):
            return head, (*body[:k], *trailing)
    return (body[-1],), (*body[:-1], *trailing)


@dataclass(frozen=True)
class Fit:
    """The regions a modifier holds for; `soft` when it only comes near them (the robot should ask)."""

    regions: frozenset[str]
    soft: bool = False
    colour: bool = False


def colour_fit(index: WorldIndex, word: str, among: frozenset[str], confirm: bool = False, several: bool = False
               ) -> Fit | None:
    """Which regions of `among` a colour word means (`colours.choose`: exact, nearest, most of its basic
    colour, else near misses to ask about or a contradiction); None when `word` is no colour or no region
    of `among` has one. With `confirm` (the colour is all that names the place: "the crimson chamber"),
    only the recorded colour or one nearly all of its basic colour grounds, as in the paper's Table II. With
    `several` (a plural or quantified phrase: "any blue room", "the green rooms"), every place of that colour."""
    name = colour_name(word)
    if name is None:
        return None
    coloured = [r for r in among if index.by_id[r].colours]
    if not coloured:
        return None
    choice = choose(name, word, {r: index.by_id[r].shades for r in coloured},
                    {r: index.by_id[r].colours for r in coloured}, confirm, several)
    return Fit(choice.regions, soft=choice.soft, colour=True)


def fit(index: WorldIndex, word: str, among: frozenset[str], confirm: bool = False, framed_too: bool = False,
        several: bool = False) -> Fit | None:
    """Regions of `among` that a modifier holds for; None when no attribute of `among` speaks about it.

    With `framed_too` (a modifier before a place noun), a word that is a colour only in a frame ("plum",
    "sand") and that no region records otherwise is read as a colour to confirm ("the plum dining room" for
    an orange one: ask)."""
    if word not in SIZE_WORD and not _names_other_than_colour(index, word):
        found = None
        if colour_name(word) is not None:
            found = colour_fit(index, word, among, confirm, several)
        elif framed_too and colour_name(word, framed=True) is not None:
            found = colour_fit(index, framed(word), among, confirm=True, several=several)
        if found is not None:
            return found
    words = _word_holders(index, word, among)
    return None if words is None else Fit(words)


def holders(index: WorldIndex, word: str, among: frozenset[str]) -> frozenset[str] | None:
    """Regions of `among` that a word surely holds for (soft colour matches excluded: an answer or a clause
    must say it); None when no attribute of `among` speaks about it."""
    found = fit(index, word, among)
    return None if found is None or found.soft else found.regions


def _names_other_than_colour(index: WorldIndex, word: str) -> bool:
    """ "Rose's office" with an owner Rose: the word describes a region otherwise than by its colour."""
    return any(word not in index.by_id[r].colours for r in index.descriptors.get(word, ()))


def _word_holders(index: WorldIndex, word: str, among: frozenset[str]) -> frozenset[str] | None:
    if word in SIZE_WORD:
        sized = {r for r in among if index.by_id[r].size is not None}
        fits = frozenset(
            r for r in among if index.by_id[r].size == SIZE_WORD[word] or word in index.by_id[r].descriptors
        )
        return fits if sized or fits else None
    if word in COLOURS:
        coloured = {r for r in among if index.by_id[r].colours}
        fits = frozenset(r for r in among if word in index.by_id[r].colours)
        if coloured or fits or not any(word in index.name_words[r] for r in index.descriptors.get(word, ())):
            return fits if coloured or fits else None
        # "the Navy store" on a map with no colours but an "Old Navy": a word of a name
    if word in index.descriptors:
        return index.descriptors[word] & among
    return None


def _is_colour(word: str) -> bool:
    return colour_name(word, framed=True) is not None


def select(index: WorldIndex, head: tuple[str, ...], modifiers: Sequence[str], several: bool = False) -> Selection:
    """Filter the category of `head` by `modifiers` (`several`: the phrase is plural or quantified)."""
    category = index.category(head, alone=not modifiers)
    candidates, failed, vague, soft, ignored = category, False, False, False, 0
    generic = len(head) == 1 and is_generic(head[0])
    relative = [word for word in modifiers if word in RELATIVE_SIZE]
    for word in sorted(modifiers, key=_is_colour):  # a colour chooses among what the other words leave
        if word in relative:
            continue  # "the larger bathroom upstairs": compared among what the other words leave, below
        if word in VAGUE_MODIFIERS:
            vague = True
            continue
        among = candidates if candidates and _is_colour(word) else category
        found = fit(index, word, among, confirm=generic, framed_too=True, several=several)
        fits = None if found is None else found.regions
        if fits is None and category and index.kin(word):
            # "the dentist's office" beside a post office: a word of another place's kind, so none fits;
            # "the scene shop" for the only shop, "Scenic Carpentry Shop": the head says which kind, the word's
            # stem which of them
            fits = index.kin(word) & category
        if fits is None or (not fits and index.is_head(word) and not found.colour and head[-1] not in LOOSE_HEADS
                            and not index.proper_word(word)):  # "the Verizon kiosk" is no other place's kiosk
            ignored += 1  # "the office kitchen"; but "the coffee shop" is not the print shop: a shop of coffee
            continue
        candidates = candidates & fits
        failed = failed or not fits
        soft = soft or (found is not None and found.soft)
    for word in relative:  # compared when two or more places are left to compare, else said of the place itself
        compared = _compared(index, word, candidates)
        if len(compared) < len(candidates):
            candidates = compared
        elif (fits := holders(index, word, candidates)) is not None:
            candidates = candidates & fits
    failed = failed or (bool(category) and not candidates)  # each word fits some place, none fits all
    matched = len(modifiers) - ignored
    specific = not generic
    if ignored and matched == 0 and not vague and not (specific and len(category) == 1):
        failed = True
    if ignored and category and not index.names(head) and not (len(head) == 1 and is_generic(head[0])):
        soft = True  # "the noodle bar" for the only tavern: a synonym's head with words the map does not know
    return Selection(category=category, candidates=frozenset() if failed else candidates, failed=failed, vague=vague,
                     soft=soft and not failed)


def _compared(index: WorldIndex, word: str, among: frozenset[str]) -> frozenset[str]:
    """The places of `among` a comparative or superlative picks ("larger": the largest recorded size), or
    `among` itself when some of them have no size or all have the same."""
    sizes = {r: SIZE_RANK.get(index.by_id[r].size or "", -1) for r in among}
    if len(among) < 2 or min(sizes.values(), default=-1) < 0 or len(set(sizes.values())) < 2:
        return among
    best = (max if SIZE_RANK[RELATIVE_SIZE[word]] else min)(sizes.values())
    return frozenset(r for r in among if sizes[r] == best)


def _clause_filter(index: WorldIndex, phrase: Phrase, among: frozenset[str]) -> frozenset[str] | None:
    """The candidates a clause keeps: "that is (not) red", "that isn't the master bedroom", "with the chair",
    "that belongs to the kids"; None when the clause says nothing the map records. Clauses joined by "and that"
    each keep their own ("that is big and that belongs to Ana")."""
    cuts = [k for k in range(1, len(phrase.clause) - 1) if phrase.clause[k].lower == "and"
            and phrase.clause[k + 1].lower in ("that", "which", "who")]
    if cuts:
        parts = [phrase.clause[a + (a > 0):b] for a, b in zip([0, *cuts], [*cuts, len(phrase.clause)])]
        kept = [_clause_filter(index, replace(phrase, clause=part), among) for part in parts]
        said = [k for k in kept if k is not None]
        return frozenset.intersection(*said) if said else None
    said = phrase.clause[0].lower == "with" or any(t.lower.startswith(_GIVEN_TO) for t in phrase.clause)
    if said or any(t.lower.startswith(OWNERSHIP_VERBS) for t in phrase.clause):
        owners = [
            t.norm
            for t in phrase.clause
            if t.lower not in STOP_WORDS
            and t.norm in index.descriptors
            and t.norm not in COLOURS
            and t.norm not in SIZE_WORD
            and not t.lower.startswith(OWNERSHIP_VERBS)
            and index.level(t.lower) is None  # "that belongs to Alex upstairs": where, not whose
            and (said or t.raw[:1].isupper())  # "where Ana works" names Ana; "where the cat is sleeping" no one
        ]
        kept = frozenset(r for r in among if all(w in index.by_id[r].descriptors for w in owners))
        clause = list(phrase.clause)  # "that belongs to Alex on the first floor": where it is counts too
        for word in index.levels([w for k in range(len(clause)) for w in attribute_end(index, clause, k)[1]]):
            found = holders(index, word, kept)
            kept = kept if found is None else kept & found
        return kept if owners else None  # none kept: whose place was said, and it is none of these
    copula = relative_copula(phrase.clause, 0)
    if copula is None or copula[0] >= len(phrase.clause):
        return None
    rest, negated = [index.level(t.lower) or t.norm for t in phrase.clause[copula[0] :]], copula[1]  # "is upstairs"
    if rest and rest[0] in DEFINITE | SELF_POSSESSIVE:
        rest = rest[1:]
    named = index.labels.get(tuple(rest))
    if named:
        return among - set(named) if negated else among & set(named)
    either = "or" in rest or "nor" in rest
    described = [w for w in rest if w not in ("or", "and", "nor", "not") and w not in HEDGES]
    fitting = [holders(index, word, among) for word in described]
    if not described or any(fits is None for fits in fitting):
        return None
    checked = [fits for fits in fitting if fits is not None]
    if negated:
        return among.difference(*checked)
    return frozenset().union(*checked) if either else among.intersection(*checked)


def _near_misses(index: WorldIndex, head: tuple[str, ...], modifiers: Sequence[str],
                 selection: Selection) -> tuple[str, ...]:
    """What a question offers when no place has all that was said ("the pink master bedroom" with a green
    master bedroom and a pink bedroom): the places of the category, and those of the head's last word that
    have every stated attribute."""
    near = set(selection.category)
    if len(head) > 1:
        wider = select(index, head[-1:], modifiers)
        if not wider.failed:
            near |= wider.candidates
    named = [r for w in modifiers for r in (index.kin(w) or (index.descriptors.get(w, ()) if index.distinctive(w)
                                                               else ()))]
    return (*index.sort(named), *index.sort(near - set(named)))  # "the dental office": Dr. Patel's first


def _by_distance(index: WorldIndex, modifiers: Sequence[str], candidates: tuple[str, ...],
                 category: tuple[str, ...]) -> tuple[str, ...]:
    """What a question about a soft colour match offers: the near matches nearest first, then the rest of the
    category (the user may have meant another one)."""
    names = [name for word in modifiers if (name := colour_name(word)) is not None]

    def gap(region: str) -> tuple[float, float]:
        keys = [nearness(name, index.by_id[region].shades) for name in names]
        return sum(k[0] for k in keys), sum(k[1] for k in keys)

    rest = [r for r in category if r not in candidates]
    return (*sorted(candidates, key=gap), *sorted(rest, key=gap))


def _owned(index: WorldIndex, region: str) -> bool:
    """True when the map says whose place `region` is (an `owner` attribute or the like)."""
    return any(value.partition("=")[0] in OWNER_KEYS for value in index.by_id[region].keyed)


def _names_the_start(phrase: Phrase) -> bool:
    """ "where you started", "where you began": the robot's start region."""
    words = [t.lower for t in phrase.clause]
    return "you" in words and any(w.startswith(("start", "began", "begin", "begun")) for w in words)


def by_quantifier(phrase: Phrase, candidates: tuple[str, ...]) -> Status:
    if not candidates:
        return "unknown"
    if len(candidates) == 1:
        return "resolved"
    if phrase.quantifier in ("universal", "collective") or (
        phrase.plural and phrase.quantifier in ("definite", "bare", "self")
    ):
        return "collective"
    if phrase.quantifier in ("indefinite", "any"):
        return "any"
    return "ambiguous"


def _read_coordination(index: WorldIndex, phrase: Phrase) -> Reading:
    """Union of the readings of "red and blue rooms": collective for "and", a free choice for "or"."""
    parts = [
        read(index, replace(phrase, words=words, alternatives=(), plural=False))
        for words in (*phrase.alternatives, phrase.words)
    ]
    if any(part.status == "unknown" for part in parts):
        return Reading(index.sort(r for part in parts for r in part.candidates), "unknown")
    found = index.sort(r for part in parts for r in part.candidates)
    if len(found) == 1:
        return Reading(found, "resolved")
    return Reading(found, "collective" if phrase.conjunction == "and" else "any")


def _read_anchored(index: WorldIndex, phrase: Phrase, anchor: Phrase) -> Reading:
    """ "the room next to the kitchen": the category's regions nearest to the anchor place."""
    base = read(index, replace(phrase, anchor=None))
    near = read(index, anchor)
    if (
        base.status in ("resolved", "unknown", "preference")
        or near.status in ("unknown", "preference")
        or not near.candidates
    ):
        return base
    found = nearest(index, base.candidates, near.candidates)
    return Reading(found, by_quantifier(phrase, found))


def _unknown_words(index: WorldIndex, words: Sequence[str]) -> list[str]:
    """The words of a phrase that neither the map nor the grammar knows ("sleeping", "quarters"), and place
    nouns this map does not use ("shower" in "the shower room")."""
    return [
        w for w in words
        if w not in index.descriptors and (w not in index.vocabulary or (w in PLACE_NOUNS and not is_generic(w)))
        and colour_name(w, framed=True) is None and w not in STOP_WORDS and not is_designator(w)
    ]


def _absent_synonym(index: WorldIndex, words: Sequence[str]) -> bool:
    """True when the phrase ends with a synonym-table name of a kind the map lacks ("the guest room" with no
    guest room): its words are known to the table, not to the map, so it is read by meaning too."""
    return any(tuple(words[k:]) in SYNONYMS and not index.category(tuple(words[k:])) for k in range(len(words)))


def by_meaning(index: WorldIndex, phrase: Phrase, reading: Reading) -> Reading:
    """An unknown phrase read by meaning (`synonyms`): "the sleeping quarters in green" is the green bedroom
    when the phrase is close enough to a kind of place on the map; a close but not sure match asks, offering
    the kinds it may be; otherwise the reading stays as it was."""
    if reading.status != "unknown" or phrase.modifier_only or phrase.headless or phrase.alternatives:
        return reading
    if not _unknown_words(index, phrase.words) and not _absent_synonym(index, phrase.words):
        return reading
    head, _ = split_head(index, phrase.words)
    if index.names(head) and not (len(head) == 1 and is_generic(head[0])):
        return reading  # "the Greek gallery": the map names the kind, an unknown word does not change it
    kin = index.sort(r for w in phrase.words for r in index.kin(w))
    if kin:  # "the dentist" for "Dr. Patel's Family Dental": a word of the same stem, asked about
        return Reading((*kin, *(r for r in reading.candidates if r not in kin)), "unknown")
    described = [w for w in phrase.words if colour_name(w, framed=True) is not None or w in SIZE_WORD]
    query = " ".join(w for w in phrase.words if w not in described and w != "one")
    match = similar(index, query)
    if match is None or not match.asks:
        return reading
    if not match.grounds:  # ask, the likely places of the category first (a place no list knows keeps none)
        pool = reading.candidates or (match.regions if _absent_synonym(index, phrase.words) else ())
        if sure := tuple(r for r in match.offers if r in pool and match.offers == match.kind):
            return Reading(sure, "unknown")  # one kind clearly nearest: the question offers it alone
        likely = [r for r in match.regions if r in pool]
        return Reading((*likely, *(r for r in pool if r not in likely)), "unknown")
    candidates, soft = frozenset(match.kind), False
    for word in described:
        found = fit(index, word, candidates)
        if found is None:
            continue
        if not found.regions:
            return Reading(index.sort(match.kind), "unknown")
        candidates, soft = candidates & found.regions, soft or found.soft
    found_ids = index.sort(candidates)
    if soft:
        return Reading(found_ids, "unknown")
    return Reading(found_ids, by_quantifier(phrase, found_ids))


def _kind_filtered(index: WorldIndex, modifiers: Sequence[str], pool: frozenset[str]) -> tuple[frozenset[str], bool]:
    """(the places of `pool` every modifier fits, sure): a word of their names ("the airport hotel") or an
    attribute ("the blue hotel") narrows them; a contradicting attribute leaves none; a word the map does not
    record ("the fancy hotel") or a vague one ("the other hotel") makes the reading unsure, so it is asked."""
    sure = True
    for word in modifiers:
        if word in STOP_WORDS or word in index.world_words or is_designator(word):
            continue
        if word in VAGUE_MODIFIERS:
            sure = False
            continue
        found = fit(index, word, pool)
        if found is None:
            sure = False
            continue
        pool = pool & found.regions
        sure = sure and not found.soft
    return pool, sure


_NAME_PARTS = re.compile(r"\s[-–]\s|[,(#@/&)]")


def _headed(index: WorldIndex, region: str, word: str) -> bool:
    """True when `word` is the head noun of a part of the region's name or alias ("hotel" in "Grand Hotel",
    "dock" in "Loading Dock 3 (North Apron)", "canteen" in "Stevedores' Canteen & Locker Rooms"), not one of
    its modifiers ("receiving" in "Shipping & Receiving Office"); the noun before "of" heads what follows it
    ("Bank of America Financial Center")."""
    for label in index.world.place(region).labels:
        for part in _NAME_PARTS.split(label):
            words = [w for w in phrase_words(part) if not is_designator(w)]
            before_of = words[: words.index("of")] if "of" in words[1:] else []  # "Bank of America ..."
            if word in (words[-1:] + before_of[-1:]):
                return True
    return False


def by_kind(index: WorldIndex, phrase: Phrase, reading: Reading) -> Reading:
    """`reading` of a phrase that names a kind of place, decided with the kind lexicon (module docstring).

    The map's own reading stands when its rules understand what was said (a name, type or synonym-table
    name: "the bank" for "PNC Bank", "the break room" for a lounge), and when it matched words of a name
    ("the Kowalski shop"); the only exception is a bare kind noun that one name holds while the lexicon finds
    other places of that kind ("the hotel" with a "Grand Hotel" and a "Holiday Inn"): then the robot asks.
    A phrase of several words that a name holds ("the assembly line" for "Assembly Line 3") stays that name.
    A confident reading that only ignored the kind's words ("the grocery store" as the only store) gives way
    to the lexicon's places, or is asked about when there are none."""
    if (reading.status == "preference" or phrase.modifier_only or phrase.headless or phrase.alternatives
            or phrase.anchor is not None or phrase.favourite_attribute is not None or phrase.clause):
        return reading
    words = phrase.said or tuple(phrase.words)
    if not words or (words in index.labels and not phrase.said):
        return reading
    said = kind_phrase(words)
    if said is None or (is_designator(words[-1]) and said.said != words[-len(said.said):]):
        return reading  # "gate B" is a name; "L&D", "Mickey D's" are what people call a place
    match = places_of(index.world, said.kinds)
    strong, sure = _kind_filtered(index, said.modifiers, match.strong)
    weak, _ = _kind_filtered(index, said.modifiers, match.weak)
    mapped = frozenset(reading.candidates) if reading.status != "unknown" else frozenset()
    if mapped and not sure and said.said[-1] in BUSINESS_HEADS:
        return Reading(index.sort(mapped), "unknown")  # "the sneaker store" read as the only store: ask
    if mapped:
        understood = bool(index.category(said.said)) or (said.loose and index.names(said.said[-1:])) or bool(
            said.modifiers) and all(
            all(w in index.name_words[r] for r in mapped) for w in said.modifiers)
        if understood:
            # the kinds whose names hold the word said ("hotel" for a Holiday Inn); not a wider kind that is
            # only one way to say it ("the dock" is a warehouse, but a "Cold Storage Room" is no dock)
            # and only when the word is what the place is called ("Grand Hotel"), not a word that says which
            # ("receiving" in "Shipping & Receiving Office")
            named = [k for k in said.kinds if said.said in lexicon()[k].names]
            headed = all(_headed(index, region, said.said[-1]) for region in mapped)
            extra = places_of(index.world, named).strong - mapped if named and headed else frozenset()
            if said.modifiers or len(said.said) > 1 or reading.status != "resolved" or not extra or not index.names(
                    said.said):  # a phrase of several words that a name holds is that name ("the assembly line")
                return reading
            return Reading(index.sort(mapped | extra), "ambiguous")  # "the hotel": Grand Hotel or Holiday Inn?
        if not strong:
            return Reading(index.sort(mapped), "unknown")  # "the grocery store" read as the only store: ask
    if strong:
        found = index.sort(strong)
        if not sure:  # "the fancy hotel": a word the map does not record, asked about
            return Reading(found, "unknown")
        return Reading(found, by_quantifier(phrase, found))
    asked = reading.candidates if reading.status == "unknown" else ()
    if said.said[-1] in BUSINESS_HEADS:  # "the pizza place" offers no place only because it is a place
        asked = tuple(r for r in asked if index.name_words[r] & set(said.said[:-1]))
        if not asked and not (match.strong or match.weak):
            return Reading((), "unknown")
    if weak:
        return Reading(index.sort(weak) + tuple(r for r in asked if r not in weak), "unknown")
    if asked:
        return Reading(asked, "unknown")  # the map's rules already ask, naming their near misses
    if match.strong or match.weak:  # places of the kind exist, but not with what was said: ask about them
        return Reading(index.sort(match.strong | match.weak), "unknown")
    return reading


def settle(index: WorldIndex, phrase: Phrase) -> tuple[Phrase, Reading]:
    """The phrase as finally read: "the nurse station of ward A" is one mention when "ward A" narrows the
    nurse stations, else "the nurse station" and "ward A" are two."""
    base = replace(phrase, part_of=None)
    own = read(index, base)
    reading = by_meaning(index, base, by_kind(index, base, own))
    said = split_head(index, base.words)[0]
    if own.status == "unknown" and own.candidates and reading.status != "unknown" and not set(
            reading.candidates) & set(own.candidates) and index.names(said) and not _narrower(index, said, reading):
        # "the kitchenette on the ground floor" with the kitchenette upstairs: the map names the kind, so a
        # place of another kind (the kitchen downstairs) is only offered beside it; "the little kitchen
        # upstairs" may be the kitchenette, a kitchen of a kind its name says
        reading = Reading((*own.candidates, *reading.candidates), "unknown")
    elif own.status in ("resolved", "collective", "any") and set(own.candidates) < set(reading.candidates) and _typed(
            index, said, own, reading):
        reading = own  # "the kitchenette" when the map types one place a kitchenette and another a kitchen
    inner = phrase.part_of
    if inner is None or reading.status in ("resolved", "unknown") or len(reading.candidates) < 2:
        return base, reading
    whole = replace(base, stop=inner.stop, words=(*inner.words, *base.words))
    narrowed = read(index, whole)
    if narrowed.status != "unknown" and set(narrowed.candidates) < set(reading.candidates):
        return whole, narrowed
    return base, reading


def _narrower(index: WorldIndex, head: tuple[str, ...], reading: Reading) -> bool:
    """True when every place of `reading` is named or typed as a kind of `head` by the word itself
    ("kitchenette" for "kitchen")."""
    return all(any(w != head[-1] and w.startswith(head[-1]) for w in index.by_id[r].categories_words
                   | index.by_id[r].name_words) for r in reading.candidates)


def _typed(index: WorldIndex, head: tuple[str, ...], own: Reading, wider: Reading) -> bool:
    """True when the map's `type` of every place of `own` is `head` and the places `wider` adds have another
    type, not a narrower kind by its word: the map itself says they are not what was said."""
    def types(region: str) -> set[tuple[str, ...]]:
        return set(index.by_id[region].categories)

    added = Reading(tuple(r for r in wider.candidates if r not in own.candidates), wider.status)
    return (all(head in types(r) for r in own.candidates) and all(types(r) and head not in types(r)
                                                                  for r in added.candidates)
            and not _narrower(index, head, added))


_GIVEN_TO = ("belong", "owned", "used", "assigned", "reserved")  # "that belongs to the kids": any owner word
_STORED = frozenset({"kept", "stored", "housed", "held", "taught", "served", "printed", "cooked", "done"})  # of things
_ANYONE = frozenset({"we", "you", "people", "one", "everyone", "everybody", "they", "folks", "guests", "visitors"})


def _by_use(index: WorldIndex, phrase: Phrase, head_text: str, candidates: tuple[str, ...]) -> Reading:
    """ "the room where we all eat dinner", "the room where you wash clothes": what a place is for, said by
    anyone, compared by meaning with the candidates' names and types (`synonyms`). Sure (GROUND_SIMILARITY,
    MARGIN): the places of the best kind; else still ambiguous, the likely places first so the question
    offers them first. A clause about one person ("where my sister reads") is a fact the robot cannot know."""
    words = [t.lower for t in phrase.clause]
    if not words or not (_ANYONE & set(words[:3]) or "used" in words[:4] or _STORED & set(words[:5])):
        return Reading(candidates, "ambiguous")
    match = similar(index, f"{head_text} {' '.join(t.raw for t in phrase.clause)}", among=frozenset(candidates))
    if match is None or not match.asks:
        return Reading(candidates, "ambiguous")
    if match.grounds:
        return Reading(match.kind, by_quantifier(phrase, match.kind))
    likely = [r for r in match.regions if r in candidates]
    return Reading((*likely, *(r for r in candidates if r not in likely)), "ambiguous")


def _read_favourite_attribute(index: WorldIndex, phrase: Phrase, attribute: str) -> Reading:
    """ "the room in my favourite colour": a preference among the regions that have that attribute."""
    base = read(index, replace(phrase, favourite_attribute=None))
    pool = base.candidates
    if attribute in COLOUR_KEYS:
        pool = tuple(r for r in pool if index.by_id[r].colours) or pool
    spelled = british(attribute)
    return Reading(pool, "preference", f"favourite {spelled}")


def _read_label(index: WorldIndex, phrase: Phrase, exact: tuple[str, ...], words: Sequence[str]) -> Reading:
    """A phrase that is a region's exact name. Quantified or plural ("every bedroom", "either restroom") it
    denotes every region of that kind, not only the one so named; a describing clause ("the bedroom that isn't
    pink") filters that kind, so a named region that contradicts the clause is never the answer."""
    quantified = phrase.plural or phrase.quantifier in _CHOICE
    if not quantified and not phrase.clause:
        numbered = _numbered_siblings(index, exact, words) if phrase.quantifier in ("definite", "bare") else ()
        if numbered:  # "the restroom" beside a "second restroom": which one?
            return Reading((*exact, *numbered), "ambiguous")
        return Reading(exact, by_quantifier(phrase, exact))
    head, _ = split_head(index, words)
    pool = frozenset(exact) | (index.category(head) if len(head) == len(words) else frozenset())
    if phrase.possessor and len(words) > 1:  # "both of Leo's rooms" beside a room named "Leo's room": all he owns
        owned = select(index, tuple(words[1:]), (words[0],), several=True)
        pool |= frozenset() if owned.failed else owned.candidates
    if phrase.clause:
        kept = _clause_filter(index, phrase, pool)
        if kept is not None and not kept:
            return Reading(index.sort(pool), "unknown")
        if kept is not None:
            found = index.sort(kept)
            return Reading(found, by_quantifier(phrase, found))
        pool = pool if phrase.quantifier in ("universal", "collective") else frozenset(exact)
    found = index.sort(pool if quantified else exact)
    return Reading(found, by_quantifier(phrase, found))


def shared_plural_name(index: WorldIndex, tokens: Sequence[Token], phrase: Phrase, candidates: Sequence[str]) -> bool:
    """ "the lavatories" beside "Lavatories A" and "Lavatories B": a plural word that names a series of places
    told apart only by a letter or number, said with "the" and nothing else. To go there it is one of them
    (ask); to avoid, it is all of them."""
    last = tokens[phrase.head_stop - 1] if phrase.head_stop else None
    return (
        last is not None and phrase.quantifier == "definite" and last.plural and last.lower in index.plural_names
        and len(candidates) > 1 and phrase.words == (last.norm,)
        and set(candidates) <= index.numbered.get((last.norm,), frozenset())  # "the Walgreens" are no series
    )


def _numbered_siblings(index: WorldIndex, exact: tuple[str, ...], words: Sequence[str]) -> tuple[str, ...]:
    """Regions named as `words` plus only a number, letter or ordinal ("second restroom", "restroom 2" beside
    "restroom"): the plain name is then one of a series, not a name of its own (one look-up in the index)."""
    if len(exact) != 1:
        return ()
    return index.sort(index.numbered.get(tuple(words), frozenset()) - set(exact))


def _by_name_words(index: WorldIndex, head: tuple[str, ...], modifiers: Sequence[str]) -> Reading | None:
    """ "the hardware store" for "Two Brothers Hardware", "the Kowalski shop": a place noun the map does not
    use, after words of a place's name, is that place (those places, ambiguous, when several names hold the
    words). The other modifiers (colour, size) must still fit. A head that says what kind of place it is
    ("the Kowalski museum") only makes the robot ask, offering the places so named."""
    if len(head) != 1 or head[0] not in PLACE_NOUNS | LOOSE_HEADS:
        return None  # "the hardware store", not "the hardware store room"
    few = max(2, len(index.entries) // 3)
    named = [
        w for w in modifiers
        if 0 < len(index.descriptors.get(w, ())) <= few and w not in STOP_WORDS and w not in SIZE_WORD
        and not is_generic(w) and colour_name(w) is None and not is_designator(w)
    ]
    if not named:
        return None
    pool = frozenset.intersection(*(index.descriptors[w] for w in named))
    for word in modifiers:
        if word in named:
            continue
        found = fit(index, word, pool)
        if found is None:
            continue  # a word no attribute of these places speaks about
        if found.soft or not found.regions:
            return Reading(index.sort(pool), "unknown")
        pool &= found.regions
    found_ids = index.sort(pool)
    if not found_ids or head[0] not in LOOSE_HEADS:
        return Reading(found_ids, "unknown")
    return Reading(found_ids, "resolved" if len(found_ids) == 1 else "ambiguous")


def read(index: WorldIndex, phrase: Phrase) -> Reading:
    """Ground one phrase."""
    if phrase.unlisted:
        return Reading((), "unknown")
    if phrase.favourite_attribute is not None:
        return _read_favourite_attribute(index, phrase, phrase.favourite_attribute)
    if phrase.alternatives:
        return _read_coordination(index, phrase)
    if phrase.anchor is not None:
        return _read_anchored(index, phrase, phrase.anchor)
    if phrase.modifier_only:
        found = index.sort(index.descriptors.get(phrase.words[0], ()))
        return Reading(found, by_quantifier(phrase, found))
    if phrase.named:  # "the rail siding": the places whose names hold every word said
        found = index.sort(phrase.named)
        return Reading(found, by_quantifier(phrase, found))
    preference, words = modifier_preference(phrase.words)
    exact = index.labels.get(tuple(words))
    if not exact and any(w in index.world_words for w in words[:-1]):
        words = [w for w in words[:-1] if w not in index.world_words] + words[-1:]
        exact = index.labels.get(tuple(words))
    if exact and preference is None:
        return _read_label(index, phrase, exact, words)
    if any(w in START_WORDS for w in words) and words[-1] in START_HEADS:
        return Reading((index.world.start_region,), "resolved")
    head, modifiers = split_head(index, words)
    modifiers = index.levels(modifiers)
    selection = select(index, head, modifiers, several=phrase.plural or phrase.quantifier in _CHOICE)
    if not selection.category or (selection.failed and head[-1] in LOOSE_HEADS):
        by_name = _by_name_words(index, head, modifiers)
        if by_name is not None:
            return by_name
    category = index.sort(selection.category)
    candidates = index.sort(selection.candidates)
    head_text = " ".join(head) if head != ("one",) else "place"
    if preference is not None and phrase.possessor:
        return Reading(candidates or category, "ambiguous")
    if preference is not None:
        return Reading(candidates or category, "preference", f"{preference} {head_text}")
    if selection.failed and phrase.quantifier == "self":
        return Reading(category or index.sort(index.rooms), "preference", "my " + " ".join(words))
    if selection.failed:
        return Reading(_near_misses(index, head, modifiers, selection), "unknown")
    if phrase.stranger and len(candidates) == 1 and _owned(index, candidates[0]):
        return Reading(candidates, "unknown")  # "the nurse's office" when the one office is Lane's: is Lane the nurse?
    if selection.soft:
        return Reading(_by_distance(index, modifiers, candidates, category), "unknown")
    if (phrase.headless or (len(head) == 1 and is_generic(head[0]))) and phrase.clause and _names_the_start(phrase):
        return Reading((index.world.start_region,), "resolved")
    if phrase.clause:
        kept = _clause_filter(index, phrase, selection.candidates)
        if kept is not None and not kept:
            return Reading(candidates, "unknown")  # "the kitchen that belongs to Ana": ask, naming the near misses
        if kept is not None:
            found = index.sort(kept)
            return Reading(found, by_quantifier(phrase, found))
        if phrase.quantifier in _CHOICE and leaves_the_choice(phrase.clause):
            return Reading(candidates, by_quantifier(phrase, candidates))
        if phrase.quantifier in ("universal", "collective"):
            return Reading(candidates, by_quantifier(phrase, candidates))  # "every room you come across"
        key = clause_preference(phrase.clause, "room" if phrase.headless else head_text)
        if key is not None and (len(candidates) != 1 or phrase.headless):
            return Reading(candidates, "preference", key)
        if len(candidates) > 1:
            return _by_use(index, phrase, head_text, candidates)
    if phrase.quantifier == "self" and not exact and not selection.vague:
        return Reading(candidates, "preference", f"my {head_text}") if candidates else Reading((), "unknown")
    if "other" in modifiers and phrase.quantifier in _CHOICE:
        return Reading(candidates, by_quantifier(phrase, candidates), excludes_others=True)
    if selection.vague and len(candidates) > 1:
        return Reading(candidates, "ambiguous")
    return Reading(candidates, by_quantifier(phrase, candidates))
