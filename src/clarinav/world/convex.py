"""Split a simple polygon (possibly non-convex, possibly with holes) into convex parts.

shapely triangulates (constrained Delaunay, which respects the boundary and holes); the triangles are
then merged greedily across shared edges while the union stays convex, largest union first (the
Hertel-Mehlhorn idea: at most four times the optimal number of parts). No library does the merge step.
"""

from __future__ import annotations

import shapely
from shapely.geometry import Polygon
from shapely.geometry.polygon import orient

CONVEX_TOLERANCE = 1e-9


def is_convex(polygon: Polygon) -> bool:
    """True when `polygon` has no holes and equals its convex hull (up to a relative area tolerance)."""
    if polygon.interiors:
        return False
    return polygon.convex_hull.area - polygon.area <= CONVEX_TOLERANCE * max(polygon.area, 1.0)


def convex_parts(polygon: Polygon) -> list[Polygon]:
    """Convex polygons that tile `polygon`, counter-clockwise, largest first."""
    if is_convex(polygon):
        return [orient(polygon)]
    triangles = [t for t in shapely.constrained_delaunay_triangles(polygon).geoms if t.area > 0]
    pieces: list[Polygon] = list(triangles)
    merged = True
    while merged:
        merged = False
        best: tuple[float, int, int, Polygon] | None = None
        for i, a in enumerate(pieces):
            for j in range(i + 1, len(pieces)):
                b = pieces[j]
                if a.intersection(b).length <= 0:
                    continue
                union = a.union(b)
                if isinstance(union, Polygon) and is_convex(union) and (best is None or union.area > best[0]):
                    best = (union.area, i, j, union)
        if best is not None:
            _, i, j, union = best
            pieces = [p for k, p in enumerate(pieces) if k not in (i, j)] + [union.simplify(0)]
            merged = True
    return sorted((orient(p) for p in pieces), key=lambda p: -p.area)
