"""Which atom each region makes true: the one place where the map meets the formula's alphabet."""

from __future__ import annotations

from clarinav.world import World


def region_atoms(world: World) -> tuple[str, ...]:
    """The atom each region makes true, in `world.ids` order: the place it is a part of (its own id
    unless the place has several convex parts).

    Automata are built over these letters and tabulated per region, the formula's atoms are checked
    against them, and plans are checked by reading them; a map where one place is several regions
    changes only this function.
    """
    return tuple(region.place for region in world.regions)
