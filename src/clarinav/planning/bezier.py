"""Bezier pieces and the costs shared by the convex restriction and the full GCS solve.

Each region visit is one Bezier curve whose control points lie in the region's polytope, so by the convex
hull property the whole curve does. Both the convex restriction and the GCS minimise the same length
functional: the polyline through `LENGTH_SAMPLES` + 1 evenly spaced points of each piece (`chord_weights`).
It is convex in the control points (a sum of norms of linear maps, like the control-polygon length of
Kurtz & Lin 2023), but a lower bound on the curve's arc length where the control polygon is an upper
one: a polyline inscribed in a curve is never longer than the curve. A plan's `cost` is its arc length
(`curve_length`), so for every feasible curve arc length >= sampled length >= the GCS optimum of the
sampled length >= its convex relaxation, which makes the relaxation a true lower bound on `cost`. With
the control polygon instead, the relaxation would bound the polygon, not the curve, from below.
The restriction adds `energy_weight` times the squared control-point differences, which spreads the
control points so the curve does not stop at every door.
Every visit after the first also brings the middle of its piece `visit_depth` into the region, so a plan
that must visit a room goes into it instead of grazing the corner of its doorway, and crossings keep
`DOOR_CLEARANCE` from the ends of each door.
"""

from __future__ import annotations

from collections.abc import Sequence
from functools import lru_cache
from math import comb

import numpy as np

from clarinav.world import Region, World

DEGREE = 3
SAMPLES_PER_PIECE = 16          # a multiple of LENGTH_SAMPLES: the waypoints' length bounds the proxy
LENGTH_SAMPLES = 8
ENERGY_SCALE = 0.05
VISIT_DEPTH = 0.5
DOOR_CLEARANCE = 0.3
QUADRATURE_NODES = 8
QUADRATURE_INTERVALS = 8


def visit_depth(region: Region) -> float:
    """How far inside `region` a visit reaches: `VISIT_DEPTH` metres, at most half the radius of the
    circle around the centroid that fits in the region (the centroid of a convex region is inside it)."""
    a, b = region.halfspaces
    radius = float(np.min(b - a @ np.asarray(region.center)))
    return min(VISIT_DEPTH, 0.5 * max(radius, 0.0))


def door_clearance(width: float) -> float:
    """The fraction of a door's width kept clear at each end: the robot passes through, not past, its jamb."""
    return min(DOOR_CLEARANCE / width, 0.25) if width > 0 else 0.0


def energy_weight(world: World) -> float:
    """Weight of the squared-difference term, scaled by the map's typical region size (same on any map)."""
    size = float(np.sqrt(np.median([region.area for region in world.regions])))
    return ENERGY_SCALE / max(size, 1e-9)


def chord_weights(degree: int = DEGREE, samples: int = LENGTH_SAMPLES) -> np.ndarray:
    """(samples, degree + 1): row k maps control points to the curve's step from sample k to k + 1."""
    basis = bernstein(degree, np.linspace(0.0, 1.0, samples + 1))
    return np.diff(basis, axis=0)


def bernstein(degree: int, ts: np.ndarray) -> np.ndarray:
    """Bernstein basis, shape (len(ts), degree + 1): rows are convex weights of the control points."""
    ts = ts[:, None]
    k = np.arange(degree + 1)[None, :]
    coefficients = np.array([comb(degree, i) for i in range(degree + 1)], dtype=float)[None, :]
    return coefficients * ts**k * (1.0 - ts) ** (degree - k)


def sample_pieces(pieces: Sequence[np.ndarray], samples: int = SAMPLES_PER_PIECE) -> tuple[np.ndarray, list[int]]:
    """Dense waypoints along consecutive pieces and, for each, the index of the piece (visit) it lies in.

    Piece i contributes its points for t in (0, 1] (piece 0 also t = 0), so a junction point is claimed by
    the visit that ends there; it lies in both regions, and consecutive waypoints share a region.
    """
    degree = len(pieces[0]) - 1
    ts = np.linspace(0.0, 1.0, samples + 1)
    basis = bernstein(degree, ts)
    points: list[np.ndarray] = []
    owner: list[int] = []
    for visit, control in enumerate(pieces):
        curve = basis @ control
        curve[0], curve[-1] = control[0], control[-1]
        chosen = curve if visit == 0 else curve[1:]
        points.append(chosen)
        owner.extend([visit] * len(chosen))
    return np.vstack(points), owner


def curve_length(pieces: Sequence[np.ndarray]) -> float:
    """Arc length of the piecewise Bezier curve: composite Gauss-Legendre quadrature of its speed.

    The speed of a cubic is the square root of a quartic, which is smooth except where a piece nearly
    stops; `QUADRATURE_INTERVALS` panels of `QUADRATURE_NODES` nodes per piece keep the relative error
    under 2e-4 even on random pieces with cusps (tests compare with adaptive quadrature), far less on
    the planner's smooth pieces.
    """
    ts, weights = _quadrature()
    total = 0.0
    for control in pieces:
        degree = len(control) - 1
        velocity = degree * bernstein(degree - 1, ts) @ np.diff(control, axis=0)
        total += float(weights @ np.linalg.norm(velocity, axis=1))
    return total


@lru_cache(maxsize=1)
def _quadrature() -> tuple[np.ndarray, np.ndarray]:
    """The composite Gauss-Legendre nodes on [0, 1] and their weights (the same for every curve, so kept)."""
    nodes, weights = np.polynomial.legendre.leggauss(QUADRATURE_NODES)
    panels = np.arange(QUADRATURE_INTERVALS)[:, None]
    ts = ((panels + 0.5 * (nodes[None, :] + 1.0)) / QUADRATURE_INTERVALS).ravel()
    return ts, np.tile(weights, QUADRATURE_INTERVALS) / (2.0 * QUADRATURE_INTERVALS)


def polyline_length(points: np.ndarray) -> float:
    return float(np.linalg.norm(np.diff(points, axis=0), axis=1).sum()) if len(points) > 1 else 0.0
