"""The full Graph-of-Convex-Sets solve over the product graph (Kurtz & Lin 2023), with Drake and Clarabel.

Vertices are (region, DFA state) pairs with the state live and the region not forbidden, plus a source
copy of the start visit (its curve begins at the start point) and a target reached from accepting
vertices (the curve ends at the region centre). A vertex's variable is its Bezier piece's control
points, its convex set the region polytope for every control point with the piece's middle kept
`visit_depth` inside; edges impose position and velocity continuity and door clearance, exactly the
constraints of `clarinav.planning.restriction`, and vertex costs are the sampled-length lower bound of
`clarinav.planning.bezier` (without the restriction's smoothing term). So the convex relaxation's optimum
is a lower bound on the length of every plan either method can return, which makes a plan's optimality
gap measurable. Rounding samples paths from the relaxation's flows; the best one,
re-solved by the convex restriction, is the plan.
"""

from __future__ import annotations

import logging
from contextlib import contextmanager
from dataclasses import dataclass

import numpy as np

from clarinav.planning.bezier import DEGREE, bernstein, chord_weights, door_clearance, visit_depth
from clarinav.planning.product_search import LetterAutomaton
from clarinav.world import World

MAX_ROUNDED_PATHS = 10
POINTS = DEGREE + 1


@dataclass(frozen=True)
class GcsSolution:
    """Region sequences from rounding (best first by relaxation flow order) and the relaxation bound."""

    candidates: tuple[tuple[str, ...], ...]
    lower_bound: float
    vertices: int
    edges: int


@contextmanager
def _quiet_drake():
    """Drake logs every solve at INFO level; keep the CLI's output to what the user asked for."""
    logger = logging.getLogger("drake")
    level = logger.level
    logger.setLevel(logging.WARNING)
    try:
        yield
    finally:
        logger.setLevel(level)


def _piece_set(region_a: np.ndarray, region_b: np.ndarray, depth: float | None):
    """HPolyhedron of control-point stacks [p0, ..., pd] with every point in the region (and the middle deep)."""
    from pydrake.geometry.optimization import HPolyhedron

    rows = np.kron(np.eye(POINTS), region_a)
    bounds = np.tile(region_b, POINTS)
    if depth is not None:
        middle = bernstein(DEGREE, np.array([0.5]))[0]
        rows = np.vstack([rows, np.kron(middle[None, :], region_a)])
        bounds = np.concatenate([bounds, region_b - depth])
    return HPolyhedron(rows, bounds)


def _select(point: int) -> np.ndarray:
    """The 2 x 2(d+1) matrix picking control point `point` out of a stack."""
    pick = np.zeros((2, 2 * POINTS))
    pick[:, 2 * point:2 * point + 2] = np.eye(2)
    return pick


def solve_gcs(world: World, automaton: LetterAutomaton, *, max_rounded_paths: int = MAX_ROUNDED_PATHS,
              seed: int = 0) -> GcsSolution | None:
    """Solve the relaxation and round it; None when the product graph has no path to acceptance."""
    from pydrake.geometry.optimization import GraphOfConvexSets, GraphOfConvexSetsOptions, Point
    from pydrake.solvers import (
        Binding,
        ClarabelSolver,
        Constraint,
        Cost,
        L2NormCost,
        LinearConstraint,
        LinearEqualityConstraint,
    )

    ids = world.ids
    start = world.start_region
    q_start = automaton.after(automaton.initial, start)
    if not automaton.live[q_start]:
        return None
    gcs = GraphOfConvexSets()
    allowed = [r for r in ids if r not in world.forbidden]
    live_states = [int(q) for q in np.flatnonzero(automaton.live)]
    vertex = {}
    region_of = {}
    for region_id in allowed:
        region = world.region(region_id)
        a, b = region.halfspaces
        piece = _piece_set(a, b, visit_depth(region))
        for q in live_states:
            vertex[(region_id, q)] = gcs.AddVertex(piece, f"{region_id}|{q}")
            region_of[vertex[(region_id, q)].id()] = region_id
    a, b = world.region(start).halfspaces
    source = gcs.AddVertex(_piece_set(a, b, None), "source")
    target = gcs.AddVertex(Point(np.zeros(0)), "target")
    start_point = np.asarray(world.start_point, dtype=float)
    source.AddConstraint(Binding[Constraint](LinearEqualityConstraint(_select(0), start_point), source.x()))

    chords = [np.kron(row[None, :], np.eye(2)) for row in chord_weights()]
    for v in [*vertex.values(), source]:
        for chord in chords:
            v.AddCost(Binding[Cost](L2NormCost(chord, np.zeros(2)), v.x()))

    last, before_last = _select(DEGREE), _select(DEGREE - 1)
    first, second = _select(0), _select(1)
    continuity = np.vstack([np.hstack([last, -first]),
                            np.hstack([last - before_last, -(second - first)])])

    def connect(tail, tail_region: str, q: int) -> None:
        for other in world.neighbours(tail_region):
            q_next = automaton.after(q, other)
            if other in world.forbidden or not automaton.live[q_next]:
                continue
            edge = gcs.AddEdge(tail, vertex[(other, q_next)])
            variables = np.concatenate([edge.xu(), edge.xv()])
            edge.AddConstraint(Binding[Constraint](LinearEqualityConstraint(continuity, np.zeros(4)), variables))
            door = world.door(tail_region, other)
            (ax, ay), (bx, by) = door.segment
            direction = np.array([bx - ax, by - ay]) / door.width
            along = direction @ last
            clearance = door_clearance(door.width) * door.width
            offset = direction @ np.array([ax, ay])
            edge.AddConstraint(Binding[Constraint](LinearConstraint(
                along[None, :], [offset + clearance], [offset + door.width - clearance]), edge.xu()))
        if automaton.accepting[q]:
            centre = np.asarray(world.region(tail_region).center, dtype=float)
            edge = gcs.AddEdge(tail, target)
            edge.AddConstraint(Binding[Constraint](LinearEqualityConstraint(last, centre), edge.xu()))

    connect(source, start, q_start)
    for (region_id, q), v in vertex.items():
        connect(v, region_id, q)

    options = GraphOfConvexSetsOptions()
    options.convex_relaxation = True
    options.preprocessing = False
    options.max_rounded_paths = 0
    options.solver = ClarabelSolver()
    with _quiet_drake():
        relaxation = gcs.SolveShortestPath(source, target, options)
    if not relaxation.is_success():
        return None
    flows = {edge: float(relaxation.GetSolution(edge.phi())) for edge in gcs.Edges()}
    options.max_rounded_paths = max_rounded_paths
    options.rounding_seed = seed
    with _quiet_drake():
        paths = gcs.SamplePaths(source, target, flows, options)
    candidates = []
    for path in paths:
        regions = [start] + [region_of[edge.v().id()] for edge in path if edge.v().id() != target.id()]
        candidates.append(tuple(regions))
    return GcsSolution(candidates=tuple(candidates), lower_bound=float(relaxation.get_optimal_cost()),
                       vertices=gcs.num_vertices(), edges=gcs.num_edges())

