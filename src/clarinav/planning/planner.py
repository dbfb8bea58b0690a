"""`plan(world, formula)`: a path through the map that provably satisfies an LTLf formula.

Discrete search over the product of the formula's DFA with the world (exact door-midpoint polyline
costs) picks the region sequence; the convex restriction then fits a smooth curve inside those regions.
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
from clarinav.planning.automaton import world_automaton
from clarinav.planning.bezier import polyline_length, sample_pieces
from clarinav.planning.entry_graph import entry_graph
from clarinav.planning.explain import explain_infeasible
from clarinav.planning.product_search import LetterAutomaton, shortest_accepted_path
from clarinav.planning.result import Plan
from clarinav.planning.spec import resolve_formula
from clarinav.world import World

METHODS = ("discrete", "gcs")
POLYLINE = "discrete search (door-midpoint polyline)"
RESTRICTION = "discrete search + convex restriction (Bezier, Clarabel)"
GCS = "GCS over the product graph (Clarabel relaxation + rounding)"

Waypoints = tuple[tuple[tuple[float, float], ...], tuple[int, ...]]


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
        found = shortest_accepted_path(graph, automaton)
    if found is None:
        with timer("explain"):
            reason = explain_infeasible(world, normalised.atoms(), automaton)
        return Plan(satisfiable=False, ltl=text, reason=reason, dfa_states=dfa.num_states,
                    time_ms=timer.finish())
    ids = world.ids
    regions = tuple(ids[graph.node_region[n]] for n in found.nodes)

    warnings: list[str] = []
    lower_bound = None
    planner = POLYLINE
    waypoints = polyline_waypoints(world, regions)
    if (smooth or method == "gcs") and not _drake_available():
        warnings.append("pydrake is not installed: returning the door-midpoint polyline, not a smooth "
                        "trajectory" + (" or a GCS solve" if method == "gcs" else ""))
    elif method == "gcs":
        with timer("gcs"):
            outcome = _gcs(world, automaton, smooth, [regions, *_accepted_prefix(automaton, regions)])
        if outcome is None:
            warnings.append("the GCS solve failed; returning the discrete search's polyline")
        elif smooth:
            regions, waypoints, lower_bound = outcome
            planner = GCS
        else:
            regions, waypoints, _ = outcome
            planner = GCS + ", door-midpoint polyline"
            warnings.append("no lower bound with --no-smooth: the GCS bound holds for smooth trajectories only")
    elif smooth:
        with timer("smooth"):
            curve = _smoothest(world, [regions, *_accepted_prefix(automaton, regions)])
        if curve is None:
            warnings.append("the convex restriction failed; returning the door-midpoint polyline")
        else:
            regions, waypoints = curve
            planner = RESTRICTION
    points, _ = waypoints
    return Plan(satisfiable=True, ltl=text, regions=regions, waypoints=points,
                cost=polyline_length(np.asarray(points)), lower_bound=lower_bound, planner=planner,
                dfa_states=dfa.num_states, time_ms=timer.finish(), warnings=tuple(warnings),
                waypoint_visits=waypoints[1])


def polyline_waypoints(world: World, regions: Sequence[str]) -> Waypoints:
    """Start point, the midpoint of each door crossed, the centre of the final region."""
    points = [tuple(map(float, world.start_point))]
    points += [world.door(a, b).midpoint for a, b in pairwise(regions)]
    points.append(world.region(regions[-1]).center)
    visits = (0, *range(len(regions) - 1), len(regions) - 1)
    return tuple((float(x), float(y)) for x, y in points), visits


def smooth_waypoints(world: World, regions: Sequence[str]) -> Waypoints | None:
    """Dense samples of the convex restriction's curve, or None if the solver fails or drifts outside."""
    from clarinav.planning.restriction import convex_restriction

    pieces = convex_restriction(world, regions, world.start_point, world.region(regions[-1]).center)
    if pieces is None:
        return None
    points, visits = sample_pieces(pieces)
    if not all(world.region(regions[v]).contains(p) for p, v in zip(points, visits, strict=True)):
        return None
    return tuple((float(x), float(y)) for x, y in points), tuple(visits)


def _accepted_prefix(automaton: LetterAutomaton, regions: tuple[str, ...]) -> list[tuple[str, ...]]:
    """The shortest prefix of `regions` the DFA already accepts, if shorter than the whole trace.

    The polyline cost lets a trace step back out through the door it came in at no cost, so the
    cheapest polyline sometimes ends one region past the goal, which a curve that must go into each
    region it visits pays for; the curve through the prefix is then the better plan.
    """
    state = automaton.initial
    for length, region in enumerate(regions[:-1], start=1):
        state = automaton.after(state, region)
        if automaton.accepting[state]:
            return [regions[:length]]
    return []


def _smoothest(world: World, candidates: list[tuple[str, ...]]) -> tuple[tuple[str, ...], Waypoints] | None:
    """The candidate region sequence whose convex restriction gives the shortest curve."""
    best: tuple[float, tuple[str, ...], Waypoints] | None = None
    for regions in candidates:
        waypoints = smooth_waypoints(world, regions)
        if waypoints is not None:
            cost = polyline_length(np.asarray(waypoints[0]))
            if best is None or cost < best[0]:
                best = (cost, regions, waypoints)
    return None if best is None else (best[1], best[2])


def _gcs(world: World, automaton: LetterAutomaton, smooth: bool,
         discrete: list[tuple[str, ...]]) -> tuple[tuple[str, ...], Waypoints, float] | None:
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
        best = min(((r, polyline_waypoints(world, r)) for r in candidates),
                   key=lambda pair: polyline_length(np.asarray(pair[1][0])))
    return None if best is None else (*best, solution.lower_bound)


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
