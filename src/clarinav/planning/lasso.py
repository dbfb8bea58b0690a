"""Cheapest lassos in the product of a Büchi automaton with the entry graph: plans for tasks that never end.

A product node is (entry-graph node, Büchi state after reading the region the robot is in). An infinite
plan is a path from the start to a product node m (the junction) followed by a cycle back to m through
an accepting node p, repeated forever; it costs the polyline of the prefix plus that of one lap. The
cheapest is found exactly: one Dijkstra from the start gives prefix(m) for every m; for each accepting p
that lies on a cycle at all (a non-trivial strongly connected component), a Dijkstra from p and one on
the reversed graph give dist(p, m) and dist(m, p) for every m, so the best lasso through p minimises
prefix(m) + dist(m, p) + dist(p, m). Letting the junction differ from p matters: forcing the loop to
start at an accepting node would make the prefix run through part of the loop first. Accepting nodes
are processed in batches in order of prefix cost, stopping once prefix(p) (a lower bound on every lasso
through p, by the triangle inequality) cannot beat the best lassos found. SciPy's compiled routines do
the work, as in `clarinav.planning.product_search`. Because m is an entry node (a door, entered in one
direction), the lap re-enters its first region through the door the prefix used, so a smooth curve can
close the loop with the velocity it entered with.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import connected_components, dijkstra

from clarinav.ltl.omega import Buchi
from clarinav.planning.entry_graph import START_NODE, EntryGraph

BATCH = 64                       # accepting nodes whose cycles one reversed Dijkstra call computes


@dataclass(frozen=True)
class Lasso:
    """Entry-graph nodes of the prefix (the first is the start) and of one lap (the first is the loop's
    entry, which the lap returns to), with their polyline costs."""

    stem: tuple[int, ...]
    loop: tuple[int, ...]
    prefix_cost: float
    cycle_cost: float

    @property
    def cost(self) -> float:
        return self.prefix_cost + self.cycle_cost


def region_classes(buchi: Buchi, letters: tuple[str, ...]) -> np.ndarray:
    """The automaton's letter class of each region, from the letters the regions make true."""
    return np.array([buchi.class_of(letter) for letter in letters], dtype=np.int64)


def lasso_candidates(graph: EntryGraph, buchi: Buchi, classes: np.ndarray, count: int) -> list[Lasso]:
    """Up to `count` cheapest lassos with distinct region sequences, the cheapest first; [] if none."""
    product = _product(graph, buchi, classes)
    if product is None:
        return []
    matrix, initial = product
    states = buchi.num_states
    distance, predecessor, _ = dijkstra(matrix, directed=True, indices=initial, min_only=True,
                                        return_predecessors=True)
    accepting = np.zeros(states, dtype=bool)
    accepting[list(buchi.accepting)] = True
    _, component = connected_components(matrix, directed=True, connection="strong")
    on_cycle = np.bincount(component)[component] > 1
    nodes = np.flatnonzero(accepting[np.arange(matrix.shape[0]) % states] & np.isfinite(distance) & on_cycle)
    nodes = nodes[np.argsort(distance[nodes], kind="stable")]
    reverse = matrix.T.tocsr()
    found: dict[tuple[tuple[int, ...], tuple[int, ...]], Lasso] = {}
    for begin in range(0, len(nodes), BATCH):
        ranked = sorted(found.values(), key=lambda lasso: lasso.cost)
        if len(ranked) >= count and distance[nodes[begin]] >= ranked[count - 1].cost:
            break
        batch = nodes[begin:begin + BATCH]
        into, towards = dijkstra(reverse, directed=True, indices=batch, return_predecessors=True)
        out_of, away = dijkstra(matrix, directed=True, indices=batch, return_predecessors=True)
        for row, p in enumerate(batch):
            lasso = _best_through(matrix, distance, predecessor, into[row], towards[row], out_of[row], away[row],
                                  int(p), states)
            if lasso is None:
                continue
            key = (tuple(graph.node_region[list(lasso.stem)]), tuple(graph.node_region[list(lasso.loop)]))
            if key not in found or lasso.cost < found[key].cost:
                found[key] = lasso
    return sorted(found.values(), key=lambda lasso: lasso.cost)[:count]


def _best_through(matrix: csr_matrix, distance: np.ndarray, predecessor: np.ndarray, into: np.ndarray,
                  towards: np.ndarray, out_of: np.ndarray, away: np.ndarray, p: int, states: int) -> Lasso | None:
    """The cheapest lasso whose lap passes through the accepting node p: over every junction m (where the
    prefix ends and the lap begins), prefix(m) + dist(m, p) + dist(p, m); for m = p the shortest
    non-empty cycle through p."""
    successors = matrix.indices[matrix.indptr[p]:matrix.indptr[p + 1]]
    through = matrix.data[matrix.indptr[p]:matrix.indptr[p + 1]] + into[successors]
    total = distance + into + out_of
    total[p] = distance[p] + (through.min() if len(through) else np.inf)
    junction = int(np.argmin(total))
    if not np.isfinite(total[junction]):
        return None
    if junction == p:
        second = int(successors[int(np.argmin(through))])
        lap = [p, *_follow(towards, second, p)]
    else:
        outward = [junction]
        while outward[-1] != p:
            outward.append(int(away[outward[-1]]))
        outward.reverse()
        lap = [*_follow(towards, junction, p), *outward[1:]]
    prefix = [junction]
    while predecessor[prefix[-1]] >= 0:
        prefix.append(int(predecessor[prefix[-1]]))
    prefix.reverse()
    return Lasso(stem=tuple(n // states for n in prefix[:-1]), loop=tuple(n // states for n in lap[:-1]),
                 prefix_cost=float(distance[junction]), cycle_cost=float(total[junction] - distance[junction]))


def _follow(towards: np.ndarray, node: int, target: int) -> list[int]:
    """The nodes from `node` to `target` along the shortest-path tree into `target` (both included)."""
    path = [node]
    while path[-1] != target:
        path.append(int(towards[path[-1]]))
    return path


def _product(graph: EntryGraph, buchi: Buchi, classes: np.ndarray) -> tuple[csr_matrix, np.ndarray] | None:
    """The product as a CSR matrix (node index = entry node * states + Büchi state) and the product
    nodes the start can be in; None when the automaton rejects the start region outright."""
    states = buchi.num_states
    source, letter, target = (np.array(column, dtype=np.int64).reshape(-1)
                              for column in zip(*buchi.transitions, strict=True)) if buchi.transitions else (
        np.zeros(0, dtype=np.int64),) * 3
    start_class = classes[graph.node_region[START_NODE]]
    initial = target[(source == buchi.initial) & (letter == start_class)]
    if not len(initial):
        return None
    head_class = classes[graph.node_region[graph.edge_head]]
    tails, heads, costs = [], [], []
    for c in np.unique(letter):
        edges = np.flatnonzero(head_class == c)
        moves = np.flatnonzero(letter == c)
        tails.append((graph.edge_tail[edges][:, None] * states + source[moves][None, :]).ravel())
        heads.append((graph.edge_head[edges][:, None] * states + target[moves][None, :]).ravel())
        costs.append(np.repeat(graph.edge_cost[edges], len(moves)))
    size = graph.num_nodes * states
    matrix = csr_matrix((np.concatenate(costs), (np.concatenate(tails), np.concatenate(heads))), shape=(size, size))
    matrix.sort_indices()
    return matrix, np.unique(START_NODE * states + initial)
