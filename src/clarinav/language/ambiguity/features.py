"""What the map says about an instruction, as numbers a stacked model can weigh against the text model.

A phrase that matches several regions ("the meeting room" on a floor with two), matches none ("the
illuminated space"), or hinges on facts the robot cannot know makes an instruction ambiguous on this
map; a phrase about a personal preference ("the room I like most") makes it incomplete instead.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

if TYPE_CHECKING:
    from clarinav.language.grounding import Grounding

FEATURE_NAMES = ("grounding_ambiguous", "ambiguous_mentions", "unknown_mentions", "preference_mentions",
                 "resolved_mentions", "collective_mentions", "log_max_candidates", "grounding_needs_preference",
                 "no_mentions")
UNCERTAIN_STATUSES = ("ambiguous", "unknown")


@dataclass(frozen=True)
class Span:
    """A phrase of the instruction that the map does not settle, with the regions it could mean."""

    text: str
    start: int
    end: int
    candidates: tuple[str, ...]
    status: str

    def to_json(self) -> dict[str, Any]:
        return {"text": self.text, "start": self.start, "end": self.end, "candidates": list(self.candidates)}


def grounding_features(grounding: Grounding) -> np.ndarray:
    """One row of FEATURE_NAMES for a `clarinav.language.Grounding`."""
    statuses = [mention.status for mention in grounding.mentions]
    ambiguous = [m for m in grounding.mentions if m.status == "ambiguous"]
    most_candidates = max((len(m.candidates) for m in ambiguous), default=0)
    return np.array([
        float(bool(grounding.is_ambiguous)),
        statuses.count("ambiguous"),
        statuses.count("unknown"),
        statuses.count("preference"),
        statuses.count("resolved"),
        statuses.count("collective") + statuses.count("any"),
        math.log1p(most_candidates),
        float(bool(grounding.needs_preference)),
        float(not grounding.mentions),
    ], dtype=np.float64)


def uncertain_spans(grounding: Grounding) -> tuple[Span, ...]:
    """The mentions that make the instruction ambiguous on the map, in reading order."""
    spans = [Span(m.text, int(m.start), int(m.end), tuple(m.candidates), m.status)
             for m in grounding.mentions if m.status in UNCERTAIN_STATUSES]
    return tuple(sorted(spans, key=lambda span: (span.start, span.end)))


def preference_key(grounding: Grounding) -> str | None:
    """The key of the first preference the instruction depends on, if any."""
    for mention in grounding.mentions:
        if mention.status == "preference" and mention.preference_key:
            return mention.preference_key
    return None
