"""Smooth trajectory through a fixed region sequence: the convex restriction of Kurtz & Lin (2023).

One cubic Bezier piece per region visit, minimising the sampled length of `clarinav.planning.bezier` plus
its smoothing term. Control points stay inside their region (shrunk by `MARGIN`, so solver round-off
cannot push the curve out), the middle of every piece after the first keeps `visit_depth` from the walls,
and position and velocity are continuous where pieces meet. Each meeting point is parametrised on its door
(x = a + s (b - a), s in [0, 1] less a clearance at each end), so after solving it is exactly on the door
and in both closed regions. Writing every control point as an affine map of the free variables removes
the continuity equalities; the second-order cone program is assembled from sparse matrices and solved by
Clarabel through Drake.

A lasso (an ongoing task: a prefix, then a loop repeated forever) is one program over the prefix's
pieces and one lap's: the lap ends where it began, on the door through which the prefix entered it,
with the same velocity, so every lap joins the next as smoothly as the prefix joins the first.
"""

from __future__ import annotations

from collections.abc import Sequence
from functools import lru_cache

import numpy as np
from scipy import sparse

from clarinav.planning.bezier import (
    DEGREE,
    LENGTH_SAMPLES,
    bernstein,
    chord_weights,
    door_clearance,
    energy_weight,
    visit_depth,
)
from clarinav.world import Door, Region, World

MARGIN = 1e-6


