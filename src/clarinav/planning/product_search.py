"""Shortest path in the product of a DFA with the entry graph: the cheapest trace the DFA accepts.

A product node is (entry-graph node, DFA state after reading the region the robot is in). Only DFA
states that can still reach acceptance (`live`) get nodes, so dead ends are never expanded. The product
is built with NumPy and searched with SciPy's compiled Dijkstra (`scipy.sparse.csgraph`), which keeps a
1,000-region map to a few milliseconds; a Python heap would be an order of magnitude slower.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import dijkstra

from clarinav.planning.entry_graph import START_NODE, EntryGraph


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
    """The entry-graph nodes visited (the first is the start) and the exact polyline length."""

    nodes: tuple[int, ...]
    cost: float


def shortest_accepted_path(graph: EntryGraph, automaton: LetterAutomaton) -> ProductPath | None:
    """The cheapest trace from the start that ends in an accepting state, or None if there is none."""
    q_start = int(automaton.table[automaton.initial, graph.node_region[START_NODE]])
    if not automaton.live[q_start]:
        return None
    num_states = automaton.num_states
    live_states = np.flatnonzero(automaton.live)
    head_region = graph.node_region[graph.edge_head]
    next_state = automaton.table[live_states[:, None], head_region[None, :]]    # (L, E)
    keep = automaton.live[next_state]
    tails = (graph.edge_tail[None, :] * num_states + live_states[:, None])[keep]
    heads = (graph.edge_head[None, :] * num_states + next_state)[keep]
    costs = np.broadcast_to(graph.edge_cost[None, :], keep.shape)[keep]
    size = graph.num_nodes * num_states
    matrix = csr_matrix((costs, (tails, heads)), shape=(size, size))
    source = START_NODE * num_states + q_start
    distance, predecessor = dijkstra(matrix, directed=True, indices=source, return_predecessors=True)

    node_of = np.arange(size) // num_states
    state_of = np.arange(size) % num_states
    total = distance + graph.stop_cost[node_of]
    total[~automaton.accepting[state_of]] = np.inf
    best = int(np.argmin(total))
    if not np.isfinite(total[best]):
        return None
    chain = [best]
    while chain[-1] != source:
        chain.append(int(predecessor[chain[-1]]))
    nodes = tuple(int(node_of[i]) for i in reversed(chain))
    return ProductPath(nodes=nodes, cost=float(total[best]))
