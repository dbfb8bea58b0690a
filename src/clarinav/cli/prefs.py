"""`clarinav prefs list|set|forget`: inspect and edit the per-user preference memory."""

from __future__ import annotations

import argparse
from pathlib import Path

from clarinav.cli.common import add_json_flag, load_world_arg, print_json

DEFAULT_WORLD = "paper"
WORLD_FILE_SUFFIXES = (".yaml", ".yml")


def register(subparsers: argparse._SubParsersAction) -> None:
    parser = subparsers.add_parser(
        "prefs", help="show, set or forget remembered user preferences",
        description="Per-user preferences (e.g. a favourite room) remembered across sessions, scoped by "
                    "user, world and key. Keys are normalised: 'My Favorite room' is 'favourite room'.")
    commands = parser.add_subparsers(dest="prefs_command", metavar="ACTION", required=True)

    listing = commands.add_parser("list", help="list a user's preferences",
                                  description="List a user's preferences as a table, or JSON lines with --json.")
    _add_common(listing)
    listing.add_argument("--world", "-w", metavar="W", help="only this world (a name or a world YAML file)")
    listing.set_defaults(handler=_list)

    setting = commands.add_parser("set", help="remember a preference",
                                  description="Remember (or replace) a user's preference. With --world given "
                                              "as a world YAML file, the region ids are checked against it.")
    _add_common(setting)
    setting.add_argument("--key", "-k", required=True, help='what the preference is about, e.g. "favourite room"')
    setting.add_argument("--regions", "-r", required=True, nargs="+", metavar="ID",
                         help="region ids (space- or comma-separated)")
    setting.add_argument("--world", "-w", default=DEFAULT_WORLD, metavar="W",
                         help=f"world name or world YAML file (default: {DEFAULT_WORLD})")
    setting.add_argument("--utterance", "-u", default="", help="what the user said, kept to quote it back")
    setting.set_defaults(handler=_set)

    forgetting = commands.add_parser("forget", help="forget preferences",
                                     description="Forget a user's preferences: all of them, or only those "
                                                 "matching --key and/or --world.")
    _add_common(forgetting)
    forgetting.add_argument("--key", "-k", help="only this key")
    forgetting.add_argument("--world", "-w", metavar="W", help="only this world (a name or a world YAML file)")
    forgetting.set_defaults(handler=_forget)


def _add_common(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--user", required=True, help="user id (preferences are never shared between users)")
    parser.add_argument("--memory", metavar="PATH", help="SQLite file or postgresql:// URL (default: "
                        "$CLARINAV_MEMORY, else memory.sqlite3 in the user data directory)")
    add_json_flag(parser)


def _world_name(world_arg: str, regions: list[str] | None = None, warn: bool = True) -> str:
    """A world YAML file gives its name (and checks `regions` exist in it); anything else is a name."""
    if not (world_arg.lower().endswith(WORLD_FILE_SUFFIXES) or Path(world_arg).is_file()):
        return world_arg
    world = load_world_arg(world_arg, warn=warn)
    for region_id in regions or ():
        world.region(region_id)
    return world.name


def _list(args: argparse.Namespace) -> int:
    from clarinav.memory import open_store

    world = None if args.world is None else _world_name(args.world, warn=not args.json)
    with open_store(args.memory) as store:
        preferences = store.list(args.user, world=world)
    if args.json:
        for preference in preferences:
            print_json(preference.to_dict())
        return 0
    if not preferences:
        print(f"no preferences remembered for {args.user}" + (f" in {world}" if world else ""))
        return 0
    rows = [("KEY", "WORLD", "REGIONS", "UPDATED (UTC)", "UTTERANCE")]
    rows += [(p.key, p.world, ",".join(p.regions), p.updated_at.strftime("%Y-%m-%d %H:%M:%S"), p.utterance)
             for p in preferences]
    widths = [max(len(row[column]) for row in rows) for column in range(len(rows[0]) - 1)]
    for row in rows:
        print(("  ".join(cell.ljust(width) for cell, width in zip(row, widths)) + "  " + row[-1]).rstrip())
    return 0


def _set(args: argparse.Namespace) -> int:
    from clarinav.memory import open_store

    regions = [region for value in args.regions for region in value.replace(",", " ").split()]
    world = _world_name(args.world, regions, warn=not args.json)
    with open_store(args.memory) as store:
        preference = store.set(args.user, args.key, regions, world, args.utterance)
    if args.json:
        print_json(preference.to_dict())
    else:
        print(f"remembered for {preference.user} in {preference.world}: "
              f"{preference.key} -> {', '.join(preference.regions)}")
    return 0


def _forget(args: argparse.Namespace) -> int:
    from clarinav.memory import open_store

    world = None if args.world is None else _world_name(args.world, warn=not args.json)
    with open_store(args.memory) as store:
        removed = store.forget(args.user, key=args.key, world=world)
    if args.json:
        print_json({"user": args.user, "removed": removed})
    else:
        print(f"forgot {removed} preference{'' if removed == 1 else 's'} of {args.user}")
    return 0
