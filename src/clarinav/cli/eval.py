"""`clarinav eval KIND`: reproducible evaluations that print tables and write Markdown and plots.

Each module in `clarinav.cli.eval_commands` defines ``register(subparsers)`` for one kind of evaluation
(ambiguity, translation, disambiguation, dialogs); they are discovered by name.
"""

from __future__ import annotations

import argparse
import importlib
import pkgutil

import clarinav.cli.eval_commands as eval_package


def register(subparsers: argparse._SubParsersAction) -> None:
    parser = subparsers.add_parser("eval", help="run an evaluation and write its table and chart",
                                   description="Run one of clarinav's evaluations.")
    kinds = parser.add_subparsers(dest="eval_kind", metavar="KIND", required=True)
    for module_info in sorted(pkgutil.iter_modules(eval_package.__path__), key=lambda m: m.name):
        if not module_info.name.startswith("_"):
            importlib.import_module(f"clarinav.cli.eval_commands.{module_info.name}").register(kinds)
