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

import time
from collections.abc import Iterator, Sequence
from contextlib import contextmanager
from itertools import pairwise

import numpy as np

from clarinav.errors import InputError
from clarinav.ltl import Formula, simplify, to_spot
from clarinav.ltl.omega import ends_whenever_satisfiable, stop_formula, to_buchi
from clarinav.planning.automaton import world_automaton
from clarinav.planning.bezier import curve_length, polyline_length, sample_pieces
from clarinav.planning.ending import end_point
from clarinav.planning.entry_graph import EntryGraph, Start, entry_graph
from clarinav.planning.explain import explain_infeasible, explain_no_lasso
from clarinav.planning.labels import region_atoms
from clarinav.planning.lasso import Lasso, lasso_candidates, region_classes
from clarinav.planning.memo import WorldMemo
from clarinav.planning.product_search import LetterAutomaton, ProductPath, candidate_paths
from clarinav.planning.result import Plan
from clarinav.planning.spec import resolve_formula
from clarinav.timing import add_time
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
LASSO_CANDIDATES = 4             # distinct lassos proposed for a task that never ends
LASSO_SMOOTHED = 3               # of which at most this many (within ROUTE_SLACK of the best) are smoothed

Waypoints = tuple[tuple[tuple[float, float], ...], tuple[int, ...]]
Curve = tuple[tuple[str, ...], Waypoints, float]    # regions, waypoints, arc length


def plan(world: World, formula: Formula | str, *, method: str = "discrete", smooth: bool = True,
         start_region: str | None = None, start_point: Sequence[float] | None = None) -> Plan:
    """Plan a path for `formula` (text in Spot syntax, or a Formula) over `world`'s region ids.

    The plan starts at the world's start unless `start_region` and/or `start_point` say otherwise (a
    robot that has moved: a region alone starts at its centre, a point alone in the region containing
    it). A task that can end is planned to end (the robot stops in its last region the moment the task
    is complete); otherwise the plan is a lasso whose `cycle` repeats forever (docs/planning.md).
    """
    if method not in METHODS:
        raise InputError(f"unknown planning method '{method}' (use one of: {', '.join(METHODS)})")
    timer = _Timer()
    begin = resolve_start(world, start_region, start_point)
    with timer("parse"):
        normalised = simplify(resolve_formula(world, formula))
        text = to_spot(normalised)
    with timer("dfa"):
        dfa, automaton = world_automaton(simplify(stop_formula(normalised)), world)
    with timer("search"):
        graph = entry_graph(world, start=begin)
        found = candidate_paths(graph, automaton, _candidate_count(graph.num_nodes, automaton)
                                if smooth or method == "gcs" else 1)
    if found:
        return _finite_plan(world, begin, automaton, graph, found, method, smooth, text, dfa.num_states, timer)
    buchi = None
    if not ends_whenever_satisfiable(normalised):
        with timer("buchi"):
            buchi = to_buchi(normalised, region_atoms(world))
        with timer("lasso"):
            lassos = lasso_candidates(graph, buchi, region_classes(buchi, region_atoms(world)), LASSO_CANDIDATES)
        if lassos:
            return _lasso_plan(world, begin, graph, lassos, method, smooth, text, dfa.num_states, timer)
    with timer("explain"):
        if buchi is None or not dfa.is_empty():
            reason = explain_infeasible(world, normalised.atoms(), automaton, begin)
        else:
            reason = explain_no_lasso(world, normalised.atoms(), buchi, begin)
    return Plan(satisfiable=False, ltl=text, reason=reason, dfa_states=dfa.num_states, time_ms=timer.finish())


def resolve_start(world: World, region: str | None = None, point: Sequence[float] | None = None) -> Start:
    """The start of a plan: the world's, or the given region (at its centre) and/or point (in its region)."""
    if region is None and point is None:
        return Start.of(world)
    if point is not None:
        xy = tuple(float(v) for v in point)
        if len(xy) != 2 or not all(np.isfinite(xy)):
            raise InputError(f"the start point must be two finite numbers x, y, got {tuple(point)!r}")
        if region is None:
            found = world.region_at(xy)
            if found is None:
                raise InputError(f"the start point ({xy[0]:g}, {xy[1]:g}) is not inside any region of world "
                                 f"'{world.name}'")
            region = found.id
        elif not world.region(region).contains(xy):
            raise InputError(f"the start point ({xy[0]:g}, {xy[1]:g}) is not inside the start region '{region}'")
    else:
        xy = world.region(region).center  # type: ignore[arg-type]
    if region in world.forbidden:
        raise InputError(f"the start region '{region}' is forbidden in world '{world.name}'")
    return Start(str(region), (float(xy[0]), float(xy[1])))