def convex_restriction(world: World, regions: Sequence[str], start: Sequence[float],
                       goal: Sequence[float] | None, *, loop_from: int | None = None) -> tuple[np.ndarray, ...] | None:
    """Control points (each (DEGREE + 1, 2)) of the best smooth curve from `start` to `goal` visiting
    `regions` in order, one piece per visit; None if Clarabel fails.

    With `loop_from = k`, `regions[k:]` is one lap of a loop entered from `regions[k - 1]` (so the lap's
    last region is `regions[k - 1]` again): there is no goal, the last piece ends on the door into
    `regions[k]` at the point and with the velocity with which piece k - 1 crossed it, and the length
    minimised is the prefix's plus one lap's.
    """
    from pydrake.solvers import ClarabelSolver, MathematicalProgram

    visits = len(regions)
    doors = [world.door(regions[i], regions[i + 1]) for i in range(visits - 1)]
    control, offset = _control_points(visits, doors, start, goal, loop_from)
    size = control.shape[1]

    program = MathematicalProgram()
    z = program.NewContinuousVariables(size, "z")
    if visits > 1:
        clearance = np.array([door_clearance(door.width) for door in doors])
        program.AddBoundingBoxConstraint(clearance, 1.0 - clearance, z[:visits - 1])
    inside, limit = _containment(world, regions)
    program.AddLinearConstraint(sparse.csc_matrix(inside @ control), np.full(len(limit), -np.inf),
                                limit - inside @ offset, z)

    chords = _chord_blocks(visits)
    chord_matrix = (chords @ control).tocsr()
    chord_matrix.sum_duplicates()
    chord_offset = chords @ offset
    slack = program.NewContinuousVariables(len(chord_offset) // 2, "t")
    program.AddLinearCost(np.ones(len(slack)), 0.0, slack)
    rows = 2 * LENGTH_SAMPLES     # the chords of one piece: every one weighs all of its control points
    cone_offsets = np.column_stack([np.zeros(len(slack)), chord_offset.reshape(-1, 2)])
    pointer, columns, values = chord_matrix.indptr, chord_matrix.indices, chord_matrix.data
    for piece in range(visits):
        lo, hi = pointer[piece * rows], pointer[(piece + 1) * rows]
        used = np.unique(columns[lo:hi])
        block = np.zeros((rows, len(used)))      # the piece's rows of chord_matrix, on its columns only
        block[np.repeat(np.arange(rows), np.diff(pointer[piece * rows:(piece + 1) * rows + 1])),
              np.searchsorted(used, columns[lo:hi])] = values[lo:hi]
        cones = np.zeros((LENGTH_SAMPLES, 3, len(used) + 1))     # |(x, y) of chord k| <= slack k
        cones[:, 0, -1] = 1.0
        cones[:, 1:, :-1] = block.reshape(LENGTH_SAMPLES, 2, len(used))
        variables = np.append(z[used], slack[piece * LENGTH_SAMPLES])
        for chord in range(LENGTH_SAMPLES):
            k = piece * LENGTH_SAMPLES + chord
            variables[-1] = slack[k]
            program.AddLorentzConeConstraint(cones[chord], cone_offsets[k], variables)
    steps = _step_blocks(visits)
    step_matrix = (steps @ control).toarray()
    weight = 2.0 * energy_weight(world)
    program.AddQuadraticCost(weight * step_matrix.T @ step_matrix, weight * step_matrix.T @ (steps @ offset),
                             z, is_convex=True)

    result = ClarabelSolver().Solve(program)
    if not result.is_success():
        return None
    solution = np.asarray(result.GetSolution(z), dtype=float)
    solution[:visits - 1] = np.clip(solution[:visits - 1], 0.0, 1.0)
    points = (control @ solution + offset).reshape(visits, DEGREE + 1, 2)
    return tuple(points)


def _control_points(visits: int, doors: Sequence[Door], start: Sequence[float], goal: Sequence[float] | None,
                    loop_from: int | None = None) -> tuple[sparse.csr_matrix, np.ndarray]:
    """(M, c) with the stacked control points [x, y of piece 0 point 0, ...] = M z + c.

    z holds the door parameters s_0 .. s_{n-2}, then two coordinates per free control point: P_0[1] and
    P_i[2 .. DEGREE-1]. P_i[0] and P_i[DEGREE] are door points (or the start and goal), and velocity
    continuity fixes P_i[1] = 2 P_i[0] - P_{i-1}[DEGREE-1] for i > 0. A loop from k ends piece n-1 on
    door k-1 (parameter s_{k-1}) and shares P_{k-1}[DEGREE-1] as its P_{n-1}[DEGREE-1], which makes the
    lap's end continuous in position and velocity with the crossing into piece k.
    """
    points_per_piece = DEGREE + 1
    offset = np.zeros(2 * visits * points_per_piece)
    rows: list[int] = []
    cols: list[int] = []
    values: list[float] = []
    free: dict[tuple[int, int], int] = {}
    column = visits - 1

    def row(i: int, k: int) -> int:
        return 2 * (i * points_per_piece + k)

    def put(r: int, c: int, value: tuple[float, float], scale: float = 1.0) -> None:
        rows.extend((r, r + 1))
        cols.extend((c, c))
        values.extend((scale * value[0], scale * value[1]))

    def door_point(i: int, k: int, j: int, scale: float = 1.0) -> None:
        (ax, ay), (bx, by) = doors[j].segment
        offset[row(i, k):row(i, k) + 2] += scale * np.array([ax, ay])
        put(row(i, k), j, (bx - ax, by - ay), scale)

    for i in range(visits):
        for k in range(1 if i == 0 else 2, DEGREE):
            tied = loop_from is not None and i == visits - 1 and k == DEGREE - 1
            free[(i, k)] = free[(loop_from - 1, k)] if tied else column
            put(row(i, k), free[(i, k)], (1.0, 0.0))
            put(row(i, k), free[(i, k)] + 1, (0.0, 1.0))
            if not tied:
                column += 2
    for i in range(visits):
        if i == 0:
            offset[row(0, 0):row(0, 0) + 2] = start
        else:
            door_point(i, 0, i - 1)
            door_point(i, 1, i - 1, scale=2.0)
            previous = free[(i - 1, DEGREE - 1)]
            put(row(i, 1), previous, (-1.0, 0.0))
            put(row(i, 1), previous + 1, (0.0, -1.0))
        if i == visits - 1 and loop_from is not None:
            door_point(i, DEGREE, loop_from - 1)
        elif i == visits - 1:
            offset[row(i, DEGREE):row(i, DEGREE) + 2] = goal
        else:
            door_point(i, DEGREE, i)
    matrix = sparse.csr_matrix((values, (rows, cols)), shape=(len(offset), column))
    return matrix, offset


def _per_piece(weights: np.ndarray, visits: int) -> sparse.csr_matrix:
    """Apply `weights` (m, DEGREE + 1) to every piece's control points: block diagonal over pieces and x/y."""
    return sparse.kron(sparse.eye(visits), sparse.kron(weights, np.eye(2))).tocsr()


@lru_cache(maxsize=64)
def _chord_blocks(visits: int) -> sparse.csr_matrix:
    """The sampled chords of every piece (the same for every map with this many visits, so kept)."""
    return _per_piece(chord_weights(), visits)


@lru_cache(maxsize=64)
def _step_blocks(visits: int) -> sparse.csr_matrix:
    """Differences of consecutive control points of every piece, for the smoothing term."""
    return _per_piece(np.diff(np.eye(DEGREE + 1), axis=0), visits)


def _containment(world: World, regions: Sequence[str]) -> tuple[sparse.csr_matrix, np.ndarray]:
    """(H, h) with H C <= h saying: inner control points in their region (less MARGIN), and the middle of
    every piece after the first `visit_depth` inside it."""
    rows = [_region_rows(world.region(region_id), visit > 0) for visit, region_id in enumerate(regions)]
    return sparse.block_diag([block for block, _ in rows], format="csr"), np.concatenate([limit for _, limit in rows])


@lru_cache(maxsize=4096)
def _region_rows(region: Region, deep: bool) -> tuple[np.ndarray, np.ndarray]:
    """One visit's containment rows (the same for every visit of this region, so kept)."""
    a, b = region.halfspaces
    weights = [np.eye(DEGREE + 1)[k] for k in range(1, DEGREE)]
    bounds = [b - MARGIN] * len(weights)
    if deep:
        weights.append(bernstein(DEGREE, np.array([0.5]))[0])
        bounds.append(b - visit_depth(region))
    return np.vstack([(w[None, :, None] * a[:, None, :]).reshape(len(a), -1) for w in weights]), \
        np.concatenate(bounds)   # each block is np.kron(w[None, :], a), without kron's overhead
