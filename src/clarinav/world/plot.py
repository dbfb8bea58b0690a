"""Draw a world and, optionally, a path through it, with matplotlib (headless Agg backend).

Every label is drawn as plain text (`parse_math=False`): names come from world files anyone may upload,
and matplotlib would otherwise read `$...$` in them as maths, failing on names such as `cost $\\frac{1}{$`.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.colors as mcolors
import matplotlib.pyplot as plt
from matplotlib.axes import Axes
from matplotlib.patches import Polygon as PolygonPatch

from clarinav.world.model import Region, World

FREE_COLOUR = "#eeeeee"
ROOM_COLOUR = "#cfd8e3"


def region_colour(region: Region) -> str:
    """The region's `color` attribute when matplotlib knows it, else a neutral shade by kind."""
    colour = region.attributes.get("color") or region.attributes.get("colour")
    if isinstance(colour, str) and mcolors.is_color_like(colour.replace(" ", "")):
        return colour.replace(" ", "")
    return FREE_COLOUR if region.kind == "free" else ROOM_COLOUR


def draw_world(world: World, ax: Axes, labels: bool = True) -> None:
    """Regions filled by colour, forbidden ones hatched, labels at their centres, the start marked."""
    many = len(world.regions) > 200
    for region in world.regions:
        forbidden = region.id in world.forbidden
        ax.add_patch(PolygonPatch(region.vertices, closed=True, facecolor=region_colour(region),
                                  alpha=0.55 if region.kind == "room" else 0.9,
                                  edgecolor="#b00020" if forbidden else "#555555",
                                  hatch="///" if forbidden else None, linewidth=0.4 if many else 1.0))
        if labels and not many:
            x, y = region.center
            ax.text(x, y, region.name + (" (forbidden)" if forbidden else ""), ha="center", va="center",
                    fontsize=7, color="#222222", parse_math=False)
    ax.plot(*world.start_point, marker="o", color="black", markersize=6, zorder=5)
    (x0, y0), (x1, y1) = world.bounds
    ax.set_xlim(x0, x1)
    ax.set_ylim(y0, y1)
    ax.set_aspect("equal")
    ax.set_title(world.name, parse_math=False)


def draw_path(ax: Axes, waypoints: Sequence[Sequence[float]], label: str | None = None) -> None:
    """The path as a line with arrows showing its direction, and its end marked."""
    if len(waypoints) < 2:
        return
    xs = [p[0] for p in waypoints]
    ys = [p[1] for p in waypoints]
    ax.plot(xs, ys, color="#1f3b99", linewidth=2, zorder=6, label=label)
    step = max(1, (len(waypoints) - 1) // 12)
    for i in range(0, len(waypoints) - 1, step):
        ax.annotate("", xy=(xs[i + 1], ys[i + 1]), xytext=(xs[i], ys[i]),
                    arrowprops={"arrowstyle": "->", "color": "#1f3b99", "lw": 1.5}, zorder=7)
    ax.plot(xs[-1], ys[-1], marker="*", color="#1f3b99", markersize=12, zorder=7)


def save_world_plot(world: World, output: str | Path, waypoints: Sequence[Sequence[float]] | None = None,
                    title: str | None = None) -> Path:
    """Write the map (and path, if given) as PNG or SVG, chosen by the file suffix."""
    (x0, y0), (x1, y1) = world.bounds
    width = 8.0
    height = max(3.0, min(12.0, width * (y1 - y0) / max(x1 - x0, 1e-9)))
    fig, ax = plt.subplots(figsize=(width, height))
    try:
        draw_world(world, ax)
        if waypoints is not None:
            draw_path(ax, waypoints)
        if title:
            ax.set_title(title, fontsize=9, parse_math=False)
        fig.tight_layout()
        output = Path(output)
        output.parent.mkdir(parents=True, exist_ok=True)
        fig.savefig(output, dpi=120)
    finally:
        plt.close(fig)
    return output
