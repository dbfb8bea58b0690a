"""The world as a graph of "where the robot is and how it got there", for exact polyline costs.

A node is either the start (in the start region, at the start point: the world's, or any other) or a
directed door a -> b (in region b, standing at the midpoint of the door it came through). From a node in region b the robot may move
to any connected region c != b, at cost |position - midpoint(b, c)|; stopping costs the distance to the
stop point of `clarinav.planning.ending` (well inside b, on the way from the arrival towards its centre).
So a path through this graph costs the length of the polyline start -> door midpoints -> stop point in
the final region, which a graph over regions alone cannot express. The one exception is leaving b through
the door it came in by: the polyline pays nothing, but a smooth plan must reach `visit_depth(b)` into b
and come back, so that step costs twice the depth. Without it, free out-and-back steps tie with the
real alternatives and crowd them out of the candidate routes. Forbidden regions have no nodes.

Built with NumPy array operations (no Python loop over edges) and cached per world, because the same map
is planned on many times.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from clarinav.planning.bezier import visit_depth
from clarinav.planning.ending import end_points
from clarinav.planning.memo import WorldMemo
from clarinav.world import World

START_NODE = 0
GRAPHS_PER_WORLD = 32            # remembered (blocked, start) variants per world, least recently used dropped


@dataclass(frozen=True)
class Start:
    """Where a plan begins: a region and a point inside it."""

    region: str
    point: tuple[float, float]

    @classmethod
    def of(cls, world: World) -> Start:
        """The world's own start."""
        return cls(world.start_region, (float(world.start_point[0]), float(world.start_point[1])))


@dataclass(frozen=True)
class EntryGraph:
    """Nodes 0 (start) and 1.. (directed doors); edges `tail -> head` with their polyline costs."""

    node_region: np.ndarray      # (N,) region index the robot is in at each node
    node_position: np.ndarray    # (N, 2) where it stands on arrival
    stop_cost: np.ndarray        # (N,) distance from the arrival point to where a plan ending here stops
    edge_tail: np.ndarray        # (E,) node indices
    edge_head: np.ndarray        # (E,) node indices
    edge_cost: np.ndarray        # (E,) metres (polyline length, plus the visit depth on U-turns)

    @property
    def num_nodes(self) -> int:
        return len(self.node_region)


_GRAPHS: WorldMemo[EntryGraph] = WorldMemo(lambda: GRAPHS_PER_WORLD)


def entry_graph(world: World, blocked: frozenset[str] | None = None, start: Start | None = None) -> EntryGraph:
    """The entry graph of `world` avoiding `blocked` regions (default: the world's forbidden ones), with
    its start node at `start` (default: the world's start)."""
    key = (world.forbidden if blocked is None else blocked, start or Start.of(world))
    return _GRAPHS.get(world, key, lambda: _build(world, *key))


def _build(world: World, blocked: frozenset[str], begin: Start) -> EntryGraph:
    ids = world.ids
    index = {region_id: i for i, region_id in enumerate(ids)}
    tails: list[int] = []
    heads: list[int] = []
    midpoints: list[tuple[float, float]] = []
    for pair, door in world.doors.items():
        a, b = tuple(pair)
        if a in blocked or b in blocked:
            continue
        for source, target in ((a, b), (b, a)):
            tails.append(index[source])
            heads.append(index[target])
            midpoints.append(door.midpoint)
    door_from = np.array(tails, dtype=np.int64)
    door_to = np.array(heads, dtype=np.int64)
    door_mid = np.array(midpoints, dtype=float).reshape(-1, 2)

    start = index[begin.region]
    node_region = np.concatenate([[start], door_to]).astype(np.int64)
    node_position = np.vstack([np.asarray(begin.point, dtype=float)[None, :], door_mid])
    stop_cost = np.linalg.norm(node_position - end_points(world, node_region, node_position), axis=1)

    # Doors leaving each region, grouped by region: door nodes are 1 + position in the door arrays.
    order = np.argsort(door_from, kind="stable")
    leaving_count = np.bincount(door_from, minlength=len(ids))
    leaving_offset = np.concatenate([[0], np.cumsum(leaving_count)])
    counts = leaving_count[node_region]
    edge_tail = np.repeat(np.arange(len(node_region)), counts)
    within = np.arange(counts.sum()) - np.repeat(np.cumsum(counts) - counts, counts)
    edge_head = 1 + order[leaving_offset[node_region[edge_tail]] + within]
    edge_cost = np.linalg.norm(node_position[edge_head] - node_position[edge_tail], axis=1)
    depth = np.array([visit_depth(world.region(r)) for r in ids])
    u_turn = (edge_tail > START_NODE) & (node_region[edge_head] == door_from[np.maximum(edge_tail - 1, 0)])
    edge_cost[u_turn] += 2.0 * depth[node_region[edge_tail[u_turn]]]
    return EntryGraph(node_region=node_region, node_position=node_position,
                      stop_cost=stop_cost, edge_tail=edge_tail, edge_head=edge_head, edge_cost=edge_cost)
