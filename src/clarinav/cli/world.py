"""`clarinav world show|plot|import`: inspect a map file, or make one from a Nav2 occupancy-grid map."""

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

    imported = commands.add_parser(
        "import", help="make a world from a ROS 2 / Nav2 map and a labels file",
        description="Read a Nav2 map_server map (YAML + image) and a labels file naming its places, and write "
                    "a world file: places grown to their doors or given as polygons, split into convex parts, "
                    "obstacles inflated by the robot radius. See docs/robot.md.")
    imported.add_argument("map", metavar="MAP.yaml", help="the map_server YAML (its image is read relative to it)")
    imported.add_argument("--labels", required=True, metavar="LABELS.yaml", help="places, start, forbidden")
    imported.add_argument("--out", "-o", required=True, metavar="WORLD.yaml", help="the world file to write")
    imported.add_argument("--robot-radius", type=float, metavar="R",
                          help="metres kept from every occupied or unknown cell (default: the labels file's "
                               "robot_radius, else 0.2)")
    imported.add_argument("--keepout", metavar="MASK.yaml", help="a Nav2 keepout filter mask on the same grid: "
                          "its occupied cells become forbidden places")
    imported.add_argument("--door-width", type=float, metavar="W",
                          help="passages narrower than this (metres) bound grown places (default: the labels "
                               "file's door_width, else 1.1)")
    add_json_flag(imported)
    imported.set_defaults(handler=_import)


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
    places = world.places
    parts = "" if len(places) == len(world.regions) else f" ({len(world.regions)} convex parts)"
    lines = [f"world {world.name}: {len(places)} regions{parts}, {len(world.doors)} connections, "
             f"bounds {x1 - x0:g} x {y1 - y0:g} m"]
    if world.description:
        lines.append(f"  {world.description}")
    lines.append(f"start: {world.place_of(world.start_region)} at ({world.start_point[0]:g}, "
                 f"{world.start_point[1]:g})")
    lines.append(f"forbidden: {', '.join(sorted(world.forbidden_places)) or 'none'}")
    width = max(len(p.id) for p in places)
    for place in places:
        extras = []
        if place.aliases:
            extras.append("aka " + ", ".join(place.aliases))
        if place.attributes:
            extras.append(", ".join(f"{k}={v}" for k, v in place.attributes.items()))
        if len(place.parts) > 1:
            extras.append(f"{len(place.parts)} parts")
        flag = " FORBIDDEN" if place.id in world.forbidden else ""
        lines.append(f"  {place.id:<{width}}  {place.kind:<4}  {place.name}{flag}"
                     + (f"  ({'; '.join(extras)})" if extras else ""))
        around = dict.fromkeys(world.place_of(other) for part in place.parts for other in world.neighbours(part.id))
        around.pop(place.id, None)
        lines.append(f"  {'':<{width}}        -> {', '.join(around) or 'no connections'}")
    print("\n".join(lines))   # one write: a map of thousands of places is not thousands of system calls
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


def _import(args: argparse.Namespace) -> int:
    import time
    from pathlib import Path

    from clarinav.cli.common import report_warning
    from clarinav.world import world_from_yaml
    from clarinav.world.importer import import_map, world_yaml

    began = time.perf_counter()
    imported = import_map(args.map, args.labels, robot_radius=args.robot_radius, keepout_path=args.keepout,
                          door_width=args.door_width, out_path=args.out)
    text = world_yaml(imported.data)
    world = world_from_yaml(text, args.out)
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(text, encoding="utf-8")
    seconds = time.perf_counter() - began
    if args.json:
        print_json({"world": str(out), "places": len(world.places), "regions": len(world.regions),
                    "forbidden": sorted(world.forbidden_places), "seconds": round(seconds, 3),
                    "warnings": list(world.warnings)})
        return 0
    for message in world.warnings:
        report_warning(f"{out}: {message}")
    labelled = [p.id for p in world.places if not p.id.startswith(("free_", "door_", "keepout_"))]
    print(f"wrote {out}: {len(world.places)} places ({len(labelled)} labelled) in {len(world.regions)} convex "
          f"parts, {imported.grid.width} x {imported.grid.height} cells at {imported.grid.resolution:g} m, "
          f"{seconds:.2f} s")
    print(f"  places: {', '.join(labelled)}")
    print(f"  forbidden: {', '.join(sorted(world.forbidden_places)) or 'none'}")
    return 0
