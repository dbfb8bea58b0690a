"""`clarinav prefs list|set|forget|keys`: inspect and edit the per-user preference memory.

`set` stores a preference only under a key the dialog looks up, with regions of a world that exists, so that a
preference set here is used by the next dialog instead of being asked again. `--web-user NAME` reaches the
preferences of a user of `clarinav serve`, which are stored under that user's server id (`clarinav users list`).
"""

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
                    "user, world and key. Keys are normalised: 'My Favorite room' is 'favourite room'; "
                    "`clarinav prefs keys` lists the keys the dialog asks about.")
    commands = parser.add_subparsers(dest="prefs_command", metavar="ACTION", required=True)

    listing = commands.add_parser("list", help="list a user's preferences",
                                  description="List a user's preferences as a table, or JSON lines with --json.")
    _add_common(listing)
    listing.add_argument("--world", "-w", metavar="W", help="only this world (a name or a world YAML file)")
    listing.set_defaults(handler=_list)

    setting = commands.add_parser("set", help="remember a preference",
                                  description="Remember (or replace) a user's preference. The key must be one "
                                              "the dialog asks about (`clarinav prefs keys`), or a phrase the "
                                              "dialog reads as one ('where I usually read' is stored as "
                                              "'reading room'); the regions must be regions of the world that "
                                              "may be entered.")
    _add_common(setting)
    setting.add_argument("--key", "-k", required=True,
                         help='what the preference is about, e.g. "favourite room" or "where I usually read"')
    setting.add_argument("--regions", "-r", required=True, nargs="+", metavar="ID",
                         help="region ids (space- or comma-separated)")
    setting.add_argument("--world", "-w", default=DEFAULT_WORLD, metavar="W",
                         help=f"world file or example name (default: {DEFAULT_WORLD})")
    setting.add_argument("--utterance", "-u", default="", help="what the user said, kept to quote it back")
    setting.set_defaults(handler=_set)

    forgetting = commands.add_parser("forget", help="forget preferences",
                                     description="Forget a user's preferences: all of them, or only those "
                                                 "matching --key and/or --world.")
    _add_common(forgetting)
    forgetting.add_argument("--key", "-k", help="only this key")
    forgetting.add_argument("--world", "-w", metavar="W", help="only this world (a name or a world YAML file)")
    forgetting.set_defaults(handler=_forget)

    keys = commands.add_parser("keys", help="the preference keys the dialog asks about",
                               description="The keys under which the dialog looks preferences up, each with an "
                                           "instruction of the project's data that uses it. Other phrases of "
                                           "the same kinds get keys the same way ('where I usually sit' is "
                                           "'sitting room').")
    add_json_flag(keys)
    keys.set_defaults(handler=_keys)


def _add_common(parser: argparse.ArgumentParser) -> None:
    who = parser.add_mutually_exclusive_group(required=True)
    who.add_argument("--user", help="user id of the command line (`chat --user`); never shared between users")
    who.add_argument("--web-user", metavar="NAME", help="a user of `clarinav serve` (`clarinav users add NAME`): "
                     "their preferences, as the web page shows them")
    parser.add_argument("--memory", metavar="PATH", help="SQLite file or postgresql:// URL (default: "
                        "$CLARINAV_MEMORY, else memory.sqlite3 in the user data directory; with --web-user: "
                        "$CLARINAV_DATABASE_URL, else the same default, as for `clarinav serve`)")
    add_json_flag(parser)


def _who(args: argparse.Namespace) -> tuple[str, str | None]:
    """(memory user id, store location): a web user is stored under their server id, in the server's database."""
    if args.web_user is None:
        return args.user, args.memory
    from clarinav.errors import InputError
    from clarinav.server.database import ServerDatabase
    from clarinav.server.settings import ServerSettings

    location = ServerSettings(database=args.memory).database_location()
    database = ServerDatabase(location)
    try:
        user = next((user for user in database.users() if user.name == args.web_user), None)
    finally:
        database.close()
    if user is None:
        raise InputError(f"no web user named '{args.web_user}' in {location} (`clarinav users list` shows them)")
    return user.id, location


