"""What a translator returns, the protocol every translator follows, and the error for unusable input."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Protocol, runtime_checkable

from clarinav.errors import InfeasibleError

if TYPE_CHECKING:
    from clarinav.ltl import Formula
    from clarinav.world import World


class TranslationError(InfeasibleError):
    """The instruction cannot be turned into a formula over this map; the message names the failing words.

    `best_guess` is the translator's most likely reading when it had one it was not sure enough of to answer
    with (it passed the final check): a dialog offers it for a yes/no confirmation instead of asking to
    rephrase; the CLI and the API still refuse with exit code 3."""

    def __init__(self, message: str, best_guess: Translation | None = None) -> None:
        super().__init__(message)
        self.best_guess = best_guess


@dataclass(frozen=True)
class Translation:
    """An instruction as LTL over the world's region ids, with its English reading.

    `ltl` is Spot syntax, the string the planner reads; `formula` is the same formula as an AST;
    `english` is the formula said back in English; `translator` names who produced it; `warnings`
    say what was guessed or replaced (for example an LLM answer that was rejected).
    """

    ltl: str
    formula: Formula
    english: str
    translator: str
    warnings: tuple[str, ...] = field(default=())

    def to_dict(self) -> dict[str, object]:
        return {"ltl": self.ltl, "english": self.english, "translator": self.translator,
                "warnings": list(self.warnings)}


@runtime_checkable
class Translator(Protocol):
    """Anything that turns an instruction into a `Translation` over a given world."""

    name: str

    def translate(self, text: str, world: World) -> Translation: ...
