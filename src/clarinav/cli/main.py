"""The `clarinav` command: one sub-command group per module of this package.

Every plain module in `clarinav.cli` (other than this one and `common`) defines ``register(subparsers)``, which
adds its sub-commands; they are found by name, so adding a command never edits this file. A module's name
is its command's name, so `clarinav world show ...` imports `clarinav.cli.world` alone; the full parser
(every command) is built only for `clarinav --help`, `--version` or a name that is not a command. Command
modules import heavy libraries inside their handlers, which keeps start-up fast.
"""

from __future__ import annotations

import argparse
import importlib
import pkgutil
import sys
from collections.abc import Sequence

import clarinav.cli as cli_package
from clarinav import __version__
from clarinav.cli.common import report_error
from clarinav.errors import ClarinavError

SKIPPED_MODULES = {"main", "common"}


def build_parser(only: str | None = None) -> argparse.ArgumentParser:
    """The `clarinav` parser with every command, or with the command `only` alone."""
    parser = argparse.ArgumentParser(
        prog="clarinav",
        description="Tell a mobile robot in plain English where to go; get a plan that provably does it.",
    )
    parser.add_argument("--version", action="version", version=f"clarinav {__version__}")
    subparsers = parser.add_subparsers(dest="command", metavar="COMMAND", required=True)
    for name in command_names():
        if only is None or name == only:
            importlib.import_module(f"clarinav.cli.{name}").register(subparsers)
    return parser


def command_names() -> list[str]:
    """The command modules of this package, sorted (a module's name is its command's)."""
    return sorted(info.name for info in pkgutil.iter_modules(cli_package.__path__)
                  if not info.ispkg and info.name not in SKIPPED_MODULES and not info.name.startswith("_"))


def _named_command(argv: Sequence[str]) -> str | None:
    """The command the arguments name, when their first word is one (options before it: none)."""
    first = next(iter(argv), None)
    return first if first in command_names() else None


def main(argv: Sequence[str] | None = None) -> int:
    """Run the CLI; returns the exit code (0 ok, 2 bad input, 3 cannot be done)."""
    arguments = sys.argv[1:] if argv is None else list(argv)
    parser = build_parser(_named_command(arguments))
    args = parser.parse_args(arguments)
    try:
        return int(args.handler(args) or 0)
    except ClarinavError as error:
        report_error(str(error))
        return error.exit_code
    except KeyboardInterrupt:
        report_error("interrupted")
        return 130
    except BrokenPipeError:
        return 0


if __name__ == "__main__":
    sys.exit(main())