def _world_name(world_arg: str, warn: bool = True) -> str:
    """A world file or example name gives the world's name; any other text is taken as a world name (a world
    uploaded to the server has no file here)."""
    if not (world_arg.lower().endswith(WORLD_FILE_SUFFIXES) or Path(world_arg).is_file()):
        return world_arg
    return load_world_arg(world_arg, warn=warn).name


def _checked_regions(world, regions: list[str]) -> list[str]:  # world: clarinav.world.World
    from clarinav.errors import InputError

    for region_id in regions:
        if not world.has(region_id):
            raise InputError(f"--regions: world '{world.name}' has no region '{region_id}' "
                             f"(its regions: {', '.join(world.ids)})")
        if region_id in world.forbidden:
            raise InputError(f"--regions: region '{region_id}' of world '{world.name}' is forbidden, "
                             "so it can never be a place to go")
    return regions


def dialog_keys() -> dict[str, str]:
    """Key (normalised, as stored) -> an instruction that uses it, for every preference key of the project's
    labelled data."""
    from clarinav.datasets import load_instructions
    from clarinav.memory import normalise_key

    examples: dict[str, str] = {}
    for record in load_instructions():
        if record.preference_key:
            examples.setdefault(normalise_key(record.preference_key), record.text)
    return dict(sorted(examples.items()))


def _dialog_key(phrase: str, world) -> str:  # world: clarinav.world.World
    """The key the dialog would look `phrase` up under on `world`; InputError when it reads no preference."""
    from clarinav.errors import InputError
    from clarinav.language import ground
    from clarinav.memory import normalise_key

    known = dialog_keys()
    if normalise_key(phrase) in known:
        return normalise_key(phrase)
    for text in (f"go to {phrase}", f"go to my {phrase}"):
        keys = [m.preference_key for m in ground(text, world).mentions if m.status == "preference"]
        if len(keys) == 1 and keys[0]:
            return normalise_key(keys[0])
    raise InputError(f"--key '{phrase}' is not a preference the dialog asks about on '{world.name}' (keys: "
                     f"{', '.join(known)}; or the words a person says, e.g. 'where I usually read'; "
                     "`clarinav prefs keys` lists them)")


def _list(args: argparse.Namespace) -> int:
    from clarinav.memory import open_store

    world = None if args.world is None else _world_name(args.world, warn=not args.json)
    user, location = _who(args)
    with open_store(location) as store:
        preferences = store.list(user, world=world)
    if args.json:
        for preference in preferences:
            print_json(preference.to_dict())
        return 0
    if not preferences:
        print(f"no preferences remembered for {args.user or args.web_user}" + (f" in {world}" if world else ""))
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

    world = load_world_arg(args.world, warn=not args.json)
    regions = _checked_regions(world, [region for value in args.regions for region in value.replace(",", " ").split()])
    key = _dialog_key(args.key, world)
    user, location = _who(args)
    with open_store(location) as store:
        preference = store.set(user, key, regions, world.name, args.utterance)
    if args.json:
        print_json(preference.to_dict())
    else:
        print(f"remembered for {args.user or args.web_user} in {preference.world}: "
              f"{preference.key} -> {', '.join(preference.regions)}")
    return 0


def _forget(args: argparse.Namespace) -> int:
    from clarinav.memory import open_store

    world = None if args.world is None else _world_name(args.world, warn=not args.json)
    user, location = _who(args)
    with open_store(location) as store:
        removed = store.forget(user, key=args.key, world=world)
    if args.json:
        print_json({"user": args.user or args.web_user, "removed": removed})
    else:
        print(f"forgot {removed} preference{'' if removed == 1 else 's'} of {args.user or args.web_user}")
    return 0


def _keys(args: argparse.Namespace) -> int:
    keys = dialog_keys()
    if args.json:
        print_json({"keys": [{"key": key, "example": example} for key, example in keys.items()]})
        return 0
    width = max(map(len, keys), default=0)
    for key, example in keys.items():
        print(f"{key:<{width}}  e.g. \"{example}\"")
    return 0
