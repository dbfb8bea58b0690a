"""The result of grounding: mentions of places with their candidate regions, and the lifted sentence."""

from __future__ import annotations

import re
from collections.abc import Iterator
from dataclasses import dataclass
from itertools import count
from typing import Literal

_CAPITALS = re.compile(r"\b[A-Z]{1,3}\b")

Status = Literal["resolved", "ambiguous", "unknown", "collective", "any", "preference"]


@dataclass(frozen=True)
class Mention:
    """A phrase of the text that refers to places; `text == original[start:end]`.

    `candidates` are region ids, best first: the one region when resolved, the regions it could be when
    ambiguous or a preference, all of them when collective, the options when any, the category (or nothing)
    when unknown.
    """

    text: str
    start: int
    end: int
    candidates: tuple[str, ...]
    status: Status
    preference_key: str | None = None
    negated: bool = False


def placeholder(n: int) -> str:
    """A, B, ..., Z, AA, AB, ...: the n-th (0-based) lifted proposition name."""
    name = ""
    n += 1
    while n:
        n, rest = divmod(n - 1, 26)
        name = chr(ord("A") + rest) + name
    return name


@dataclass(frozen=True)
class Grounding:
    """All place mentions of one text, in text order and non-overlapping."""

    text: str
    mentions: tuple[Mention, ...]

    @property
    def resolved(self) -> dict[str, str]:
        """Mention text -> the one region id, for every resolved mention."""
        return {m.text: m.candidates[0] for m in self.mentions if m.status == "resolved"}

    @property
    def ambiguous(self) -> tuple[Mention, ...]:
        return tuple(m for m in self.mentions if m.status == "ambiguous")

    @property
    def unknown(self) -> tuple[Mention, ...]:
        return tuple(m for m in self.mentions if m.status == "unknown")

    @property
    def preferences(self) -> tuple[Mention, ...]:
        return tuple(m for m in self.mentions if m.status == "preference")

    @property
    def is_ambiguous(self) -> bool:
        """True when some mention is ambiguous or unknown on this map: the robot should ask."""
        return any(m.status in ("ambiguous", "unknown") for m in self.mentions)

    @property
    def needs_preference(self) -> bool:
        return any(m.status == "preference" for m in self.mentions)

    def lift(self) -> tuple[str, dict[str, tuple[str, ...]]]:
        """The text with each mention replaced by a placeholder, and placeholder -> candidate region ids.

        Placeholders are A, B, C... in order of first appearance; mentions resolved to the same region share
        one placeholder, every other mention gets its own. A letter the text already uses as a word outside
        the mentions ("... then B") is skipped, so a placeholder is never ambiguous.
        """
        pieces: list[str] = []
        mapping: dict[str, tuple[str, ...]] = {}
        by_region: dict[str, str] = {}
        names = self._placeholders()
        cursor = 0
        for mention in self.mentions:
            name = by_region.get(mention.candidates[0]) if mention.status == "resolved" else None
            if name is None:
                name = next(names)
                mapping[name] = mention.candidates
                if mention.status == "resolved":
                    by_region[mention.candidates[0]] = name
            pieces.append(self.text[cursor : mention.start])
            pieces.append(name)
            cursor = mention.end
        pieces.append(self.text[cursor:])
        return "".join(pieces), mapping

    def _placeholders(self) -> Iterator[str]:
        outside, cursor = [], 0
        for mention in self.mentions:
            outside.append(self.text[cursor : mention.start])
            cursor = mention.end
        outside.append(self.text[cursor:])
        taken = set(_CAPITALS.findall(" ".join(outside)))
        return (name for name in map(placeholder, count()) if name not in taken)
