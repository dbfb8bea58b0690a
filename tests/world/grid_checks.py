"""Checks of a plan against the original occupancy grid, independent of the world's decomposition."""

from __future__ import annotations

from pathlib import Path

import numpy as np
from scipy.spatial import cKDTree

from clarinav.world.occupancy import OCCUPIED, load_map


def dense(points: list[tuple[float, float]], step: float = 0.02) -> np.ndarray:
    out = [np.asarray(points[0], dtype=float)]
    for a, b in zip(points, points[1:], strict=False):
        a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
        count = max(1, int(np.ceil(np.linalg.norm(b - a) / step)))
        out += [a + (b - a) * t for t in np.linspace(0, 1, count + 1)[1:]]
    return np.array(out)


def clearance_on_grid(map_path: Path, points: np.ndarray) -> float:
    """Smallest distance from a path point to any point of an occupied cell of the original grid."""
    grid = load_map(map_path)
    xs, ys = grid.cell_centres()
    rows, cols = np.nonzero(grid.data == OCCUPIED)
    tree = cKDTree(np.column_stack([xs[cols], ys[rows]]))
    distance, _ = tree.query(points)
    return float(distance.min() - grid.resolution / np.sqrt(2.0))
