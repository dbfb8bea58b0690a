"""`clarinav world show|plot`: inspect a map file."""

from __future__ import annotations

import argparse

from clarinav.cli.common import add_json_flag, load_world_arg, print_json


def register(subparsers: argparse._SubParsersAction) -> None:
    parser = subparsers.add_parser("world", help="list, inspect and draw world maps",
                                   description="List the example worlds, or inspect a world map file.")
    commands = parser.add_subparsers(dest="world_command", metavar="ACTION", required=True)

    listing = commands.add_parser("list", help="the worlds a --world NAME can name",
                                  description="List the worlds that `--world NAME` finds: those of "
                                              "$CLARINAV_WORLDS first, then the example worlds installed "
                                              "with clarinav.")
    add_json_flag(listing)
    listing.set_defaults(handler=_list)

    show = commands.add_parser("show", help="print a summary of a world", description="Validate a world file "
                               "and print its regions, connections, start and forbidden regions.")
    show.add_argument("world", metavar="W.yaml", help="world file or example name (e.g. office)")
    add_json_flag(show)
    show.set_defaults(handler=_show)

    plot = commands.add_parser("plot", help="draw a world to PNG or SVG", description="Draw the map with its "
                               "labelled regions; forbidden regions are hatched.")
    plot.add_argument("world", metavar="W.yaml", help="world file or example name (e.g. office)")
    plot.add_argument("-o", "--output", required=True, metavar="map.png", help="output file (.png or .svg)")
    plot.set_defaults(handler=_plot)


def _list(args: argparse.Namespace) -> int:
    import yaml

    from clarinav.resources import world_search_dirs

    rows, seen = [], set()
    for folder in world_search_dirs():
        for path in sorted(folder.glob("*.yaml")):
            if path.stem in seen:
                continue
            seen.add(path.stem)
            rows.append({"name": path.stem, "path": str(path), "description": _description(path, yaml)})
    if args.json:
        print_json({"worlds": rows})
        return 0
    width = max((len(row["name"]) for row in rows), default=0)
    for row in rows:
        print(f"{row['name']:<{width}}  {row['description'] or row['path']}")
    return 0


def _description(path, yaml) -> str:
    """The file's `description`, read without validating the map (listing must not fail on one bad file)."""
    try:
        data = yaml.safe_load(path.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError, yaml.YAMLError):
        return ""
    return " ".join(str(data.get("description", "")).split()) if isinstance(data, dict) else ""


def _show(args: argparse.Namespace) -> int:
    world = load_world_arg(args.world, warn=not args.json)
    if args.json:
        data = world.to_dict()
        data["warnings"] = list(world.warnings)
        print_json(data)
        return 0
    (x0, y0), (x1, y1) = world.bounds
    print(f"world {world.name}: {len(world.regions)} regions, {len(world.doors)} connections, "
          f"bounds {x1 - x0:g} x {y1 - y0:g} m")
    if world.description:
        print(f"  {world.description}")
    print(f"start: {world.start_region} at ({world.start_point[0]:g}, {world.start_point[1]:g})")
    print(f"forbidden: {', '.join(sorted(world.forbidden)) or 'none'}")
    width = max(len(r.id) for r in world.regions)
    for region in world.regions:
        extras = []
        if region.aliases:
            extras.append("aka " + ", ".join(region.aliases))
        if region.attributes:
            extras.append(", ".join(f"{k}={v}" for k, v in region.attributes.items()))
        flag = " FORBIDDEN" if region.id in world.forbidden else ""
        print(f"  {region.id:<{width}}  {region.kind:<4}  {region.name}{flag}"
              + (f"  ({'; '.join(extras)})" if extras else ""))
        print(f"  {'':<{width}}        -> {', '.join(world.neighbours(region.id)) or 'no connections'}")
    return 0


def _plot(args: argparse.Namespace) -> int:
    from clarinav.errors import InputError
    from clarinav.world.plot import save_world_plot

    if not args.output.lower().endswith((".png", ".svg")):
        raise InputError(f"--output must end in .png or .svg, got '{args.output}'")
    world = load_world_arg(args.world)
    save_world_plot(world, args.output)
    print(f"wrote {args.output}")
    return 0
