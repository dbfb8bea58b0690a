"""Draw a plan on its map: labelled regions, forbidden ones hatched, the path with direction arrows."""

from __future__ import annotations

from pathlib import Path

from clarinav.planning.result import Plan
from clarinav.world import World


def plot_plan(world: World, plan: Plan, output_path: str | Path) -> Path:
    """Write the map with the plan's path (PNG or SVG by suffix); an infeasible plan shows its reason."""
    from clarinav.world.plot import save_world_plot

    if plan.satisfiable:
        title = (f"{plan.ltl}\n{' -> '.join(plan.regions)}\n"
                 f"{plan.cost:.2f} m, {plan.planner}")
        return save_world_plot(world, output_path, waypoints=plan.waypoints, title=_wrap(title))
    return save_world_plot(world, output_path, title=_wrap(f"{plan.ltl}\nno plan: {plan.reason}"))


def _wrap(text: str, width: int = 110) -> str:
    import textwrap

    return "\n".join(textwrap.fill(line, width) for line in text.splitlines())
