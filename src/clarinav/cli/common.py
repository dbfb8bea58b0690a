"""Conventions shared by every command: JSON output, one-line errors, exit codes, world loading."""

from __future__ import annotations

import argparse
import json
import sys
from typing import Any

EXIT_OK = 0
EXIT_BAD_INPUT = 2
EXIT_INFEASIBLE = 3


def report_error(message: str) -> None:
    """One clear line on stderr, never a traceback."""
    print(f"clarinav: error: {' '.join(message.split())}", file=sys.stderr)


def report_warning(message: str) -> None:
    print(f"clarinav: warning: {message}", file=sys.stderr)


def print_json(obj: Any) -> None:
    """One JSON object on one line of stdout."""
    print(json.dumps(obj, ensure_ascii=False, separators=(",", ":")), flush=True)


def add_json_flag(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--json", action="store_true", help="print machine-readable JSON on stdout")


def add_world_option(parser: argparse.ArgumentParser, required: bool = True) -> None:
    parser.add_argument("--world", "-w", required=required, metavar="W.yaml",
                        help="world map file, or the name of an example world such as 'office' "
                             "(`clarinav world list`; $CLARINAV_WORLDS is searched first)")


def load_world_arg(path: str, warn: bool = True):  # -> clarinav.world.World
    """Load the world named on the command line (a file, or a name: see clarinav.resources.find_world),
    printing its warnings to stderr."""
    from clarinav.resources import find_world
    from clarinav.world import load_world

    world = load_world(find_world(path))
    if warn:
        for message in world.warnings:
            report_warning(f"{path}: {message}")
    return world
