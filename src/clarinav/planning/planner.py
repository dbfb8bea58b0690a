"""`plan(world, formula)`: a path through the map that provably satisfies an LTLf formula.

Discrete search over the product of the formula's DFA with the world (exact door-midpoint polyline
costs) proposes a few distinct region sequences; the convex restriction fits a smooth curve inside each
and the shortest curve is the plan. The polyline and the smooth curve can disagree about which route or
which order of goals is shorter, so committing to the polyline's best alone loses up to 15 % on the
example maps.
`method="gcs"` instead solves the whole product graph as a Graph of Convex Sets, which also yields a
lower bound on the cost any plan can have. Without pydrake both fall back to the polyline, and say so.
"""

from __future__ import annotations

import threading
import time
import weakref
from collections import OrderedDict
from collections.abc import Iterator, Sequence
from contextlib import contextmanager
from itertools import pairwise

import numpy as np

from clarinav.errors import InputError
from clarinav.ltl import Formula, simplify, to_spot
from clarinav.planning.automaton import world_automaton
from clarinav.planning.bezier import curve_length, polyline_length, sample_pieces
from clarinav.planning.entry_graph import entry_graph
from clarinav.planning.explain import explain_infeasible
from clarinav.planning.product_search import LetterAutomaton, ProductPath, candidate_paths
from clarinav.planning.result import Plan
from clarinav.planning.spec import resolve_formula
from clarinav.world import World

METHODS = ("discrete", "gcs")
POLYLINE = "discrete search (door-midpoint polyline)"
RESTRICTION = "discrete search + convex restriction (Bezier, Clarabel)"
GCS = "GCS over the product graph (Clarabel relaxation + rounding)"

ROUTE_CANDIDATES = 8             # distinct region sequences proposed on small product graphs
PRODUCT_NODES_PER_SEARCH = 25_000   # fewer candidates on larger products: one Dijkstra each
ROUTE_SLACK = 1.25               # candidates whose polyline is this much longer than the best are not smoothed
SMOOTHED_ROUTES = 5              # region sequences smoothed per plan, cheapest polyline first
SMOOTHED_VISITS = 240            # restriction budget: visits smoothed over all candidates (the best always)
SMOOTHED_PER_WORLD = 512         # remembered convex restrictions per world (least recently used dropped)

Waypoints = tuple[tuple[tuple[float, float], ...], tuple[int, ...]]
Curve = tuple[tuple[str, ...], Waypoints, float]    # regions, waypoints, arc length


def plan(world: World, formula: Formula | str, *, method: str = "discrete", smooth: bool = True) -> Plan:
    """Plan a path for `formula` (text in Spot syntax, or a Formula) over `world`'s region ids."""
    if method not in METHODS:
        raise InputError(f"unknown planning method '{method}' (use one of: {', '.join(METHODS)})")
    timer = _Timer()
    with timer("parse"):
        normalised = simplify(resolve_formula(world, formula))
        text = to_spot(normalised)
    with timer("dfa"):
        dfa, automaton = world_automaton(normalised, world)
    with timer("search"):
        graph = entry_graph(world)
        found = candidate_paths(graph, automaton, _candidate_count(graph.num_nodes, automaton)
                                if smooth or method == "gcs" else 1)
    if not found:
        with timer("explain"):
            reason = explain_infeasible(world, normalised.atoms(), automaton)
        return Plan(satisfiable=False, ltl=text, reason=reason, dfa_states=dfa.num_states,
                    time_ms=timer.finish())
    routes = _region_sequences(world, graph.node_region, found, automaton)
    regions = routes[0]

    warnings: list[str] = []
    lower_bound = None
    planner = POLYLINE
    waypoints = polyline_waypoints(world, regions)
    cost = polyline_length(np.asarray(waypoints[0]))
    if (smooth or method == "gcs") and not _drake_available():
        warnings.append("pydrake is not installed: returning the door-midpoint polyline, not a smooth "
                        "trajectory" + (" or a GCS solve" if method == "gcs" else ""))
    elif method == "gcs":
        with timer("gcs"):
            outcome = _gcs(world, automaton, smooth, routes)
        if outcome is None:
            warnings.append("the GCS solve failed; returning the discrete search's polyline")
        elif smooth:
            (regions, waypoints, cost), lower_bound = outcome
            planner = GCS
        else:
            (regions, waypoints, cost), _ = outcome
            planner = GCS + ", door-midpoint polyline"
            warnings.append("no lower bound with --no-smooth: the GCS bound holds for smooth trajectories only")
    elif smooth:
        with timer("smooth"):
            curve = _smoothest(world, _within_budget(routes))
        if curve is None:
            warnings.append("the convex restriction failed; returning the door-midpoint polyline")
        else:
            regions, waypoints, cost = curve
            planner = RESTRICTION
    points, _ = waypoints
    return Plan(satisfiable=True, ltl=text, regions=regions, waypoints=points,
                cost=cost, lower_bound=lower_bound, planner=planner,
                dfa_states=dfa.num_states, time_ms=timer.finish(), warnings=tuple(warnings),
                waypoint_visits=waypoints[1])


