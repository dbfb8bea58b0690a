"""Draw a world and, optionally, a path through it, with matplotlib (headless Agg backend).

Every label is drawn as plain text (`parse_math=False`): names come from world files anyone may upload,
and matplotlib would otherwise read `$...$` in them as maths, failing on names such as `cost $\\frac{1}{$`.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.colors as mcolors
import numpy as np
import matplotlib.pyplot as plt
from matplotlib.axes import Axes
from matplotlib.patches import Polygon as PolygonPatch

from clarinav.world.model import Region, World

FREE_COLOUR = "#eeeeee"
ROOM_COLOUR = "#cfd8e3"
PLACE_COLOURS = ("#8dd3c7", "#bebada", "#fb8072", "#80b1d3", "#fdb462", "#b3de69", "#fccde5", "#bc80bd",
                 "#ccebc5", "#ffed6f")


def region_colour(region: Region, by_place: bool = False) -> str:
    """The region's `color` attribute when matplotlib knows it, else (`by_place`) a colour per place for
    rooms, else a neutral shade by kind."""
    colour = region.attributes.get("color") or region.attributes.get("colour")
    if isinstance(colour, str) and mcolors.is_color_like(colour.replace(" ", "")):
        return colour.replace(" ", "")
    if by_place and region.kind == "room":
        return PLACE_COLOURS[sum(map(ord, region.place)) % len(PLACE_COLOURS)]
    return FREE_COLOUR if region.kind == "free" else ROOM_COLOUR


def draw_grid(world: World, ax: Axes) -> bool:
    """The occupancy grid an imported world came from, in grey under the places (False if not found)."""
    from clarinav.errors import InputError
    from clarinav.world.occupancy import load_map

    if world.grid is None:
        return False
    path = Path(world.grid.yaml)
    if not path.is_absolute() and world.source:
        path = Path(world.source).parent / path
    try:
        grid = load_map(path)
    except InputError:
        return False
    shade = np.where(grid.data < 0, 0.8, 1.0 - grid.data / 100.0)
    ax.imshow(shade, cmap="gray", vmin=0.0, vmax=1.0, extent=grid.extent, interpolation="nearest", zorder=0)
    return True


def draw_world(world: World, ax: Axes, labels: bool = True) -> None:
    """Regions filled by colour, forbidden ones hatched, labels at their centres (one per place), the
    start marked; an imported world's occupancy grid underneath."""
    gridded = draw_grid(world, ax)
    many = len(world.regions) > 200
    for region in world.regions:
        forbidden = region.id in world.forbidden
        ax.add_patch(PolygonPatch(region.vertices, closed=True, facecolor=region_colour(region, by_place=gridded),
                                  alpha=(0.45 if gridded else 0.55) if region.kind == "room" else
                                  (0.35 if gridded else 0.9),
                                  edgecolor="#b00020" if forbidden else "#555555",
                                  hatch="///" if forbidden else None, linewidth=0.2 if many or gridded else 1.0))
    places = world.places
    if labels and len(places) <= 200:
        for place in places:
            if place.kind == "free" and len(places) > 30:
                continue
            x, y = place.center
            forbidden = place.id in world.forbidden
            ax.text(x, y, place.name + (" (forbidden)" if forbidden else ""), ha="center", va="center",
                    fontsize=7, color="#222222", zorder=4, parse_math=False)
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
                    title: str | None = None, *, draw: Callable[[Axes], None] | None = None) -> Path:
    """Write the map (and path, if given) as PNG or SVG, chosen by the file suffix; `draw` adds more to the
    axes after the path (a plan's loop and its legend)."""
    (x0, y0), (x1, y1) = world.bounds
    width = 8.0
    height = max(3.0, min(12.0, width * (y1 - y0) / max(x1 - x0, 1e-9)))
    fig, ax = plt.subplots(figsize=(width, height))
    try:
        draw_world(world, ax)
        if waypoints is not None:
            draw_path(ax, waypoints)
        if draw is not None:
            draw(ax)
        if title:
            ax.set_title(title, fontsize=9, parse_math=False)
        fig.tight_layout()
        output = Path(output)
        output.parent.mkdir(parents=True, exist_ok=True)
        fig.savefig(output, dpi=120)
    finally:
        plt.close(fig)
    return output
