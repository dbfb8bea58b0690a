"""The outcome of planning: a path that satisfies the formula, or the reason there is none."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any


@dataclass(frozen=True)
class Plan:
    """A plan. When `satisfiable`, `regions` is the trace the DFA accepted (start first, no region twice
    in a row, consecutive regions connected) and `waypoints[i]` lies in `regions[waypoint_visits[i]]`."""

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
        }