def _finite_plan(world: World, begin: Start, automaton: LetterAutomaton, graph: EntryGraph,
                 found: list[ProductPath], method: str, smooth: bool, text: str, dfa_states: int,
                 timer: _Timer) -> Plan:
    """A plan for a task that ends: the cheapest of the proposed traces, smoothed (or solved by GCS)."""
    routes = _region_sequences(world, graph.node_region, found)
    regions = routes[0]
    warnings: list[str] = []
    lower_bound = None
    planner = POLYLINE
    waypoints = polyline_waypoints(world, regions, begin)
    cost = polyline_length(np.asarray(waypoints[0]))
    if (smooth or method == "gcs") and not _drake_available():
        warnings.append("pydrake is not installed: returning the door-midpoint polyline, not a smooth "
                        "trajectory" + (" or a GCS solve" if method == "gcs" else ""))
    elif method == "gcs":
        with timer("gcs"):
            outcome = _gcs(world, automaton, smooth, routes, begin)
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
            curve = _smoothest(world, _within_budget(routes), begin)
        if curve is None:
            warnings.append("the convex restriction failed; returning the door-midpoint polyline")
        else:
            regions, waypoints, cost = curve
            planner = RESTRICTION
    points, _ = waypoints
    return Plan(satisfiable=True, ltl=text, regions=regions, waypoints=points,
                cost=cost, lower_bound=lower_bound, planner=planner,
                dfa_states=dfa_states, time_ms=timer.finish(), warnings=tuple(warnings),
                waypoint_visits=waypoints[1])


def _lasso_plan(world: World, begin: Start, graph: EntryGraph, lassos: list[Lasso], method: str, smooth: bool,
                text: str, dfa_states: int, timer: _Timer) -> Plan:
    """A plan for a task that never ends: the cheapest lasso (prefix + one lap), smoothed as one curve."""
    ids = world.ids
    routes = [(tuple(ids[graph.node_region[n]] for n in lasso.stem),
               tuple(ids[graph.node_region[n]] for n in lasso.loop)) for lasso in lassos]
    routes = [routes[i] for i, lasso in enumerate(lassos) if lasso.cost <= ROUTE_SLACK * lassos[0].cost + 1e-9]
    warnings: list[str] = []
    if method == "gcs":
        warnings.append("GCS plans tasks that end; this task never ends, so its lasso is smoothed by the "
                        "convex restriction and has no lower bound")
    regions, cycle = routes[0]
    planner = POLYLINE
    prefix = polyline_waypoints(world, regions, begin, loop_into=cycle[0])
    lap = loop_waypoints(world, cycle)
    cost, cycle_cost = polyline_length(np.asarray(prefix[0])), polyline_length(np.asarray(lap[0]))
    if smooth or method == "gcs":
        if not _drake_available():
            warnings.append("pydrake is not installed: returning the door-midpoint polyline, not a smooth trajectory")
        else:
            with timer("smooth"):
                best = None
                for route in routes[:LASSO_SMOOTHED]:
                    curve = smooth_curve(world, route[0], begin, route[1])
                    if curve is not None and (best is None or curve[1] + curve[3] < best[1][1] + best[1][3]):
                        best = (route, curve)
            if best is None:
                warnings.append("the convex restriction failed; returning the door-midpoint polyline")
            else:
                (regions, cycle), (prefix, cost, lap, cycle_cost) = best
                planner = RESTRICTION
    return Plan(satisfiable=True, ltl=text, regions=regions, waypoints=prefix[0], cost=cost, planner=planner,
                dfa_states=dfa_states, time_ms=timer.finish(), warnings=tuple(warnings),
                waypoint_visits=prefix[1], cycle=cycle, cycle_waypoints=lap[0], cycle_cost=cycle_cost,
                cycle_waypoint_visits=lap[1])


def polyline_waypoints(world: World, regions: Sequence[str], start: Start | None = None,
                       loop_into: str | None = None) -> Waypoints:
    """Start point, the midpoint of each door crossed, then the stop point in the final region (or, for a
    lasso's prefix, the midpoint of the door into the loop's first region `loop_into`)."""
    begin = start or Start.of(world)
    points = [begin.point]
    points += [world.door(a, b).midpoint for a, b in pairwise(regions)]
    points.append(end_point(world, regions[-1], points[-1]) if loop_into is None
                  else world.door(regions[-1], loop_into).midpoint)
    visits = (0, *range(len(regions) - 1), len(regions) - 1)
    return tuple((float(x), float(y)) for x, y in points), visits


def loop_waypoints(world: World, cycle: Sequence[str]) -> Waypoints:
    """One lap as a closed polyline through door midpoints, from the door into `cycle[0]` back to it."""
    closing = world.door(cycle[-1], cycle[0]).midpoint
    points = [closing, *(world.door(a, b).midpoint for a, b in pairwise(cycle)), closing]
    visits = (0, *range(len(cycle) - 1), len(cycle) - 1)
    return tuple((float(x), float(y)) for x, y in points), visits


SmoothCurve = tuple[Waypoints, float, Waypoints, float] | None     # prefix, its length, one lap, its length
_smoothed: WorldMemo[SmoothCurve] = WorldMemo(lambda: SMOOTHED_PER_WORLD)


