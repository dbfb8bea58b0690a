"""The `clarinav` command: one sub-command group per module of this package.

Every plain module in `clarinav.cli` (other than this one and `common`) defines ``register(subparsers)``, which
adds its sub-commands; they are found by name, so adding a command never edits this file. Command modules
import heavy libraries inside their handlers, which keeps start-up fast.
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


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="clarinav",
        description="Tell a mobile robot in plain English where to go; get a plan that provably does it.",
    )
    parser.add_argument("--version", action="version", version=f"clarinav {__version__}")
    subparsers = parser.add_subparsers(dest="command", metavar="COMMAND", required=True)
    for module_info in sorted(pkgutil.iter_modules(cli_package.__path__), key=lambda m: m.name):
        name = module_info.name
        if not module_info.ispkg and name not in SKIPPED_MODULES and not name.startswith("_"):
            importlib.import_module(f"clarinav.cli.{name}").register(subparsers)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Run the CLI; returns the exit code (0 ok, 2 bad input, 3 cannot be done)."""
    parser = build_parser()
    args = parser.parse_args(argv)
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
