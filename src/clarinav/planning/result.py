"""The outcome of planning: a path that satisfies the formula, or the reason there is none."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any


@dataclass(frozen=True)
class Plan:
    """A plan. When `satisfiable`, the robot's infinite trace is `regions` followed by `cycle` repeated
    forever, or, when `cycle` is empty (a task that ends), by staying in `regions[-1]`. `regions` starts
    with the start region, no region comes twice in a row, consecutive regions are connected, and
    `waypoints[i]` lies in `regions[waypoint_visits[i]]`. For a lasso, `cycle` ends in `regions[-1]`,
    `cycle_waypoints` is one closed lap (first point = last point = the prefix's last waypoint, on the
    door into `cycle[0]`) with `cycle_waypoint_visits` indexing `cycle`; `cost` is the prefix's length
    and `cycle_cost` one lap's (0 for a task that ends)."""

    satisfiable: bool
    ltl: str
    regions: tuple[str, ...] = ()
    waypoints: tuple[tuple[float, float], ...] = ()
    cost: float | None = None
    lower_bound: float | None = None
    planner: str = ""
    dfa_states: int = 0
    time_ms: dict[str, float] = field(default_factory=dict)
    reason: str | None = None
    warnings: tuple[str, ...] = ()
    waypoint_visits: tuple[int, ...] = ()
    cycle: tuple[str, ...] = ()
    cycle_waypoints: tuple[tuple[float, float], ...] = ()
    cycle_cost: float = 0.0
    cycle_waypoint_visits: tuple[int, ...] = ()

    @property
    def ongoing(self) -> bool:
        """True for a task that never ends (the plan is a lasso)."""
        return bool(self.cycle)

    def to_json(self) -> dict[str, Any]:
        """The CLI's `--json` object: the plan, or `{"satisfiable": false, "reason": ...}`."""
        if not self.satisfiable:
            return {"satisfiable": False, "reason": self.reason}
        return {
            "satisfiable": True,
            "ltl": self.ltl,
            "regions": list(self.regions),
            "waypoints": [[float(x), float(y)] for x, y in self.waypoints],   # unrounded: boundary points stay in
            "cost": round(float(self.cost or 0.0), 6),
            "lower_bound": None if self.lower_bound is None else round(self.lower_bound, 6),
            "planner": self.planner,
            "dfa_states": self.dfa_states,
            "time_ms": {phase: round(ms, 3) for phase, ms in self.time_ms.items()},
            "cycle": list(self.cycle),
            "cycle_waypoints": [[float(x), float(y)] for x, y in self.cycle_waypoints],
            "cycle_cost": round(float(self.cycle_cost), 6),
        }

    @classmethod
    def from_json(cls, data: dict[str, Any]) -> Plan:
        """The plan whose `to_json()` gave `data` (waypoint visits are not part of the JSON)."""
        if not data.get("satisfiable", True):
            return cls(satisfiable=False, ltl=str(data.get("ltl", "")), reason=data.get("reason"))
        return cls(satisfiable=True, ltl=str(data.get("ltl", "")), regions=tuple(data.get("regions", ())),
                   waypoints=tuple((float(x), float(y)) for x, y in data.get("waypoints", ())),
                   cost=data.get("cost"), lower_bound=data.get("lower_bound"), planner=str(data.get("planner", "")),
                   dfa_states=int(data.get("dfa_states", 0)), time_ms=dict(data.get("time_ms", {})),
                   cycle=tuple(data.get("cycle", ())),
                   cycle_waypoints=tuple((float(x), float(y)) for x, y in data.get("cycle_waypoints", ())),
                   cycle_cost=float(data.get("cycle_cost") or 0.0))