def smooth_curve(world: World, regions: Sequence[str], start: Start | None = None,
                 cycle: Sequence[str] = ()) -> SmoothCurve:
    """Dense samples of the convex restriction's curve and its arc length (for a lasso also one lap's),
    or None if the solver fails or drifts outside.

    The restriction is a pure function of the (immutable) world, the start and the region sequence, and
    the dearest step of planning, so recent results are remembered per world: a server answering many
    users replans the same routes often.
    """
    key = (start or Start.of(world), tuple(regions), tuple(cycle))
    return _smoothed.get(world, key, lambda: _solve_smooth_curve(world, *key))


def _solve_smooth_curve(world: World, start: Start, regions: tuple[str, ...], cycle: tuple[str, ...]) -> SmoothCurve:
    from clarinav.planning.restriction import convex_restriction

    visits = regions + cycle
    arrival = world.door(regions[-2], regions[-1]).midpoint if len(regions) > 1 else start.point
    goal = None if cycle else end_point(world, regions[-1], arrival)
    pieces = convex_restriction(world, visits, start.point, goal, loop_from=len(regions) if cycle else None)
    if pieces is None:
        return None
    parts = (pieces[:len(regions)], pieces[len(regions):]) if cycle else (pieces, ())
    sampled = []
    for part, names in zip(parts, (regions, cycle), strict=True):
        if not part:
            sampled.append((((), ()), 0.0))
            continue
        points, owners = sample_pieces(part)
        if not _inside(world, names, points, np.asarray(owners)):
            return None
        sampled.append(((tuple(map(tuple, points.tolist())), tuple(owners)), curve_length(part)))
    (prefix, length), (lap, lap_length) = sampled
    return prefix, length, lap, lap_length


def _inside(world: World, regions: Sequence[str], points: np.ndarray, owners: np.ndarray,
            tolerance: float = 1e-7) -> bool:
    """Whether every sampled point lies in the (closed) region of the visit it belongs to."""
    for visit in np.unique(owners):
        a, b = world.region(regions[visit]).halfspaces
        if np.any(points[owners == visit] @ a.T > b + tolerance):
            return False
    return True


def _candidate_count(entry_nodes: int, automaton: LetterAutomaton) -> int:
    """How many region sequences to propose: `ROUTE_CANDIDATES`, fewer on large product graphs."""
    product_nodes = entry_nodes * int(automaton.live.sum())
    return max(2, min(ROUTE_CANDIDATES, PRODUCT_NODES_PER_SEARCH * ROUTE_CANDIDATES // max(product_nodes, 1)))


def _region_sequences(world: World, node_region: np.ndarray, found: list[ProductPath]) -> list[tuple[str, ...]]:
    """The candidates' region sequences, cheapest first, without repeats; candidates more than
    `ROUTE_SLACK` times the best polyline are dropped."""
    ids = world.ids
    sequences: list[tuple[str, ...]] = []
    for path in found:
        if path.cost > ROUTE_SLACK * found[0].cost + 1e-9:
            break
        sequences.append(tuple(ids[node_region[n]] for n in path.nodes))
    return list(dict.fromkeys(sequences))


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


def _smoothest(world: World, candidates: list[tuple[str, ...]], start: Start) -> Curve | None:
    """The candidate region sequence whose convex restriction gives the shortest curve."""
    best: Curve | None = None
    for regions in candidates:
        curve = smooth_curve(world, regions, start)
        if curve is not None and (best is None or curve[1] < best[2]):
            best = (regions, curve[0], curve[1])
    return best


def _gcs(world: World, automaton: LetterAutomaton, smooth: bool,
         discrete: list[tuple[str, ...]], start: Start) -> tuple[Curve, float] | None:
    """Relax, round, and keep the cheapest region sequence among the rounded ones and the discrete
    search's candidates (rounding samples paths at random and can miss them)."""
    from clarinav.planning.gcs import solve_gcs

    solution = solve_gcs(world, automaton, start)
    if solution is None:
        return None
    candidates = list(dict.fromkeys([*solution.candidates, *discrete]))
    if smooth:
        best = _smoothest(world, candidates, start)
    else:
        polylines = [(r, polyline_waypoints(world, r, start)) for r in candidates]
        best = min(((r, w, polyline_length(np.asarray(w[0]))) for r, w in polylines), key=lambda c: c[2])
    return None if best is None else (best, solution.lower_bound)


def _drake_available() -> bool:
    try:
        import pydrake.solvers  # noqa: F401
    except ImportError:
        return False
    return True


class _Timer:
    """Wall-clock milliseconds per phase, plus the total; each phase also goes to the current request's
    recorder as `plan.<phase>` (`clarinav.timing`), so a server's log says where a slow plan spent its time."""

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
            add_time(f"plan.{phase}", self.phases[phase])

    def finish(self) -> dict[str, float]:
        return {**self.phases, "total": (time.perf_counter() - self.began) * 1000.0}
