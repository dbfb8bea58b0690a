"""Results computed once per World object and dropped with it."""

from __future__ import annotations

import gc

from clarinav.world import grid_world
from clarinav.world.derived import per_world


def test_a_result_is_computed_once_per_world_and_goes_with_it():
    calls = []

    @per_world
    def size(world):
        calls.append(world)
        return len(world.regions)

    first, second = grid_world(1, 2), grid_world(2, 2)
    assert [size(first), size(first), size(second), size(second)] == [2, 2, 4, 4]
    assert calls == [first, second]
    assert size.__name__ == "size"
    calls.clear()
    del first
    gc.collect()
    assert size(grid_world(1, 2)) == 2 and len(calls) == 1   # an equal but new world is computed again
