"""The result of grounding: mentions of places with their candidate regions."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

Status = Literal["resolved", "ambiguous", "unknown", "collective", "any", "preference"]


@dataclass(frozen=True)
class Mention:
    """A phrase of the text that refers to places; `text == original[start:end]`.

    `candidates` are region ids, best first: the one region when resolved, the regions it could be when
    ambiguous or a preference, all of them when collective, the options when any, the category (or nothing)
    when unknown. `head` is the noun phrase the mention is about, as written: "meeting room" for "the meeting
    room on floor 2", "room" for "the room where I forgot my keys", "" for "there"; questions name it.
    """

    text: str
    start: int
    end: int
    candidates: tuple[str, ...]
    status: Status
    preference_key: str | None = None
    negated: bool = False
    head: str = ""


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