def polyline_waypoints(world: World, regions: Sequence[str]) -> Waypoints:
    """Start point, the midpoint of each door crossed, the centre of the final region."""
    points = [tuple(map(float, world.start_point))]
    points += [world.door(a, b).midpoint for a, b in pairwise(regions)]
    points.append(world.region(regions[-1]).center)
    visits = (0, *range(len(regions) - 1), len(regions) - 1)
    return tuple((float(x), float(y)) for x, y in points), visits


SmoothCurve = tuple[Waypoints, float] | None
_smoothed: weakref.WeakKeyDictionary[World, OrderedDict[tuple[str, ...], SmoothCurve]] = weakref.WeakKeyDictionary()
_smoothed_lock = threading.Lock()


def smooth_curve(world: World, regions: Sequence[str]) -> SmoothCurve:
    """Dense samples of the convex restriction's curve and its arc length, or None if the solver fails
    or drifts outside.

    The restriction is a pure function of the (immutable) world and the region sequence, and the dearest
    step of planning, so recent results are remembered per world: a server answering many users replans
    the same routes often.
    """
    key = tuple(regions)
    with _smoothed_lock:
        remembered = _smoothed.setdefault(world, OrderedDict())
        if key in remembered:
            remembered.move_to_end(key)
            return remembered[key]
    curve = _solve_smooth_curve(world, key)
    with _smoothed_lock:
        remembered[key] = curve
        if len(remembered) > SMOOTHED_PER_WORLD:
            remembered.popitem(last=False)
    return curve


def _solve_smooth_curve(world: World, regions: tuple[str, ...]) -> SmoothCurve:
    from clarinav.planning.restriction import convex_restriction

    pieces = convex_restriction(world, regions, world.start_point, world.region(regions[-1]).center)
    if pieces is None:
        return None
    points, visits = sample_pieces(pieces)
    if not all(world.region(regions[v]).contains(p) for p, v in zip(points, visits, strict=True)):
        return None
    return (tuple((float(x), float(y)) for x, y in points), tuple(visits)), curve_length(pieces)


