"""What is computed from a world once and kept as long as that world lives.

A `World` is immutable and compared by identity, so a pure function of it (the grounding index of its words, the
kind evidence of its regions, the planner's padded half-spaces) needs computing once per World object. Results are
kept by the world's `id` and dropped by a finalizer when the world goes (before its id can be reused): a look-up is
one dict access, which matters because grounding one sentence asks for its world's index about a hundred times (a
WeakKeyDictionary makes a weak reference on every look-up, twice the time). Two threads may compute the same result
once each; both get an equal value. (Results that also depend on a key and must stay bounded: `planning.memo`.)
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
    results: dict[int, Result] = {}

    @functools.wraps(compute)
    def remembered(world: World) -> Result:
        try:
            return results[id(world)]
        except KeyError:
            result = results[id(world)] = compute(world)
            weakref.finalize(world, results.pop, id(world), None)
            return result

    return remembered
