"""Reading the user's replies: which region an answer picks, and yes/no for a confirmation.

Region answers go through `clarinav.language.match_answer` (names, aliases, attributes, "B", "the big one",
"I left it in the lab", ordinals). An answer is usable only when it picks exactly one of the options;
several picks narrow the next question, none (or only places outside the options, such as "the cafeteria"
for "which lab?") gets the question again. A short answer that completes the
phrase ("7" for "the single room in ward A") is also read with the phrase's head noun ("room 7"). An
answer in several parts ("the purple one, and the kids' bedroom") settles the asked phrase with its first
part and keeps the rest for the next unclear phrase.
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from dataclasses import dataclass

from clarinav.language import match_answer
from clarinav.language.text import read_yes_no, tokenize
from clarinav.world import World

MAX_COMPLETING_WORDS = 3
_PARTS = re.compile(r"\s*(?:[,;]\s*(?:and\s+)?(?:then\s+)?|\s+and\s+(?:then\s+)?|\s+then\s+)", re.IGNORECASE)

__all__ = ["Reading", "read_region_answer", "read_yes_no"]  # read_yes_no: the one yes/no reader, language.text


@dataclass(frozen=True)
class Reading:
    """`chosen`: the one region picked, or None; `narrowed`: the options still open when several were picked;
    `rest`: the answer's later parts, for the next unclear phrase; `outside`: places it named that are not
    options."""

    chosen: str | None
    narrowed: tuple[str, ...] = ()
    rest: str = ""
    outside: tuple[str, ...] = ()


def _pick(answer: str, options: Sequence[str], world: World, head: str
          ) -> tuple[str | None, tuple[str, ...], tuple[str, ...]]:
    picked = match_answer(answer, tuple(options), world)
    if not picked and head and len(tokenize(answer)) <= MAX_COMPLETING_WORDS:
        picked = match_answer(f"{head} {answer}", tuple(options), world)
    inside = tuple(r for r in picked if r in options)
    outside = tuple(r for r in picked if r not in options)
    if len(inside) == 1:
        return inside[0], (), outside
    return None, inside, outside


def read_region_answer(answer: str, options: Sequence[str], world: World, head: str = "") -> Reading:
    """Which one of `options` the answer picks."""
    parts = [p for p in _PARTS.split(answer.strip()) if p]
    chosen, narrowed, outside = _pick(answer, options, world, head)
    if len(parts) < 2:
        return Reading(chosen, narrowed if len(narrowed) > 1 else (), outside=outside)
    first, _, _ = _pick(parts[0], options, world, head)
    if chosen is None and first is not None:
        chosen, narrowed = first, ()
    return Reading(chosen, narrowed if len(narrowed) > 1 else (), ", ".join(parts[1:]) if chosen else "", outside)
