"""What a dialog session says to the user: frozen events with one JSON shape each (docs/dialog.md)."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Literal

QuestionKind = Literal["clarify", "preference", "confirm"]
InfoKind = Literal["position", "memory", "forgotten", "cancelled", "correction", "ended"]


@dataclass(frozen=True)
class Question:
    """The robot asks something; `options` are the region ids the question names (may be empty)."""

    text: str
    kind: QuestionKind
    options: tuple[str, ...] = ()

    def to_json(self) -> dict[str, Any]:
        return {"type": "question", "text": self.text, "options": list(self.options), "kind": self.kind}


@dataclass(frozen=True)
class Spec:
    """The settled instruction as LTL over region ids, and the formula said back in English."""

    ltl: str
    english: str

    def to_json(self) -> dict[str, Any]:
        return {"type": "spec", "ltl": self.ltl, "english": self.english}


@dataclass(frozen=True)
class PlanEvent:
    """A plan was found; `plan` is the object `clarinav plan --json` prints."""

    plan: dict[str, Any] = field(default_factory=dict)

    def to_json(self) -> dict[str, Any]:
        return {"type": "plan", **self.plan}


@dataclass(frozen=True)
class Infeasible:
    """The errand ends without a plan: the request stayed unclear or no path satisfies it (the session
    goes on and waits for the next instruction)."""

    reason: str

    def to_json(self) -> dict[str, Any]:
        return {"type": "infeasible", "reason": self.reason}


@dataclass(frozen=True)
class Error:
    """Something the user said could not be used; the session goes on (a question follows)."""

    message: str

    def to_json(self) -> dict[str, Any]:
        return {"type": "error", "message": self.message}


@dataclass(frozen=True)
class Info:
    """The robot tells something that is not a question or a plan: where it is, what it remembers, that an
    errand was cancelled or corrected, that the session ended. `details` carries the data (region ids)."""

    kind: InfoKind
    text: str
    details: dict[str, Any] = field(default_factory=dict)

    def to_json(self) -> dict[str, Any]:
        return {"type": "info", "kind": self.kind, "text": self.text, "details": dict(self.details)}


Event = Question | Spec | PlanEvent | Infeasible | Error | Info
