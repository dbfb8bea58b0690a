"""Lifting: an instruction with its places replaced by placeholders, and filling a lifted formula back in.

Translating the lifted sentence ("go to ph0 then ph1") instead of the raw one is what lets one parser and
one model serve every map (Lang2LTL's design): the map only matters when placeholders are resolved to
region ids, which is the grounding engine's job. A lifted formula uses the atoms ``p<i>`` (the region of
placeholder i), ``w<i>`` (the region that stands for placeholder i's room with the movable object in it,
as CleanUp's "push the chair into the blue room") and ``home`` (the robot's start region, for "come back").
"""

from __future__ import annotations

import itertools
import re
from dataclasses import dataclass, replace
from typing import TYPE_CHECKING, Literal

from clarinav.language.grounding.corrections import without_retractions
from clarinav.language.text import negates_description, normalise_text
from clarinav.language.translate.types import TranslationError

if TYPE_CHECKING:
    from clarinav.language.grounding import Grounding
    from clarinav.ltl import Formula
    from clarinav.world import Region, World

SlotMode = Literal["one", "all", "any"]
LIFTED_ATOM = re.compile(r"([pw])(\d+)|home")
MAX_COLLECTIVE_EXPANSIONS = 256
ARROW = re.compile(r"\s*(?:-+>|=+>|[→⇒➔➜⟶])\s*")  # "A -> B -> C" is a route: the translator reads "then"


@dataclass(frozen=True)
class Slot:
    """One placeholder: the words it replaced and the regions they denote (all of them, or any one);
    `negated` when grounding put every mention of it under a negation (grounding/negation.py)."""

    token: str
    text: str
    ids: tuple[str, ...]
    mode: SlotMode
    negated: bool = False


@dataclass(frozen=True)
class LiftedInstruction:
    text: str
    lifted: str
    slots: tuple[Slot, ...]


def placeholder(index: int) -> str:
    return f"ph{index}"


def lift_instruction(text: str, world: World, skip_unknown: bool = False,
                     grounding: Grounding | None = None) -> LiftedInstruction:
    """Ground the instruction's referring expressions; raise `TranslationError` naming any that fail, or,
    with `skip_unknown`, leave their words in the sentence as scenery as long as another place grounds
    (the public sets' labels name only their map's atoms: "move through the hallway to the blue room" is
    labelled with the blue room alone). Mentions of one region share a placeholder, so "avoid ph0 ... once
    there you may enter ph0" can relate the two. `grounding` is the caller's grounding of this very text
    (the dialog grounds each version of an instruction once), else it is grounded here."""
    from clarinav.language import ground

    if grounding is None or grounding.text != text:
        grounding = ground(text, world)
    said = without_retractions(text)  # the words a self-correction takes back, blanked as grounding does
    problems: list[str] = []
    slots: list[Slot] = []
    pieces: list[str] = []
    cursor = 0
    for mention in sorted(grounding.mentions, key=lambda m: m.start):
        ids = tuple(dict.fromkeys(mention.candidates))
        if _names_movable_object(mention.text, ids, world):
            continue
        mode = _slot_mode(mention.status, ids)
        words = None
        excluded = _excluded_by_negation(mention.text, mention.status, ids, world)
        negated = mention.negated
        if excluded:
            ids, mode, words = excluded, ("one" if len(excluded) == 1 else "all"), "the room that is not {}"
            negated = True
        if mode is None:
            problems.append(_failure(mention.text, mention.status, ids))
            continue
        same = next((s for s in slots if s.mode == mode == "one" and s.ids == ids), None)
        token = same.token if same else placeholder(len(slots))
        if same is None:
            slots.append(Slot(token=token, text=mention.text, ids=ids, mode=mode, negated=negated))
        elif same.negated and not negated:
            slots[slots.index(same)] = replace(same, negated=False)
        pieces.append(said[cursor:mention.start])
        pieces.append(f" {words.format(token) if words else token} ")
        cursor = mention.end - _trailing_count(mention.text, ids, world)
    if problems and not (skip_unknown and slots):
        raise TranslationError("; ".join(problems))
    pieces.append(said[cursor:])
    lifted = ARROW.sub(" then ", "".join(pieces))
    return LiftedInstruction(text=text, lifted=" ".join(lifted.split()), slots=tuple(slots))


COUNT_WORD = re.compile(r"\s+(?:one|two|three|four|five|six|once|twice|thrice|\d+)$", re.IGNORECASE)


def _trailing_count(words: str, ids: tuple[str, ...], world: World) -> int:
    """How many characters at the end of a mention are a number of visits the grounding took into the
    name ("Alumni Stadium four" in "reach Alumni Stadium four times"): they go back to the sentence."""
    match = COUNT_WORD.search(words)
    if not match or any(match.group(0).strip().lower() in world.region(i).name.lower().split() for i in ids):
        return 0
    return len(match.group(0))


def _excluded_by_negation(words: str, status: str, ids: tuple[str, ...], world: World) -> tuple[str, ...]:
    """"the room that isn't red" is defined by the room it excludes: lift it as "the room that is not ph0"
    with ph0 the excluded red room, so the translator can say G !red_room. The grounder gives either the
    complement (the rooms it could be) or, when it reads the colour alone, the excluded room itself: a
    resolved region is the excluded one only when it has what the phrase says the place is not ("the
    non-red room" grounded to the red room), else it is the complement ("the bedroom that isn't pink or
    blue" is the cream one, to go to)."""
    if not negates_description(words) or not ids:
        return ()
    if status == "resolved":
        return ids if _denied_words(words) & _region_words(world.region(ids[0])) else ()
    if status == "collective" and not {"not", "non"} & set(normalise_text(words).split()):
        return ()  # "every bedroom except Kai's": grounding has already left the exceptions out
    kinds = {world.region(i).attributes.get("type") for i in ids}  # the bedrooms that aren't Mia's: bedrooms
    rooms = [r.id for r in world.places if r.kind == "room" and "with" not in r.attributes
             and (None in kinds or r.attributes.get("type") in kinds)]
    excluded = tuple(r for r in rooms if r not in ids)
    return excluded if 0 < len(excluded) < len(rooms) else ()


