"""What is computed from a world once and kept as long as that world lives.

A `World` is immutable and compared by identity, so a pure function of it (the grounding index of its words, the
kind evidence of its regions, the planner's padded half-spaces) needs computing once per World object; the results
are held under weak keys, so they go when the world does. Two threads may compute the same result once each; both
get an equal value. (Results that also depend on a key and must stay bounded: `planning.memo.WorldMemo`.)
"""

from __future__ import annotations

import functools
import weakref
from collections.abc import Callable
from typing import TypeVar

from clarinav.world.model import World

Result = TypeVar("Result")


def per_world(compute: Callable[[World], Result]) -> Callable[[World], Result]:
    """`compute`, remembered per World object."""
    results: weakref.WeakKeyDictionary[World, Result] = weakref.WeakKeyDictionary()

    @functools.wraps(compute)
    def remembered(world: World) -> Result:
        try:
            return results[world]
        except KeyError:
            result = results[world] = compute(world)
            return result

    return remembered
