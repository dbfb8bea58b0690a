"""`clarinav translate`: an instruction -> LTL over the map's region ids, said back in English; with no TEXT,
one instruction per line of stdin, each answered on its own line (a failing line does not stop the run)."""

from __future__ import annotations

import argparse
import sys

from clarinav.cli.common import (
    add_json_flag,
    add_world_option,
    load_world_arg,
    print_json,
    report_error,
    report_warning,
)


def register(subparsers: argparse._SubParsersAction) -> None:
    from clarinav.llm import add_llm_fallback_option

    parser = subparsers.add_parser("translate", help="translate an instruction into LTL",
                                   description="Translate a navigation instruction into LTL over the map's "
                                               "region ids and say it back in English. Reads one instruction "
                                               "per line from stdin when no TEXT is given; with --json a "
                                               "line that cannot be translated prints "
                                               '{"text", "error", "exit"} and the run goes on.')
    add_world_option(parser)
    add_json_flag(parser)
    parser.add_argument("--llm", metavar="SPEC", default=None,
                        help="translate with an LLM ('openai:MODEL' or 'gguf:PATH'; default $CLARINAV_LLM); "
                             "without it, the embedded translator (no network)")
    add_llm_fallback_option(parser)
    parser.add_argument("text", nargs="*", metavar="TEXT", help="the instruction (default: lines of stdin)")
    parser.set_defaults(handler=run)


def run(args: argparse.Namespace) -> int:
    from clarinav.errors import ClarinavError, InputError
    from clarinav.language.translate import translate
    from clarinav.language.translate.choice import translator_for

    world = load_world_arg(args.world, warn=not args.json)
    translator = translator_for(args.llm, args.llm_fallback)
    if args.text:
        _print(translate(" ".join(args.text), world, translator=translator), args.json)
        return 0
    if sys.stdin.isatty():
        report_warning("reading instructions from stdin, one per line (Ctrl-D to end)")
    sys.stdin.reconfigure(errors="replace")
    lines = [(n, line.rstrip("\r\n")) for n, line in enumerate(sys.stdin, 1) if line.strip()]
    if not lines:
        raise InputError("no instruction given (pass TEXT or one instruction per line on stdin)")
    status = 0
    for number, text in lines:
        try:
            result = translate(text, world, translator=translator)
        except ClarinavError as error:
            status = max(status, _failed(number, text, error, args.json))
            continue
        _print(result, args.json, text)
    return status


def _failed(number: int, text: str, error: Exception, as_json: bool) -> int:
    code = getattr(error, "exit_code", 3)
    if as_json:
        print_json({"text": text, "error": str(error), "exit": code})
    else:
        report_error(f"stdin line {number}: {error}")
    return code


def _print(result, as_json: bool, text: str | None = None) -> None:  # result: translate.Translation
    for warning in result.warnings:
        report_warning(warning)
    if as_json:
        print_json(({"text": text} if text is not None else {}) | result.to_dict())
    else:
        print(f"LTL:        {result.ltl}")
        print(f"English:    {result.english}")
        print(f"Translator: {result.translator}", flush=True)
