"""A plan with a loop (`cycle`), as the planner gives an ongoing task; the fields are declared here too so
the tests run whether or not this checkout's Plan has them yet."""

from __future__ import annotations

from dataclasses import dataclass

from clarinav.planning.result import Plan


@dataclass(frozen=True)
class LoopPlan(Plan):
    cycle: tuple[str, ...] = ()
    cycle_waypoints: tuple[tuple[float, float], ...] = ()
