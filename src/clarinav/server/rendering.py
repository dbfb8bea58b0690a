"""A stored plan drawn on its map as PNG or SVG bytes, with the planning module's own plot."""

from __future__ import annotations

import tempfile
import threading
from pathlib import Path
from typing import Any

from clarinav.planning import Plan, plot_plan
from clarinav.world import World

MEDIA_TYPES = {"png": "image/png", "svg": "image/svg+xml"}
_PYPLOT_LOCK = threading.Lock()   # pyplot keeps global state: one figure at a time per process


def plan_from_json(data: dict[str, Any]) -> Plan:
    """The `Plan` whose `to_json()` gave `data` (the timings and DFA size come back as stored)."""
    return Plan(satisfiable=bool(data.get("satisfiable", True)), ltl=str(data.get("ltl", "")),
                regions=tuple(data.get("regions", ())), waypoints=tuple(tuple(p) for p in data.get("waypoints", ())),
                cost=data.get("cost"), lower_bound=data.get("lower_bound"), planner=str(data.get("planner", "")),
                dfa_states=int(data.get("dfa_states", 0)), time_ms=dict(data.get("time_ms", {})),
                reason=data.get("reason"))


def render_plan(world: World, plan: dict[str, Any], image_format: str) -> bytes:
    """The map with the plan's path, as the bytes of a `image_format` ("png" or "svg") file."""
    with tempfile.TemporaryDirectory(prefix="clarinav-plot-") as directory:
        path = Path(directory) / f"plan.{image_format}"
        with _PYPLOT_LOCK:
            plot_plan(world, plan_from_json(plan), path)
        return path.read_bytes()
