"""Shortest path in the product of a DFA with the entry graph: the cheapest trace the DFA accepts.

A product node is (entry-graph node, DFA state after reading the region the robot is in). Only DFA
states that can still reach acceptance (`live`) get nodes, so dead ends are never expanded, and accepting
nodes have no way out: the robot stops the moment the task is complete, so a trace never passes through
a goal it could have stopped in (the plan ends inside the last place the task asks to reach). The product
is built with NumPy and searched with SciPy's compiled Dijkstra (`scipy.sparse.csgraph`), which keeps a
1,000-region map to a few milliseconds; a Python heap would be an order of magnitude slower.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import dijkstra

from clarinav.planning.entry_graph import START_NODE, EntryGraph

ROUTE_PENALTY = 1.5


@dataclass(frozen=True)
class LetterAutomaton:
    """A DFA over a world's regions as arrays: `table[q, r]` is the state after reading region index r."""

    table: np.ndarray       # (Q, R) int
    initial: int
    accepting: np.ndarray   # (Q,) bool
    live: np.ndarray        # (Q,) bool
    column: dict[str, int]  # region id -> r

    def after(self, state: int, region: str) -> int:
        """The state after reading `region` in `state`."""
        return int(self.table[state, self.column[region]])

    @property
    def num_states(self) -> int:
        return self.table.shape[0]


@dataclass(frozen=True)
class ProductPath:
    """The entry-graph nodes visited (the first is the start) and their entry-graph cost."""

    nodes: tuple[int, ...]
    cost: float


def shortest_accepted_path(graph: EntryGraph, automaton: LetterAutomaton) -> ProductPath | None:
    """The cheapest trace from the start that ends in an accepting state, or None if there is none."""
    product = _Product.build(graph, automaton)
    return None if product is None else product.shortest()


def candidate_paths(graph: EntryGraph, automaton: LetterAutomaton, count: int,
                    penalty: float = ROUTE_PENALTY) -> list[ProductPath]:
    """Up to `count` distinct accepted traces, the cheapest first: alternative routes by the penalty method.

    After each search the product edges of the path found cost `penalty` times more, and the search
    runs again; a trace already found is skipped (at most `2 * count` searches). Product edges carry
    the DFA state, so another order of the same goals surfaces as readily as another corridor. (Raising
    every edge into the path's nodes instead was tried: it lost the better goal order on the drone map.)
    Yen's k shortest paths would instead return near-copies of the best trace, at one Dijkstra per node
    of the path. Costs in the result are the true, unpenalised ones.
    """
    product = _Product.build(graph, automaton)
    if product is None:
        return []
    found: dict[tuple[int, ...], ProductPath] = {}
    for _ in range(2 * count):
        path = product.shortest()
        if path is None:
            break
        found.setdefault(path.nodes, product.true_cost(path))
        if len(found) == count:
            break
        product.penalise(path, penalty)
    return sorted(found.values(), key=lambda p: p.cost)


@dataclass
class _Product:
    """The product graph as a CSR matrix whose edge costs `penalise` raises in place."""

    matrix: csr_matrix
    original: np.ndarray
    source: int
    num_states: int
    final_cost: np.ndarray      # stop cost at accepting product nodes, inf elsewhere
    chain_of: dict[int, tuple[int, ...]]
    edge_keys: np.ndarray | None = None   # row * size + column of each stored edge, ascending (CSR, sorted)

    @classmethod
    def build(cls, graph: EntryGraph, automaton: LetterAutomaton) -> _Product | None:
        q_start = int(automaton.table[automaton.initial, graph.node_region[START_NODE]])
        if not automaton.live[q_start]:
            return None
        num_states = automaton.num_states
        live_states = np.flatnonzero(automaton.live)
        head_region = graph.node_region[graph.edge_head]
        next_state = automaton.table[live_states[:, None], head_region[None, :]]    # (L, E)
        keep = automaton.live[next_state] & ~automaton.accepting[live_states][:, None]
        tails = (graph.edge_tail[None, :] * num_states + live_states[:, None])[keep]
        heads = (graph.edge_head[None, :] * num_states + next_state)[keep]
        costs = np.broadcast_to(graph.edge_cost[None, :], keep.shape)[keep]
        size = graph.num_nodes * num_states
        matrix = csr_matrix((costs, (tails, heads)), shape=(size, size))
        matrix.sort_indices()
        node_of = np.arange(size) // num_states
        final_cost = graph.stop_cost[node_of].astype(float)
        final_cost[~automaton.accepting[np.arange(size) % num_states]] = np.inf
        return cls(matrix=matrix, original=matrix.data.copy(), source=START_NODE * num_states + q_start,
                   num_states=num_states, final_cost=final_cost, chain_of={})

    def shortest(self) -> ProductPath | None:
        distance, predecessor = dijkstra(self.matrix, directed=True, indices=self.source,
                                         return_predecessors=True)
        total = distance + self.final_cost
        best = int(np.argmin(total))
        if not np.isfinite(total[best]):
            return None
        chain = [best]
        while chain[-1] != self.source:
            chain.append(int(predecessor[chain[-1]]))
        chain.reverse()
        nodes = tuple(i // self.num_states for i in chain)
        self.chain_of[nodes] = tuple(chain)
        return ProductPath(nodes=nodes, cost=float(total[best]))

    def _entries(self, path: ProductPath) -> np.ndarray:
        """Positions in `matrix.data` of the path's edges: one search of the sorted (row, column) keys."""
        chain = np.asarray(self.chain_of[path.nodes], dtype=np.int64)
        if self.edge_keys is None:
            rows = np.repeat(np.arange(self.matrix.shape[0], dtype=np.int64), np.diff(self.matrix.indptr))
            self.edge_keys = rows * self.matrix.shape[1] + self.matrix.indices
        return np.searchsorted(self.edge_keys, chain[:-1] * self.matrix.shape[1] + chain[1:])

    def true_cost(self, path: ProductPath) -> ProductPath:
        entries = self._entries(path)
        final = self.final_cost[self.chain_of[path.nodes][-1]]
        return ProductPath(nodes=path.nodes, cost=float(self.original[entries].sum() + final))

    def penalise(self, path: ProductPath, factor: float) -> None:
        self.matrix.data[self._entries(path)] *= factor
