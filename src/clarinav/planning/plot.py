"""Draw a plan on its map: labelled regions, forbidden ones hatched, the path with direction arrows, and
for a task that never ends its loop in a second colour, dashed, marked as repeated forever."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

from clarinav.planning.result import Plan
from clarinav.world import World

LOOP_COLOUR = "#d95f02"


def plot_plan(world: World, plan: Plan, output_path: str | Path) -> Path:
    """Write the map with the plan's path (PNG or SVG by suffix); an infeasible plan shows its reason."""
    from clarinav.world.plot import save_world_plot

    if not plan.satisfiable:
        return save_world_plot(world, output_path, title=_wrap(f"{plan.ltl}\nno plan: {plan.reason}"))
    if not plan.cycle:
        title = (f"{plan.ltl}\n{' -> '.join(plan.regions)}\n"
                 f"{plan.cost:.2f} m, {plan.planner}")
        return save_world_plot(world, output_path, waypoints=plan.waypoints, title=_wrap(title))
    title = (f"{plan.ltl}\n{' -> '.join(plan.regions)}, then forever: ({' -> '.join(plan.cycle)})\n"
             f"prefix {plan.cost:.2f} m + {plan.cycle_cost:.2f} m per lap, {plan.planner}")
    return _save_lasso(world, plan, Path(output_path), _wrap(title))


def _save_lasso(world: World, plan: Plan, output: Path, title: str) -> Path:
    from clarinav.world.plot import draw_path, save_world_plot

    def lasso(ax) -> None:
        draw_path(ax, plan.waypoints, label="prefix (once)")
        _draw_loop(ax, plan.cycle_waypoints)
        ax.legend(loc="upper right", fontsize=7)

    return save_world_plot(world, output, title=title, draw=lasso)


def _draw_loop(ax, waypoints: Sequence[Sequence[float]]) -> None:
    """The lap as a dashed closed curve with arrows, its entry point ringed."""
    xs = [p[0] for p in waypoints]
    ys = [p[1] for p in waypoints]
    ax.plot(xs, ys, color=LOOP_COLOUR, linewidth=2, linestyle="--", zorder=6, label="loop (repeated forever)")
    step = max(1, (len(waypoints) - 1) // 16)
    for i in range(0, len(waypoints) - 1, step):
        ax.annotate("", xy=(xs[i + 1], ys[i + 1]), xytext=(xs[i], ys[i]),
                    arrowprops={"arrowstyle": "->", "color": LOOP_COLOUR, "lw": 1.5}, zorder=7)
    ax.plot(xs[0], ys[0], marker="o", markersize=11, markerfacecolor="none", markeredgecolor=LOOP_COLOUR,
            markeredgewidth=2, zorder=8)


def _wrap(text: str, width: int = 110) -> str:
    import textwrap

    return "\n".join(textwrap.fill(line, width) for line in text.splitlines())