_NOT_DESCRIBING = frozenset({"and", "or", "nor", "not", "non", "the", "a", "an", "one", "room", "rooms", "is",
                             "are", "be", "that", "which", "any", "other", "than", "except", "excluding"})


def _denied_words(words: str) -> set[str]:
    """The describing words said after the first negation of a phrase ("red", "green" in "that isn't red or
    green")."""
    said = normalise_text(words).split()
    cue = next((i for i, w in enumerate(said) if negates_description(w) or w == "other"), len(said))
    return set(said[cue + 1:]) - _NOT_DESCRIBING


def _region_words(region: Region) -> set[str]:
    values = [region.name, *(str(v) for v in region.attributes.values() if isinstance(v, (str, int)))]
    return set(normalise_text(" ".join(values)).split())


def _names_movable_object(words: str, ids: tuple[str, ...], world: World) -> bool:
    """"the chair" in "push the chair into the blue room" is the object, not a place: every candidate is a
    room-with-object region (attribute `with`) and the words name that object."""
    objects = {str(world.region(i).attributes.get("with", "")).lower() for i in ids}
    return bool(ids) and "" not in objects and any(o in words.lower() for o in objects)


def object_variants(region_id: str, world: World) -> list[str]:
    return [r.id for r in world.places if "with" in r.attributes and world.neighbours(r.id) == (region_id,)]


def _slot_mode(status: str, ids: tuple[str, ...]) -> SlotMode | None:
    if status == "collective" and ids:
        return "all"
    if status == "any" and ids:
        return "any"
    if len(ids) == 1 and status in ("resolved", "preference", "ambiguous"):
        return "one"
    return None


def _failure(words: str, status: str, ids: tuple[str, ...]) -> str:
    if status == "unknown" or not ids:
        return f"no region called '{words}'"
    if status == "preference":
        return f"'{words}' depends on a preference that is not known yet (it could be {_or_list(ids)})"
    return f"'{words}' could be {_or_list(ids)}"


def _or_list(ids: tuple[str, ...]) -> str:
    return ids[0] if len(ids) == 1 else ", ".join(ids[:-1]) + " or " + ids[-1]


def slot_index(atom: str) -> int | None:
    """The placeholder a lifted atom stands for (2 for ``p2`` and ``w2``), None for ``home`` and other atoms."""
    match = LIFTED_ATOM.fullmatch(atom)
    return int(match.group(2)) if match and match.group(2) else None


def placeholders_needed(formula: Formula) -> int:
    """How many placeholders a sentence needs for this lifted formula to fit (highest index + 1)."""
    return max((index + 1 for index in map(slot_index, formula.atoms()) if index is not None), default=0)


def fits(formula: Formula, slot_count: int) -> bool:
    """True when every placeholder the lifted formula uses exists in the sentence."""
    return placeholders_needed(formula) <= slot_count


def fill(formula: Formula, slots: tuple[Slot, ...], world: World) -> tuple[Formula, tuple[str, ...]]:
    """The lifted formula over the map's region ids, and what had to be guessed: atom p<i> becomes slot i's
    region (a disjunction for an 'any' slot), w<i> that region with the movable object in it, home the
    start region, and the whole formula is required for each region of an 'all' slot ("avoid all the
    bathrooms" = avoid each one). One structural substitution over the formula's atoms."""
    from clarinav.ltl import Atom, conj, disj, rebuild

    used = sorted({i for i in map(slot_index, formula.atoms()) if i is not None})
    if any(index >= len(slots) for index in used):
        raise TranslationError(f"the lifted formula '{formula}' names a place the sentence does not mention")
    collective = [i for i in used if slots[i].mode == "all"]
    choices = [slots[i].ids for i in collective]
    if _product_size(choices) > MAX_COLLECTIVE_EXPANSIONS:
        raise TranslationError("the instruction names too many regions at once to expand")
    warnings: list[str] = []

    def place(name: str, chosen: dict[int, str]) -> Formula:
        match = LIFTED_ATOM.fullmatch(name)
        if match is None:
            return Atom(name)
        if name == "home":
            return Atom(world.start_region)
        index = int(match.group(2))
        ids = (chosen[index],) if index in chosen else slots[index].ids
        if match.group(1) == "w":
            ids = tuple(_with_object(region_id, world, warnings) for region_id in ids)
        return disj(*(Atom(i) for i in ids))

    def go(node: Formula, chosen: dict[int, str]) -> Formula:
        if isinstance(node, Atom):
            return place(node.name, chosen)
        return rebuild(node, [go(child, chosen) for child in node.children])

    instances = [go(formula, dict(zip(collective, picked))) for picked in itertools.product(*choices)]
    return conj(*instances), tuple(dict.fromkeys(warnings))


def _product_size(choices: list[tuple[str, ...]]) -> int:
    size = 1
    for ids in choices:
        size *= len(ids)
    return size


def _with_object(region_id: str, world: World, warnings: list[str]) -> str:
    """The region modelling `region_id` with the movable object in it, if the map has one: a region with a
    `with` attribute (the object) whose only neighbour is `region_id`."""
    variants = object_variants(region_id, world)
    if len(variants) == 1:
        return variants[0]
    warnings.append(f"the map has no region for '{world.region(region_id).name}' with an object in it; "
                    f"reading it as '{world.region(region_id).name}'")
    return region_id
