"""Synthetic worlds for tests and benchmarks: a rows x cols grid of square rooms."""

from __future__ import annotations

from clarinav.world.loader import world_from_dict
from clarinav.world.model import World


def grid_world(rows: int, cols: int, cell: float = 1.0, forbidden: tuple[str, ...] = ()) -> World:
    """A grid of `rows * cols` square rooms `r{row}_c{col}`, each connected to its four neighbours.

    The robot starts in the bottom-left cell, `r0_c0`.
    """
    regions = [
        {"id": f"r{r}_c{c}", "name": f"cell {r} {c}",
         "shape": {"box": [[c * cell, r * cell], [(c + 1) * cell, (r + 1) * cell]]}}
        for r in range(rows) for c in range(cols)
    ]
    return world_from_dict({
        "name": f"grid_{rows}x{cols}",
        "bounds": [[0, 0], [cols * cell, rows * cell]],
        "start": "r0_c0",
        "regions": regions,
        "forbidden": list(forbidden),
    })
