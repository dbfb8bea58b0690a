"""Why no plan exists, in one sentence a person can act on.

Checked in order, each a cause the user can fix: the formula is unsatisfiable on every trace; it is
already violated in the start region; it could be satisfied if forbidden regions were allowed (then:
which region cannot be reached without entering which forbidden region); it forbids regions that are the
only way to something it needs; otherwise, the map's connections cannot produce the order it demands.
"""

from __future__ import annotations

from collections import deque
from collections.abc import Iterable

import numpy as np

from clarinav.planning.entry_graph import entry_graph
from clarinav.planning.product_search import LetterAutomaton, shortest_accepted_path
from clarinav.world import World


def explain_infeasible(world: World, atoms: Iterable[str], automaton: LetterAutomaton) -> str:
    """The reason no path from the start satisfies the formula (call only when the search found none)."""
    ids = world.ids
    if not automaton.live[automaton.table[automaton.initial]].any():
        return ("the formula is unsatisfiable on any trace: no sequence of regions satisfies it "
                "(the robot is in exactly one region at a time)")
    start = world.start_region
    if not automaton.live[automaton.table[automaton.initial, ids.index(start)]]:
        return (f"the formula is violated from the start: the robot starts in '{start}' "
                f"({world.region(start).name}) and no continuation can satisfy it")

    unrestricted = shortest_accepted_path(entry_graph(world, frozenset()), automaton)
    if unrestricted is not None:
        graph = entry_graph(world, frozenset())
        trace = [ids[graph.node_region[n]] for n in unrestricted.nodes]
        return _through_forbidden(world, trace)

    banned = _never_allowed(automaton, ids) - {start}
    needed = [a for a in sorted(atoms) if a not in banned and a not in world.forbidden]
    for atom in needed:
        if _route(world, start, atom, blocked=frozenset()) is None:
            return f"'{atom}' ({world.region(atom).name}) is not connected to the start region '{start}' at all"
    for atom in needed:
        blocked = world.forbidden | banned
        if _route(world, start, atom, blocked=blocked) is None:
            route = _route(world, start, atom, blocked=world.forbidden) or []
            culprits = [r for r in route if r in banned]
            if culprits:
                return (f"'{atom}' ({world.region(atom).name}) cannot be reached without entering "
                        f"{_names(world, culprits)}, which the formula forbids")
    return (f"no route through the map's connections from the start region '{start}' satisfies the formula "
            "(the regions it needs cannot be visited in the order it demands)")


def _through_forbidden(world: World, trace: list[str]) -> str:
    """Explain a trace that would satisfy the formula but enters forbidden regions."""
    first = next(i for i, r in enumerate(trace) if r in world.forbidden)
    after = next((i for i in range(first, len(trace)) if trace[i] not in world.forbidden), None)
    if after is None:
        return (f"the formula can only be satisfied by entering the forbidden region '{trace[-1]}' "
                f"({world.region(trace[-1]).name})")
    target = trace[after]
    if target not in world.reachable():
        route = _route(world, world.start_region, target, blocked=frozenset()) or trace[:after + 1]
        culprits = [r for r in route if r in world.forbidden]
        return (f"'{target}' ({world.region(target).name}) cannot be reached from the start "
                f"'{world.start_region}' without entering the forbidden {_names(world, culprits)}")
    culprits = list(dict.fromkeys(r for r in trace if r in world.forbidden))
    return (f"every path that satisfies the formula enters a forbidden region: the shortest goes through "
            f"{_names(world, culprits)} between '{trace[first - 1]}' and '{target}'")


def _never_allowed(automaton: LetterAutomaton, ids: tuple[str, ...]) -> frozenset[str]:
    """Regions whose every transition from a live state leads to a dead one: the formula forbids them."""
    live_rows = automaton.table[np.flatnonzero(automaton.live)]
    dead_everywhere = ~automaton.live[live_rows].any(axis=0)
    return frozenset(ids[i] for i in np.flatnonzero(dead_everywhere))


def _route(world: World, source: str, target: str, blocked: frozenset[str]) -> list[str] | None:
    """Fewest-moves route between two regions that avoids `blocked` (source and target excepted)."""
    parent: dict[str, str | None] = {source: None}
    queue = deque([source])
    while queue:
        current = queue.popleft()
        if current == target:
            route = [current]
            while parent[route[-1]] is not None:
                route.append(parent[route[-1]])  # type: ignore[arg-type]
            return route[::-1]
        for other in world.neighbours(current):
            if other not in parent and (other not in blocked or other == target):
                parent[other] = current
                queue.append(other)
    return None


def _names(world: World, region_ids: list[str]) -> str:
    unique = list(dict.fromkeys(region_ids))
    described = [f"'{r}' ({world.region(r).name})" for r in unique]
    noun = "region" if len(unique) == 1 else "regions"
    return f"{noun} {', '.join(described)}"
