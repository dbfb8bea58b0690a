"""One understanding per version of the instruction: grounded once, read by every step of the turn.

The clarification check, the preference check, the clarifier (its LLM rewrites are checked against the
grounding of the embedded rewrite), the detector and the translator all read the same `Understanding`,
so `clarinav.language.ground` runs once for each text the instruction becomes (a test counts it). The
cache lives as long as the session object; a session resumed from its stored state grounds again.
"""

from __future__ import annotations

from collections import OrderedDict
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, Protocol

from clarinav.dialog.issues import Issue, avoided_regions, clarification_issues, preference_issues
from clarinav.timing import phase
from clarinav.world import World

if TYPE_CHECKING:
    from clarinav.language import Grounding
    from clarinav.language.ambiguity import Analysis
    from clarinav.language.translate import Translation, Translator

REMEMBERED_VERSIONS = 32


class Detector(Protocol):
    """What the dialog needs from an ambiguity detector (`clarinav.language.ambiguity.AmbiguityDetector`)."""

    def analyze(self, text: str, world: World) -> Analysis: ...


@dataclass(frozen=True)
class Understanding:
    """One version of the instruction with its grounding and what the dialog must settle in it."""

    text: str
    grounding: Grounding
    clarifications: tuple[Issue, ...]
    preferences: tuple[Issue, ...]

    @property
    def avoided(self) -> frozenset[str]:
        return avoided_regions(self.grounding)

    @property
    def goals(self) -> tuple[str, ...]:
        """Regions the instruction names as places to go, in reading order (the last is where it ends)."""
        return tuple(m.candidates[0] for m in self.grounding.mentions
                     if m.status == "resolved" and not m.negated and m.candidates)


class Reader:
    """Grounds each text once per session object and derives its issues once per place of the robot."""

    def __init__(self, world: World) -> None:
        self.world = world
        self._groundings: OrderedDict[str, Grounding] = OrderedDict()
        self._understood: OrderedDict[tuple[str, str | None], Understanding] = OrderedDict()

    def ground(self, text: str) -> Grounding:
        from clarinav.language import ground

        found = self._groundings.get(text)
        if found is None:
            with phase("ground"):
                found = self._groundings[text] = ground(text, self.world)
            _bound(self._groundings)
        return found

    def understand(self, text: str, origin: str | None = None) -> Understanding:
        """The text's grounding and issues as seen from region `origin` (each state of an errand reads them)."""
        found = self._understood.get((text, origin))
        if found is None:
            grounding = self.ground(text)
            found = self._understood[text, origin] = Understanding(
                text, grounding, tuple(clarification_issues(grounding, self.world, origin)),
                tuple(preference_issues(grounding, self.world, origin)))
            _bound(self._understood)
        return found

    def likelihood(self, detector: Detector, text: str) -> float:
        """The detector's ambiguity likelihood of this version of the text, from its one grounding."""
        from clarinav.language.ambiguity import AmbiguityDetector

        with phase("detect"):
            if isinstance(detector, AmbiguityDetector):
                return detector.analyze(text, self.world, grounding=self.ground(text)).ambiguity
            return detector.analyze(text, self.world).ambiguity

    def translate(self, translator: Translator | None, understanding: Understanding) -> Translation:
        from clarinav.language.translate import translate

        with phase("translate"):
            return translate(understanding.text, self.world, translator=translator, grounding=understanding.grounding)


def _bound(remembered: OrderedDict[Any, Any]) -> None:
    """Keep the `REMEMBERED_VERSIONS` latest entries."""
    while len(remembered) > REMEMBERED_VERSIONS:
        remembered.popitem(last=False)
