"""Keep the places a goal can mean to those the robot may enter.

A forbidden region, or one reachable only through a forbidden region, can never be where the user wants the
robot to go, so offering it as a reading of "the room where I left my bag" asks about something the map
already settles. Open references (ambiguous, any, preference, collective) that are not negated drop such
regions when at least one candidate is left; one left resolves the reference. Negated mentions ("never enter
the lab") and explicit names keep every region they denote, and a reference that only names closed places
keeps them all, so the user is told about them rather than about nothing.
"""

from __future__ import annotations

from dataclasses import replace

from clarinav.language.grounding.index import WorldIndex
from clarinav.language.grounding.model import Mention

_OPEN = frozenset({"ambiguous", "any", "preference", "collective"})


def enterable_only(mention: Mention, index: WorldIndex) -> Mention:
    """The mention with the regions the robot cannot enter dropped from an open, non-negated reference."""
    if mention.negated or mention.status not in _OPEN:
        return mention
    kept = tuple(c for c in mention.candidates if c in index.enterable)
    if not kept or len(kept) == len(mention.candidates):
        return mention
    if len(kept) == 1:
        return replace(mention, candidates=kept, status="resolved", preference_key=None)
    return replace(mention, candidates=kept)
