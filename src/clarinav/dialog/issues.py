"""What the session must settle before translating: phrases the map does not pin down, and preferences.

Both come from the grounding (`clarinav.language.ground`): an ambiguous or unknown mention is a
clarification issue, a preference mention ("my favourite room") is a preference issue with its key.
"""

from __future__ import annotations

import re
from dataclasses import asdict, dataclass
from typing import Any, Literal

from clarinav.dialog.phrases import head_phrase
from clarinav.language import Grounding, Mention
from clarinav.memory import normalise_key
from clarinav.world import World

IssueKind = Literal["clarify", "preference", "position"]
GENERIC_PLACE_WORDS = frozenset({"place", "places", "space", "area", "spot", "location", "somewhere", "anywhere"})
_UNGROUNDED_PLACE = re.compile(
    r"\b(?:to|into|through|past|by|at|in|towards?|reach|visit|enter|avoid|find|check|clean|explore|leave)\s+"
    r"((?:the|a|an|my|our|that|this)\s+[a-z][\w'-]*"
    r"(?:\s+(?!(?:and|then|but|or|until|before|after|while|please|now|first|again)\b)[a-z][\w'-]*){0,3})",
    re.IGNORECASE)


@dataclass(frozen=True)
class Issue:
    """One phrase of the current instruction, `text == instruction[start:end]`, and the regions it may mean."""

    kind: IssueKind
    text: str
    start: int
    end: int
    candidates: tuple[str, ...]
    status: str
    key: str | None = None
    negated: bool = False
    avoided: tuple[str, ...] = ()  # could be meant, but not offered: the instruction says to avoid them
    head: str = ""                 # the phrase's head noun ("meeting room"), for short answers and references

    def to_json(self) -> dict[str, Any]:
        return {**asdict(self), "candidates": list(self.candidates), "avoided": list(self.avoided)}

    @classmethod
    def from_json(cls, data: dict[str, Any]) -> Issue:
        return cls(**{**data, "candidates": tuple(data["candidates"]), "avoided": tuple(data.get("avoided", ())),
                      "head": str(data.get("head", ""))})


def _options(world: World, candidates: tuple[str, ...], negated: bool, origin: str | None) -> tuple[str, ...]:
    """The regions a question offers: the mention's candidates, else every room of the map.

    A place to go to is offered only if the robot may enter and reach it from where it is (`origin`,
    default the map's start); a place to avoid may be any.
    """
    known = tuple(c for c in candidates if world.has(c)) or tuple(r.id for r in world.places if r.kind == "room")
    if negated:
        return known or world.atoms
    reachable = world.reachable(origin)
    return tuple(c for c in known if c in reachable) or known or world.atoms


def _ungrounded_place(text: str, world: World, origin: str | None) -> list[Issue]:
    """A determiner phrase after a motion word in an instruction where the grounding found no place at all
    ("go to the parking lot" on a map without one): asked about as an unknown place."""
    match = _UNGROUNDED_PLACE.search(text)
    if match is None:
        return []
    phrase = match.group(1)
    return [Issue("clarify", phrase, match.start(1), match.end(1), _options(world, (), False, origin), "unknown",
                  head=head_phrase(phrase))]


def _widened(world: World, mention: Mention) -> tuple[str, ...]:
    """A generic place word ("the place where we keep the bikes", "there") may mean any region, free space
    such as a hallway included, not only the rooms the grounding lists."""
    head = mention.head.lower().split()
    if mention.status == "ambiguous" and (not head or head[-1] in GENERIC_PLACE_WORDS):
        return tuple(dict.fromkeys([*mention.candidates, *world.atoms]))
    return mention.candidates


def _without_avoided(options: tuple[str, ...], avoided: frozenset[str], negated: bool) -> tuple[str, ...]:
    """A place to go to is not one the same instruction says to avoid ("go to the room, and avoid the blue
    room": the room is not the blue room), unless nothing would be left."""
    if negated:
        return options
    return tuple(o for o in options if o not in avoided) or options


def avoided_regions(grounding: Grounding) -> frozenset[str]:
    """The regions the instruction names as places to avoid."""
    return frozenset(m.candidates[0] for m in grounding.mentions if m.status == "resolved" and m.negated)


def clarification_issues(grounding: Grounding, world: World, origin: str | None = None) -> list[Issue]:
    """The phrases to ask about: ambiguous or unknown mentions, or a place-like phrase when nothing grounded."""
    if not grounding.mentions:
        return _ungrounded_place(grounding.text, world, origin)
    avoided = avoided_regions(grounding)
    issues = []
    for m in grounding.mentions:
        if m.status in ("ambiguous", "unknown"):
            everything = _options(world, _widened(world, m), m.negated, origin)
            offered = _without_avoided(everything, avoided, m.negated)
            issues.append(Issue("clarify", m.text, m.start, m.end, offered, m.status, negated=m.negated,
                                avoided=tuple(r for r in everything if r not in offered), head=m.head))
    return issues


def preference_issues(grounding: Grounding, world: World, origin: str | None = None) -> list[Issue]:
    """The personal phrases to look up or ask about; a question never offers a place the same instruction
    says to avoid ("... and avoid the blue room" does not offer the blue room as the favourite)."""
    avoided = avoided_regions(grounding)
    issues = []
    for m in grounding.preferences:
        key = normalise_key(m.preference_key or m.text)
        everything = _options(world, m.candidates, m.negated, origin)
        offered = _without_avoided(everything, avoided, m.negated)
        issues.append(Issue("preference", m.text, m.start, m.end, offered, m.status, key, m.negated,
                            avoided=tuple(r for r in everything if r not in offered), head=m.head))
    return issues
