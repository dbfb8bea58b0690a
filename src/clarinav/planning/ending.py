"""Where a plan that ends stops: well inside its last region, on the way from where it entered.

The robot walks from its arrival point (the door it came through, or the start point) straight towards
the region's centroid and stops as soon as it is `END_DEPTH` times the centroid's depth from every wall
(at once, if it already is). The centroid of a convex region is at least a third of the region's width
from every supporting line (Minkowski-Radon), and the widest inscribed disc has a diameter of at most the
smallest width, so the centroid is at least 2/3 of the inscribed (Chebyshev) radius deep, and the stop
point at least 3/4 of that: half the inscribed radius, never on a door. Depth along the walk is concave
(a minimum of affine functions), so the stop is the largest of a few ratios, computed for all entry
nodes of a map at once with the regions' half-spaces padded into one array: no linear program per region,
which a 10,000-region map could not afford.
"""

from __future__ import annotations

import numpy as np

from clarinav.world import World
from clarinav.world.derived import per_world

END_DEPTH = 0.75


def end_points(world: World, regions: np.ndarray, arrivals: np.ndarray) -> np.ndarray:
    """(N, 2) stop points for arrivals (N, 2) in the regions with indices `regions` (N,) of `world.ids`."""
    normals, offsets, centres, depth = _padded(world)
    a, b = normals[regions], offsets[regions]                         # (N, m, 2), (N, m)
    towards = centres[regions] - arrivals                             # (N, 2)
    slack = b - np.einsum("nmk,nk->nm", a, arrivals)                  # depth of the arrival against each wall
    approach = np.einsum("nmk,nk->nm", a, towards)                    # < 0: walking away from that wall
    wanted = END_DEPTH * depth[regions][:, None]
    with np.errstate(divide="ignore", invalid="ignore"):
        needed = np.where(approach < 0.0, (wanted - slack) / -approach, 0.0)
    t = np.clip(needed.max(axis=1), 0.0, 1.0)
    return arrivals + t[:, None] * towards


def end_point(world: World, region: str, arrival) -> tuple[float, float]:
    """The stop point for one arrival point in one region."""
    point = end_points(world, np.array([world.ids.index(region)]), np.asarray([arrival], dtype=float))[0]
    return float(point[0]), float(point[1])


@per_world
def _padded(world: World) -> tuple[np.ndarray, ...]:
    """Every region's half-spaces padded into one array (`World.halfspace_table`), the centroids and their
    depths; kept per world."""
    normals, offsets = world.halfspace_table
    centres = np.array([r.center for r in world.regions], dtype=float)
    depth = np.min(offsets - np.einsum("rmk,rk->rm", normals, centres), axis=1)
    return normals, offsets, centres, depth
