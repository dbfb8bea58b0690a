"""Reading the user's replies: which region an answer picks, and yes/no for a confirmation.

Region answers go through `clarinav.language.match_answer` (names, aliases, attributes, "B", "the big one",
"I left it in the lab", ordinals). An answer is usable only when it picks exactly one region; several
picks narrow the next question, none gets the same question again. Regions the answer names beyond the
asked phrase's options are carried to the next phrase ("ward B room 2, and ward B room 5").
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from dataclasses import dataclass

from clarinav.language import match_answer
from clarinav.world import World

_YES = frozenset({"yes", "y", "yeah", "yep", "yup", "sure", "ok", "okay", "correct", "right", "go", "confirm",
                  "confirmed", "affirmative", "exactly", "please", "fine", "absolutely"})
_NO = frozenset({"no", "n", "nope", "nah", "wrong", "incorrect", "not", "cancel", "stop", "don't", "dont"})


@dataclass(frozen=True)
class Reading:
    """`chosen`: the one region picked, or None; `narrowed`: the options still open when several were picked;
    `carried`: regions named outside the options, kept for the next phrase."""

    chosen: str | None
    narrowed: tuple[str, ...] = ()
    carried: tuple[str, ...] = ()


def read_region_answer(answer: str, options: Sequence[str], world: World) -> Reading:
    picked = match_answer(answer, tuple(options), world)
    inside = tuple(r for r in picked if r in options)
    outside = tuple(r for r in picked if r not in options)
    if len(inside) == 1:
        return Reading(inside[0], carried=outside)
    if len(inside) > 1:
        return Reading(None, narrowed=inside, carried=outside)
    if len(outside) == 1:
        return Reading(outside[0])
    return Reading(None)


def read_yes_no(answer: str) -> bool | None:
    """True for yes, False for no, None when the reply is neither (or both)."""
    words = set(re.findall(r"[a-z']+", answer.lower()))
    yes, no = bool(words & _YES), bool(words & _NO)
    if yes == no:
        return None
    return yes
