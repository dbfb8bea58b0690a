"""The full Graph-of-Convex-Sets solve over the product graph (Kurtz & Lin 2023), with Drake and Clarabel.

Vertices are the product nodes of `clarinav.planning.product_search` reachable from the start: "in
region b, entered through door a -> b, DFA state q" (q live, b not forbidden), plus a source for the
start visit (its curve begins at the start point) and a target reached from accepting vertices (the
curve ends at the stop point of `clarinav.planning.ending` for the door the vertex was entered by,
which is where the discrete plans end too). A vertex's variable is its Bezier piece's control points, its convex
set the region polytope for every control point, the piece's middle `visit_depth` inside, and its first
point on the entry door (less the door clearance); edges impose position and velocity continuity:
exactly the constraints of `clarinav.planning.restriction`. Vertex costs are the sampled length of
`clarinav.planning.bezier` (without the restriction's smoothing term).

Every plan is a path in this graph with the same cost, so the convex relaxation's optimum is a lower
bound on the sampled length, hence on the arc length, of every plan either method can return. Keying
vertices by the entry door rather than by (region, state) alone does not change that set of paths but
tightens the relaxation: with one vertex per region, a fractional flow can split a piece into copies
that start at different doors of the region (one at the door it really came through, one at a door
across the room) whose average is continuous with the previous piece, and pay less than any real
curve (office `F ben_office`: 5.7 % below the best plan; 0.2 % with entry doors). Rounding samples
paths from the relaxation's flows; the best one, re-solved by the convex restriction, is the plan.
"""

from __future__ import annotations

import logging
from contextlib import contextmanager
from dataclasses import dataclass

import numpy as np

from clarinav.planning.bezier import DEGREE, bernstein, chord_weights, door_clearance, visit_depth
from clarinav.planning.ending import end_point
from clarinav.planning.entry_graph import Start
from clarinav.planning.product_search import LetterAutomaton
from clarinav.world import Door, World

MAX_ROUNDED_PATHS = 10
POINTS = DEGREE + 1
BOUND_TOLERANCE = 1e-6          # relative: Clarabel stops within ~1e-8 of the optimum, either side
DOOR_TOLERANCE = 1e-9           # metres either side of a door's line: its endpoints are rounded floats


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


def _piece_set(region_a: np.ndarray, region_b: np.ndarray, depth: float | None, entry: Door | None):
    """HPolyhedron of control-point stacks [p0, ..., pd]: every point in the region, the middle `depth`
    inside, and p0 on the `entry` door (less its clearance at each end)."""
    from pydrake.geometry.optimization import HPolyhedron

    rows = [np.kron(np.eye(POINTS), region_a)]
    bounds = [np.tile(region_b, POINTS)]
    if depth is not None:
        middle = bernstein(DEGREE, np.array([0.5]))[0]
        rows.append(np.kron(middle[None, :], region_a))
        bounds.append(region_b - depth)
    if entry is not None:
        (ax, ay), (bx, by) = entry.segment
        along = np.array([bx - ax, by - ay]) / entry.width
        normal = np.array([-along[1], along[0]])
        clearance = door_clearance(entry.width) * entry.width
        first = _select(0)
        rows += [normal @ first, -normal @ first, along @ first, -along @ first]
        at = np.array([ax, ay])
        bounds.append(np.array([normal @ at + DOOR_TOLERANCE, -(normal @ at) + DOOR_TOLERANCE,
                                along @ at + entry.width - clearance, -(along @ at + clearance)]))
    return HPolyhedron(np.vstack(rows), np.concatenate(bounds))


def _select(point: int) -> np.ndarray:
    """The 2 x 2(d+1) matrix picking control point `point` out of a stack."""
    pick = np.zeros((2, 2 * POINTS))
    pick[:, 2 * point:2 * point + 2] = np.eye(2)
    return pick


def solve_gcs(world: World, automaton: LetterAutomaton, start: Start | None = None, *,
              max_rounded_paths: int = MAX_ROUNDED_PATHS, seed: int = 0) -> GcsSolution | None:
    """Solve the relaxation and round it; None when the product graph has no path to acceptance.
    Accepting vertices lead only to the target, as in the discrete search: plans stop when complete."""
    from pydrake.geometry.optimization import GraphOfConvexSets, GraphOfConvexSetsOptions, Point
    from pydrake.solvers import (
        Binding,
        ClarabelSolver,
        Constraint,
        Cost,
        L2NormCost,
        LinearEqualityConstraint,
    )

    begin = start or Start.of(world)
    q_start = automaton.after(automaton.initial, begin.region)
    if not automaton.live[q_start]:
        return None
    gcs = GraphOfConvexSets()
    chords = [np.kron(row[None, :], np.eye(2)) for row in chord_weights()]
    region_of: dict[int, str] = {}

    def add_vertex(region_id: str, entry: Door | None, name: str):
        region = world.region(region_id)
        a, b = region.halfspaces
        v = gcs.AddVertex(_piece_set(a, b, None if entry is None else visit_depth(region), entry), name)
        for chord in chords:
            v.AddCost(Binding[Cost](L2NormCost(chord, np.zeros(2)), v.x()))
        region_of[v.id()] = region_id
        return v

    source = add_vertex(begin.region, None, "source")
    target = gcs.AddVertex(Point(np.zeros(0)), "target")
    source.AddConstraint(Binding[Constraint](
        LinearEqualityConstraint(_select(0), np.asarray(begin.point, dtype=float)), source.x()))

    last, before_last = _select(DEGREE), _select(DEGREE - 1)
    first, second = _select(0), _select(1)
    continuity = LinearEqualityConstraint(np.vstack([np.hstack([last, -first]),
                                                     np.hstack([last - before_last, -(second - first)])]),
                                          np.zeros(4))
    vertex: dict[tuple[str, str, int], object] = {}
    frontier = [(source, begin.region, q_start, begin.point)]
    while frontier:
        tail, region_id, q, arrival = frontier.pop()
        if automaton.accepting[q]:
            stop = np.asarray(end_point(world, region_id, arrival), dtype=float)
            edge = gcs.AddEdge(tail, target)
            edge.AddConstraint(Binding[Constraint](LinearEqualityConstraint(last, stop), edge.xu()))
            continue
        for other in world.neighbours(region_id):
            q_next = automaton.after(q, other)
            if other in world.forbidden or not automaton.live[q_next]:
                continue
            key = (region_id, other, q_next)
            if key not in vertex:
                vertex[key] = add_vertex(other, world.door(region_id, other), f"{region_id}>{other}|{q_next}")
                frontier.append((vertex[key], other, q_next, world.door(region_id, other).midpoint))
            edge = gcs.AddEdge(tail, vertex[key])
            edge.AddConstraint(Binding[Constraint](continuity, np.concatenate([edge.xu(), edge.xv()])))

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
        regions = [begin.region] + [region_of[edge.v().id()] for edge in path if edge.v().id() != target.id()]
        candidates.append(tuple(regions))
    return GcsSolution(candidates=tuple(candidates), lower_bound=_certain_lower_bound(relaxation.get_optimal_cost()),
                       vertices=gcs.num_vertices(), edges=gcs.num_edges())


def _certain_lower_bound(relaxed_cost: float) -> float:
    """The relaxation's optimum less the solver's tolerance: Clarabel's reported optimum can exceed the
    true one by its duality-gap and feasibility tolerances (about 1e-8; seen 2e-8 on a 3 m straight
    line), which would put the bound above a plan that meets it exactly."""
    return float(relaxed_cost) - BOUND_TOLERANCE * max(1.0, abs(float(relaxed_cost)))
