"""The Nav2 keepout filter mask of a plan: forbidden places and every place the formula keeps out of.

A place is kept out of when the formula says so for all time: a conjunct `G !p` (or `G !(p | q)`,
`G (!p & ...)`), or, for a task that ends, when entering the place is fatal from every state the robot can
be in (the formula's automaton goes dead on it from each reachable live state). That is what a static
mask can express; a place avoided only for a while (`!p U q`) is not masked. The mask is
drawn on the map's own grid: the cells inside the place's convex parts, grown towards the walls across
the strip the robot-radius inflation left out of every part (never into another place's part).
"""

from __future__ import annotations

from collections import deque

import numpy as np
import shapely
from scipy import ndimage

from clarinav.ltl import Always, And, Atom, Formula, Not, Or
from clarinav.world import World
from clarinav.world.occupancy import OCCUPIED

FALLBACK_RESOLUTION = 0.05


def kept_out_places(world: World, formula: Formula | str | None, ongoing: bool = False) -> frozenset[str]:
    """Forbidden places, and the places `formula` never lets the robot enter (`ongoing`: the formula is
    read over infinite traces, so only its `G !p` conjuncts count)."""
    kept = set(world.forbidden_places)
    if formula is None:
        return frozenset(kept)
    from clarinav.ltl import simplify
    from clarinav.planning.automaton import world_automaton
    from clarinav.planning.spec import resolve_formula

    resolved = simplify(resolve_formula(world, formula))
    kept |= _always_avoided(resolved) & set(world.atoms)
    if ongoing:
        return frozenset(kept)
    _, automaton = world_automaton(resolved, world)
    table, live = automaton.table, automaton.live
    seen = {automaton.initial}
    queue = deque([automaton.initial])
    while queue:
        state = queue.popleft()
        for target in np.unique(table[state]).tolist():
            if live[target] and target not in seen:
                seen.add(target)
                queue.append(target)
    states = np.array(sorted(q for q in seen if live[q]))
    for place in world.places:
        column = automaton.column[place.main.id]
        if states.size and not live[table[states, column]].any():
            kept.add(place.id)
    return frozenset(kept)


def _always_avoided(formula: Formula) -> set[str]:
    """Atoms p with `formula` implying `G !p`, read off its top-level conjuncts."""
    if isinstance(formula, And):
        return set().union(*(_always_avoided(arg) for arg in formula.args))
    if isinstance(formula, Always):
        return _nowhere(formula.arg)
    return set()


def _nowhere(formula: Formula) -> set[str]:
    """Atoms p with `formula` implying `!p` at every position it is required."""
    if isinstance(formula, Always):
        return _nowhere(formula.arg)
    if isinstance(formula, And):
        return set().union(*(_nowhere(arg) for arg in formula.args))
    if isinstance(formula, Not):
        inner = formula.arg
        if isinstance(inner, Atom):
            return {inner.name}
        if isinstance(inner, Or):
            return {arg.name for arg in inner.args if isinstance(arg, Atom)}
    return set()


def grid_geometry(world: World) -> tuple[float, tuple[float, float], tuple[int, int], float]:
    """(resolution, origin, (width, height), robot radius) of the mask: the imported map's grid, or a
    grid over the world's bounds for a hand-written world."""
    if world.grid is not None:
        grid = world.grid
        return grid.resolution, grid.origin, grid.size, grid.robot_radius
    (x0, y0), (x1, y1) = world.bounds
    size = (int(np.ceil((x1 - x0) / FALLBACK_RESOLUTION)), int(np.ceil((y1 - y0) / FALLBACK_RESOLUTION)))
    return FALLBACK_RESOLUTION, (x0, y0), size, 0.0


def keepout_cells(world: World, places: frozenset[str]) -> np.ndarray:
    """int8 cells (row 0 at the top): 100 where the robot must not go, 0 elsewhere."""
    resolution, origin, (width, height), radius = grid_geometry(world)
    xs = origin[0] + (np.arange(width) + 0.5) * resolution
    ys = origin[1] + (height - np.arange(height) - 0.5) * resolution
    owner = np.zeros((height, width), dtype=np.int32)
    kept_index = np.zeros(len(world.regions) + 1, dtype=bool)
    for index, region in enumerate(world.regions, start=1):
        x0, y0, x1, y1 = region.polygon.bounds
        cols = np.nonzero((xs >= x0) & (xs <= x1))[0]
        rows = np.nonzero((ys >= y0) & (ys <= y1))[0]
        if cols.size and rows.size:
            gx, gy = np.meshgrid(xs[cols], ys[rows])
            inside = shapely.contains_xy(region.polygon, gx, gy)
            window = owner[np.ix_(rows, cols)]
            window[inside] = index
            owner[np.ix_(rows, cols)] = window
        kept_index[index] = region.place in places
    mask = kept_index[owner]
    reach = int(np.ceil(radius / resolution + np.sqrt(2.0))) + 1
    if reach > 0 and mask.any():
        grown = ndimage.binary_dilation(mask, structure=np.ones((3, 3), dtype=bool), iterations=reach)
        mask |= grown & (owner == 0)
    return np.where(mask, OCCUPIED, 0).astype(np.int8)
