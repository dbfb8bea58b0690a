"""`clarinav users add|list|remove`: who may use the web server; `add` prints the user's bearer token once."""

from __future__ import annotations

import argparse

from clarinav.cli.common import EXIT_BAD_INPUT, EXIT_OK, add_json_flag, print_json, report_error

DATABASE_HELP = ("server database: SQLite file or postgresql:// URL (default $CLARINAV_DATABASE_URL, else the "
                 "preference memory's location)")


def register(subparsers: argparse._SubParsersAction) -> None:
    parser = subparsers.add_parser("users", help="manage the web server's users and their tokens",
                                   description="Users of `clarinav serve`. Only a SHA-256 hash of each token is "
                                               "stored: a lost token cannot be shown again; remove and re-add. "
                                               "A web user's preferences are stored under their id, not their "
                                               "name (a removed and re-added name starts afresh): `clarinav "
                                               "prefs list --web-user NAME` shows them.")
    commands = parser.add_subparsers(dest="users_command", required=True, metavar="COMMAND")
    add = commands.add_parser("add", help="create a user and print its bearer token",
                              description="Create a user; prints its bearer token (shown only this once).")
    add.add_argument("name", help="user name: letters, digits, '.', '_', '-' or '@' (at most 64)")
    listing = commands.add_parser("list", help="list users: name, id, creation time (never their tokens)")
    remove = commands.add_parser("remove", help="delete a user with their sessions, plans and preferences")
    remove.add_argument("name")
    for sub, handler in ((add, _add), (listing, _list), (remove, _remove)):
        sub.add_argument("--database", metavar="URL", default=None, help=DATABASE_HELP)
        add_json_flag(sub)
        sub.set_defaults(handler=handler)


def _database(args: argparse.Namespace):
    from clarinav.server.database import ServerDatabase
    from clarinav.server.settings import ServerSettings

    return ServerDatabase(ServerSettings(database=args.database).database_location())


def _add(args: argparse.Namespace) -> int:
    database = _database(args)
    try:
        user, token = database.add_user(args.name)
    finally:
        database.close()
    if args.json:
        print_json({**user.to_json(), "token": token})
    else:
        print(token)
    return EXIT_OK


def _list(args: argparse.Namespace) -> int:
    database = _database(args)
    try:
        users = database.users()
    finally:
        database.close()
    for user in users:
        print_json(user.to_json()) if args.json else print(f"{user.name}\t{user.id}\t{user.created_at}")
    return EXIT_OK


def _remove(args: argparse.Namespace) -> int:
    database = _database(args)
    try:
        removed = database.remove_user(args.name)
    finally:
        database.close()
    if args.json:
        print_json({"name": args.name, "removed": removed})
    if not removed:
        report_error(f"no user named '{args.name}'")
        return EXIT_BAD_INPUT
    if not args.json:
        print(f"removed {args.name}")
    return EXIT_OK