def _candidate_count(entry_nodes: int, automaton: LetterAutomaton) -> int:
    """How many region sequences to propose: `ROUTE_CANDIDATES`, fewer on large product graphs."""
    product_nodes = entry_nodes * int(automaton.live.sum())
    return max(2, min(ROUTE_CANDIDATES, PRODUCT_NODES_PER_SEARCH * ROUTE_CANDIDATES // max(product_nodes, 1)))


def _region_sequences(world: World, node_region: np.ndarray, found: list[ProductPath],
                      automaton: LetterAutomaton) -> list[tuple[str, ...]]:
    """The candidates' region sequences, each followed by its shortest accepted prefix and its best
    one-region extension, cheapest first, without repeats; candidates more than `ROUTE_SLACK` times the
    best polyline are dropped."""
    ids = world.ids
    sequences: list[tuple[str, ...]] = []
    for path in found:
        if path.cost > ROUTE_SLACK * found[0].cost + 1e-9:
            break
        regions = tuple(ids[node_region[n]] for n in path.nodes)
        sequences += [regions, *_accepted_prefix(automaton, regions), *_accepted_extension(world, automaton, regions)]
    return list(dict.fromkeys(sequences))


def _accepted_extension(world: World, automaton: LetterAutomaton, regions: tuple[str, ...]) -> list[tuple[str, ...]]:
    """`regions` plus the neighbour that ends the polyline soonest while the DFA still accepts.

    A curve must end at the final region's centre; dipping `visit_depth` into the goal and stopping at
    the centre of the region it came from (or another neighbour) is often shorter, which the entry
    graph's stop cost cannot see (it would have to pay the U-turn's depth and the neighbour's centre).
    """
    state = automaton.initial
    for region in regions:
        state = automaton.after(state, region)
    last = regions[-1]
    arrival = np.asarray(world.door(regions[-2], last).midpoint if len(regions) > 1 else world.start_point)
    best: tuple[float, str] | None = None
    for other in world.neighbours(last):
        if other in world.forbidden or not automaton.accepting[automaton.after(state, other)]:
            continue
        door = np.asarray(world.door(last, other).midpoint)
        length = float(np.linalg.norm(door - arrival) + np.linalg.norm(np.asarray(world.region(other).center) - door))
        if best is None or length < best[0]:
            best = (length, other)
    return [] if best is None else [(*regions, best[1])]


def _within_budget(sequences: list[tuple[str, ...]]) -> list[tuple[str, ...]]:
    """The leading `SMOOTHED_ROUTES` sequences, fewer if their visits add up to more than `SMOOTHED_VISITS`
    (always the first). Over 233 plans on the example maps (7.4 candidates on average) the shortest curve
    came from one of the first five in all but 3, which lose at most 0.97 % against smoothing every
    candidate (mean 0.006 %; the first three alone lose up to 6.2 %)."""
    chosen, visits = [], 0
    for regions in sequences[:SMOOTHED_ROUTES]:
        visits += len(regions)
        if chosen and visits > SMOOTHED_VISITS:
            break
        chosen.append(regions)
    return chosen


def _accepted_prefix(automaton: LetterAutomaton, regions: tuple[str, ...]) -> list[tuple[str, ...]]:
    """The shortest prefix of `regions` the DFA already accepts, if shorter than the whole trace.

    The cheapest polyline sometimes ends one region past the goal (stopping at that region's centre is
    nearer), which a curve that must reach into each region it visits may pay more for; the curve
    through the prefix is then the better plan.
    """
    state = automaton.initial
    for length, region in enumerate(regions[:-1], start=1):
        state = automaton.after(state, region)
        if automaton.accepting[state]:
            return [regions[:length]]
    return []


def _smoothest(world: World, candidates: list[tuple[str, ...]]) -> Curve | None:
    """The candidate region sequence whose convex restriction gives the shortest curve."""
    best: Curve | None = None
    for regions in candidates:
        curve = smooth_curve(world, regions)
        if curve is not None and (best is None or curve[1] < best[2]):
            best = (regions, *curve)
    return best


def _gcs(world: World, automaton: LetterAutomaton, smooth: bool,
         discrete: list[tuple[str, ...]]) -> tuple[Curve, float] | None:
    """Relax, round, and keep the cheapest region sequence among the rounded ones and the discrete
    search's candidates (rounding samples paths at random and can miss them)."""
    from clarinav.planning.gcs import solve_gcs

    solution = solve_gcs(world, automaton)
    if solution is None:
        return None
    candidates = list(dict.fromkeys([*solution.candidates, *discrete]))
    if smooth:
        best = _smoothest(world, candidates)
    else:
        polylines = [(r, polyline_waypoints(world, r)) for r in candidates]
        best = min(((r, w, polyline_length(np.asarray(w[0]))) for r, w in polylines), key=lambda c: c[2])
    return None if best is None else (best, solution.lower_bound)


def _drake_available() -> bool:
    try:
        import pydrake.solvers  # noqa: F401
    except ImportError:
        return False
    return True


class _Timer:
    """Wall-clock milliseconds per phase, plus the total."""

    def __init__(self) -> None:
        self.began = time.perf_counter()
        self.phases: dict[str, float] = {}

    @contextmanager
    def __call__(self, phase: str) -> Iterator[None]:
        began = time.perf_counter()
        try:
            yield
        finally:
            self.phases[phase] = (time.perf_counter() - began) * 1000.0

    def finish(self) -> dict[str, float]:
        return {**self.phases, "total": (time.perf_counter() - self.began) * 1000.0}
