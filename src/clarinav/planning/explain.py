"""Why no plan exists, in one sentence a person can act on.

Checked in order, each a cause the user can fix: the formula is unsatisfiable on every trace; it is
already violated in the start region; it needs a forbidden region itself; it could be satisfied if
forbidden regions could be crossed (then: which region cannot be reached without entering which
forbidden region); it forbids regions that are the
only way to something it needs; otherwise, where the robot can go without breaking it, and which moves
would break it.
"""

from __future__ import annotations

from collections import deque
from collections.abc import Iterable

import numpy as np

from clarinav.ltl.omega import Buchi
from clarinav.planning.entry_graph import Start, entry_graph
from clarinav.planning.labels import region_atoms
from clarinav.planning.lasso import lasso_candidates, region_classes
from clarinav.planning.product_search import LetterAutomaton, shortest_accepted_path
from clarinav.world import World

UNSATISFIABLE = ("the formula is unsatisfiable on any trace: no sequence of regions satisfies it "
                 "(the robot is in exactly one region at a time)")


def explain_infeasible(world: World, atoms: Iterable[str], automaton: LetterAutomaton,
                       begin: Start | None = None) -> str:
    """The reason no path from the start satisfies the formula (call only when the search found none)."""
    begin = begin or Start.of(world)
    ids = world.ids
    if not automaton.live[automaton.table[automaton.initial]].any():
        return UNSATISFIABLE
    start = begin.region
    if not automaton.live[automaton.after(automaton.initial, start)]:
        return (f"the formula is violated from the start: the robot starts in '{start}' "
                f"({world.region(start).name}) and no continuation can satisfy it")

    allowed = np.array([r not in world.forbidden for r in ids])
    if world.forbidden and not _satisfiable_with(automaton, allowed):
        return _requires_forbidden(world, atoms)
    graph = entry_graph(world, frozenset(), begin)
    unrestricted = shortest_accepted_path(graph, automaton)
    if unrestricted is not None:
        trace = [ids[graph.node_region[n]] for n in unrestricted.nodes]
        return _through_forbidden(world, trace, start)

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
    return _frontier(world, automaton, start)


def explain_no_lasso(world: World, atoms: Iterable[str], buchi: Buchi, begin: Start | None = None) -> str:
    """The reason no never-ending plan satisfies a formula that no plan that ends can satisfy either."""
    begin = begin or Start.of(world)
    start = begin.region
    classes = region_classes(buchi, region_atoms(world))
    if not _buchi_nonempty(buchi, {buchi.initial}, range(len(buchi.letter_classes))):
        return UNSATISFIABLE
    after_start = {t for s, c, t in buchi.transitions if s == buchi.initial and c == classes[world.ids.index(start)]}
    if not _buchi_nonempty(buchi, after_start, range(len(buchi.letter_classes))):
        return (f"the formula is violated from the start: the robot starts in '{start}' "
                f"({world.region(start).name}) and no continuation can satisfy it")
    ids = world.ids
    unrestricted = entry_graph(world, frozenset(), begin)
    loops = lasso_candidates(unrestricted, buchi, classes, 1)
    if loops:
        trace = [ids[unrestricted.node_region[n]] for n in (*loops[0].stem, *loops[0].loop)]
        culprits = list(dict.fromkeys(r for r in trace if r in world.forbidden))
        return (f"the task never ends, and every loop of moves that satisfies it forever enters a forbidden "
                f"region: the cheapest enters {_names(world, culprits)}")
    unreachable = sorted(a for a in set(atoms) & set(ids) if a not in world.reachable(start))
    if unreachable:
        atom = unreachable[0]
        return f"'{atom}' ({world.region(atom).name}) cannot be reached from the start region '{start}'"
    return (f"the task never ends, and no loop of moves reachable from the start region '{start}' satisfies "
            f"it forever on this map (the robot moves to another region at every step; it can only stay "
            f"put once a task is complete)")


def _buchi_nonempty(buchi: Buchi, states: Iterable[int], classes: Iterable[int]) -> bool:
    """Whether some accepting state on a cycle is reachable from `states` reading letters of `classes`
    (region adjacency ignored): the formula has a model at all from there."""
    allowed = set(classes)
    successors: dict[int, set[int]] = {}
    for s, c, t in buchi.transitions:
        if c in allowed:
            successors.setdefault(s, set()).add(t)

    def reach(sources: Iterable[int]) -> set[int]:
        seen = set(sources)
        queue = deque(seen)
        while queue:
            for t in successors.get(queue.popleft(), ()):
                if t not in seen:
                    seen.add(t)
                    queue.append(t)
        return seen

    reachable = reach(states)
    return any(q in reach(successors.get(q, ())) for q in reachable & buchi.accepting)


def _frontier(world: World, automaton: LetterAutomaton, start: str) -> str:
    """Where the robot can go while the formula can still be satisfied, and which moves would break it."""
    first = (start, automaton.after(automaton.initial, start))
    seen = {first}
    queue = deque([first])
    breaking: set[str] = set()
    while queue:
        region, state = queue.popleft()
        for other in world.neighbours(region):
            if other in world.forbidden:
                continue
            following = (other, automaton.after(state, other))
            if not automaton.live[following[1]]:
                breaking.add(other)
            elif following not in seen:
                seen.add(following)
                queue.append(following)
    visited = sorted({region for region, _ in seen})
    breaking -= set(visited)
    shown = ", ".join(f"'{r}'" for r in visited[:8]) + (" ..." if len(visited) > 8 else "")
    text = (f"no route from the start region '{start}' satisfies the formula: while it can still be "
            f"satisfied the robot can only move among {shown}")
    if breaking:
        text += f", and entering {_names(world, sorted(breaking))} would violate it"
    return text


def _satisfiable_with(automaton: LetterAutomaton, allowed: np.ndarray) -> bool:
    """Whether some trace of `allowed` regions (connected or not) is accepted."""
    columns = automaton.table[:, allowed]
    seen = {automaton.initial}
    queue = deque([automaton.initial])
    while queue:
        for following in {int(q) for q in columns[queue.popleft()]}:
            if automaton.accepting[following]:
                return True
            if following not in seen:
                seen.add(following)
                queue.append(following)
    return False


def _requires_forbidden(world: World, atoms: Iterable[str]) -> str:
    named = sorted(set(atoms) & world.forbidden)
    if named:
        return f"the formula requires entering the forbidden {_names(world, named)}"
    return "the formula can only be satisfied by entering a forbidden region"


def _through_forbidden(world: World, trace: list[str], start: str) -> str:
    """Explain a trace that would satisfy the formula but enters forbidden regions."""
    first = next(i for i, r in enumerate(trace) if r in world.forbidden)
    after = next((i for i in range(first, len(trace)) if trace[i] not in world.forbidden), None)
    if after is None:
        return f"the formula can only be satisfied by ending in the forbidden {_names(world, [trace[-1]])}"
    target = trace[after]
    if target not in world.reachable(start):
        route = _route(world, start, target, blocked=frozenset()) or trace[:after + 1]
        culprits = [r for r in route if r in world.forbidden]
        return (f"'{target}' ({world.region(target).name}) cannot be reached from the start "
                f"'{start}' without entering the forbidden {_names(world, culprits)}")
    culprits = list(dict.fromkeys(r for r in trace if r in world.forbidden))
    return (f"every path that satisfies the formula enters a forbidden region: the shortest enters "
            f"{_names(world, culprits)} from '{trace[first - 1]}'")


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
