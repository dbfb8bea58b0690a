"""What the session must settle before translating: phrases the map does not pin down, and preferences.

Both come from the grounding (`clarinav.language.ground`): an ambiguous or unknown mention is a
clarification issue, a preference mention ("my favourite room") is a preference issue with its key.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass
from typing import Any, Literal

from clarinav.language import Grounding
from clarinav.memory import normalise_key
from clarinav.world import World

IssueKind = Literal["clarify", "preference"]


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

    def to_json(self) -> dict[str, Any]:
        return {**asdict(self), "candidates": list(self.candidates)}

    @classmethod
    def from_json(cls, data: dict[str, Any]) -> Issue:
        return cls(**{**data, "candidates": tuple(data["candidates"])})


def _options(world: World, candidates: tuple[str, ...]) -> tuple[str, ...]:
    """The regions a question offers: the mention's candidates, else every room of the map."""
    known = tuple(c for c in candidates if world.has(c))
    return known or tuple(r.id for r in world.regions if r.kind == "room") or world.ids


def clarification_issues(grounding: Grounding, world: World) -> list[Issue]:
    return [Issue("clarify", m.text, m.start, m.end, _options(world, m.candidates), m.status, negated=m.negated)
            for m in grounding.mentions if m.status in ("ambiguous", "unknown")]


def preference_issues(grounding: Grounding, world: World) -> list[Issue]:
    issues = []
    for m in grounding.preferences:
        key = normalise_key(m.preference_key or m.text)
        issues.append(Issue("preference", m.text, m.start, m.end, _options(world, m.candidates), m.status, key,
                            m.negated))
    return issues
