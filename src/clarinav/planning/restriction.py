"""Smooth trajectory through a fixed region sequence: the convex restriction of Kurtz & Lin (2023).

One cubic Bezier piece per region visit, minimising the sampled length of `clarinav.planning.bezier`
plus its smoothing term, control points inside the region (shrunk by `MARGIN` so solver
round-off cannot push the curve out), position and velocity continuous where pieces meet. Each meeting
point is parametrised on its door segment (x = a + s (b - a), s in [0, 1] less a clearance at each end), so after solving it is put back
on the door exactly and lies in both closed regions. The problem is a second-order cone program over only
the free variables (the velocity-continuity equalities are eliminated by writing control points as affine
maps of them), built with matrices and solved by Clarabel through Drake. The middle of every piece after the
first keeps `visit_depth` from the region's walls (see `clarinav.planning.bezier`).
"""

from __future__ import annotations

from collections.abc import Sequence
from itertools import pairwise

import numpy as np

from clarinav.planning.bezier import (
    DEGREE,
    bernstein,
    chord_weights,
    door_clearance,
    energy_weight,
    visit_depth,
)
from clarinav.world import World

MARGIN = 1e-6


class _Affine:
    """A 2-D point as M z + c over the decision vector z."""

    def __init__(self, matrix: np.ndarray, offset: np.ndarray) -> None:
        self.matrix = matrix
        self.offset = offset

    @classmethod
    def constant(cls, size: int, point: Sequence[float]) -> _Affine:
        return cls(np.zeros((2, size)), np.asarray(point, dtype=float))

    def __sub__(self, other: _Affine) -> _Affine:
        return _Affine(self.matrix - other.matrix, self.offset - other.offset)

    def __add__(self, other: _Affine) -> _Affine:
        return _Affine(self.matrix + other.matrix, self.offset + other.offset)

    def value(self, z: np.ndarray) -> np.ndarray:
        return self.matrix @ z + self.offset


def _combine(weights: np.ndarray, points: Sequence[_Affine]) -> _Affine:
    """The affine point sum_k weights[k] * points[k]."""
    return _Affine(sum(w * p.matrix for w, p in zip(weights, points, strict=True)),
                   sum(w * p.offset for w, p in zip(weights, points, strict=True)))


def convex_restriction(world: World, regions: Sequence[str], start: Sequence[float],
                       goal: Sequence[float]) -> tuple[np.ndarray, ...] | None:
    """Control points (each (DEGREE + 1, 2)) of the best smooth curve from `start` to `goal` visiting
    `regions` in order, one piece per visit; None if Clarabel fails."""
    from pydrake.solvers import ClarabelSolver, MathematicalProgram

    visits = len(regions)
    doors = [world.door(regions[i], regions[i + 1]) for i in range(visits - 1)]
    free_per_visit = DEGREE - 2
    size = (visits - 1) + 2 * (1 + free_per_visit * visits)   # door parameters, P_0[1], inner points
    next_column = visits - 1

    def fresh_point() -> _Affine:
        nonlocal next_column
        point = _Affine.constant(size, (0.0, 0.0))
        point.matrix[0, next_column] = 1.0
        point.matrix[1, next_column + 1] = 1.0
        next_column += 2
        return point

    def junction(j: int) -> _Affine:
        (ax, ay), (bx, by) = doors[j].segment
        point = _Affine.constant(size, (ax, ay))
        point.matrix[:, j] = [bx - ax, by - ay]
        return point

    pieces: list[list[_Affine]] = []
    for i in range(visits):
        first = _Affine.constant(size, start) if i == 0 else junction(i - 1)
        last = _Affine.constant(size, goal) if i == visits - 1 else junction(i)
        if i == 0:
            second = fresh_point()
        else:
            previous = pieces[-1]
            second = first + (previous[-1] - previous[-2])
        inner = [fresh_point() for _ in range(free_per_visit)]
        pieces.append([first, second, *inner, last])

    program = MathematicalProgram()
    z = program.NewContinuousVariables(size, "z")
    if visits > 1:
        clearance = np.array([door_clearance(door.width) for door in doors])
        program.AddBoundingBoxConstraint(clearance, 1.0 - clearance, z[:visits - 1])
    rows, bounds = [], []
    middle_weights = bernstein(DEGREE, np.array([0.5]))[0]
    for visit, (region_id, piece) in enumerate(zip(regions, pieces, strict=True)):
        region = world.region(region_id)
        a, b = region.halfspaces
        for point in piece[1:-1]:
            rows.append(a @ point.matrix)
            bounds.append(b - MARGIN - a @ point.offset)
        if visit > 0:
            middle = _combine(middle_weights, piece)
            rows.append(a @ middle.matrix)
            bounds.append(b - visit_depth(region) - a @ middle.offset)
    program.AddLinearConstraint(np.vstack(rows), np.full(sum(len(b) for b in bounds), -np.inf),
                                np.concatenate(bounds), z)
    weight = energy_weight(world)
    chords = [_combine(row, piece) for piece in pieces for row in chord_weights()]
    slack = program.NewContinuousVariables(len(chords), "t")
    program.AddLinearCost(np.ones(len(chords)), 0.0, slack)
    for k, chord in enumerate(chords):
        used = np.flatnonzero(np.any(chord.matrix != 0.0, axis=0))
        cone = np.zeros((3, len(used) + 1))
        cone[0, -1] = 1.0
        cone[1:, :-1] = chord.matrix[:, used]
        program.AddLorentzConeConstraint(cone, np.concatenate([[0.0], chord.offset]), [*z[used], slack[k]])
    steps = [later - earlier for piece in pieces for earlier, later in pairwise(piece)]
    step_matrix = np.vstack([step.matrix for step in steps])
    step_offset = np.concatenate([step.offset for step in steps])
    program.AddQuadraticCost(2.0 * weight * step_matrix.T @ step_matrix, 2.0 * weight * step_matrix.T @ step_offset,
                             z, is_convex=True)

    result = ClarabelSolver().Solve(program)
    if not result.is_success():
        return None
    solution = np.asarray(result.GetSolution(z), dtype=float)
    solution[:visits - 1] = np.clip(solution[:visits - 1], 0.0, 1.0)
    return tuple(np.array([point.value(solution) for point in piece]) for piece in pieces)
