"""`clarinav analyze`: is an instruction ambiguous on this map, and does it need a personal preference?"""

from __future__ import annotations

import argparse
import sys

from clarinav.cli.common import (
    EXIT_BAD_INPUT,
    add_json_flag,
    add_world_option,
    load_world_arg,
    print_json,
    report_error,
    report_warning,
)

EMBEDDERS = ("minilm", "tfidf", "openai")


def register(subparsers: argparse._SubParsersAction) -> None:
    parser = subparsers.add_parser(
        "analyze", help="detect ambiguity and preferences in instructions",
        description="Classify each instruction as ambiguous or clear on the given map, with a calibrated "
                    "ambiguity in [0, 1], the phrases at fault and the regions they could mean, and whether "
                    "it depends on a personal preference. Reads one instruction per line from stdin when no "
                    "TEXT is given. The model is trained once (`clarinav models build`) and cached.")
    add_world_option(parser)
    add_json_flag(parser)
    parser.add_argument("--embedder", choices=EMBEDDERS, default=None,
                        help="sentence embedder: minilm (offline; the default when its model package is "
                             "installed), tfidf (no model; the default otherwise), openai (needs "
                             "OPENAI_API_KEY)")
    parser.add_argument("--retrain", action="store_true", help="train the model again even if it is cached")
    parser.add_argument("text", nargs="*", metavar="TEXT", help="instructions (default: lines of stdin)")
    parser.set_defaults(handler=_analyze)


def _instructions(args: argparse.Namespace) -> list[tuple[str, str]]:
    """(where, text) pairs: arguments as given, stdin lines with blank lines skipped."""
    if args.text:
        return [(f"argument {i}", text) for i, text in enumerate(args.text, 1)]
    if sys.stdin.isatty():
        report_warning("reading instructions from stdin, one per line (Ctrl-D to end)")
    sys.stdin.reconfigure(errors="replace")
    return [(f"stdin line {n}", line.rstrip("\r\n")) for n, line in enumerate(sys.stdin, 1) if line.strip()]


def _describe(analysis) -> list[str]:  # analysis: clarinav.language.ambiguity.Analysis
    verdict = "AMBIGUOUS" if analysis.ambiguous else "clear"
    if analysis.needs_preference:
        verdict += ", needs preference" + (f" '{analysis.preference_key}'" if analysis.preference_key else "")
    lines = [f"{verdict} (ambiguity {analysis.ambiguity:.2f}): {analysis.text}"]
    for span in analysis.spans:
        options = ", ".join(span.candidates) if span.candidates else "nothing on this map"
        lines.append(f"  '{span.text}' [{span.start}:{span.end}] could be: {options}")
    return lines


def _analyze(args: argparse.Namespace) -> int:
    from clarinav.errors import InputError
    from clarinav.language.ambiguity import AmbiguityDetector

    world = load_world_arg(args.world, warn=not args.json)
    instructions = _instructions(args)
    if not instructions:
        raise InputError("no instruction given (pass TEXT or one instruction per line on stdin)")
    detector = AmbiguityDetector.load_default(embedder=args.embedder, retrain=args.retrain)
    status = 0
    for where, text in instructions:
        try:
            analysis = detector.analyze(text, world)
        except InputError as error:
            report_error(f"{where}: {error}")
            status = EXIT_BAD_INPUT
            continue
        for warning in analysis.warnings:
            report_warning(f"{where}: {warning}")
        if args.json:
            print_json(analysis.to_json())
        else:
            print("\n".join(_describe(analysis)), flush=True)
    return status
