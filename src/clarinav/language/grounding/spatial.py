"""Which regions are next to a place: "the bathroom near the kids' bedroom", "the one next to the kitchen".

A door between two regions makes them neighbours first, a shared wall second (touching at a corner is not
enough); otherwise the nearest by the gap between their polygons (shapely).
"""

from __future__ import annotations

from collections.abc import Sequence

from clarinav.language.grounding.index import WorldIndex

_TOUCHING = 1e-6


def _separation(index: WorldIndex, region: str, anchor: str) -> float:
    """0 for regions with a door between them, 0.5 for a shared wall (a corner is none), else 1 + the gap."""
    world = index.world
    if world.connected(region, anchor):
        return 0.0
    a, b = world.region(region).polygon, world.region(anchor).polygon
    if a.intersection(b).length > _TOUCHING:
        return 0.5
    return 1.0 + a.distance(b)


def nearest(index: WorldIndex, among: Sequence[str], anchors: Sequence[str]) -> tuple[str, ...]:
    """The regions of `among` next to (else nearest to) any anchor, anchors themselves excluded."""
    separation = {r: min(_separation(index, r, a) for a in anchors) for r in among if r not in anchors}
    if not separation:
        return ()
    closest = min(separation.values())
    return index.sort(r for r, d in separation.items() if d <= closest + _TOUCHING)
