"""`clarinav translate`: an instruction -> LTL over the map's region ids, said back in English."""

from __future__ import annotations

import argparse

from clarinav.cli.common import add_json_flag, add_world_option, load_world_arg, print_json, report_warning


def register(subparsers: argparse._SubParsersAction) -> None:
    from clarinav.llm import add_llm_fallback_option

    parser = subparsers.add_parser("translate", help="translate an instruction into LTL",
                                   description="Translate a navigation instruction into LTL over the map's "
                                               "region ids and say it back in English.")
    add_world_option(parser)
    add_json_flag(parser)
    parser.add_argument("--llm", metavar="SPEC", default=None,
                        help="translate with an LLM ('openai:MODEL' or 'gguf:PATH'; default $CLARINAV_LLM); "
                             "without it, the embedded translator (no network)")
    add_llm_fallback_option(parser)
    parser.add_argument("text", nargs="+", metavar="TEXT", help="the instruction")
    parser.set_defaults(handler=run)


def run(args: argparse.Namespace) -> int:
    from clarinav.language.translate import translate
    from clarinav.language.translate.choice import translator_for

    world = load_world_arg(args.world)
    result = translate(" ".join(args.text), world, translator=translator_for(args.llm, args.llm_fallback))
    for warning in result.warnings:
        report_warning(warning)
    if args.json:
        print_json(result.to_dict())
    else:
        print(f"LTL:        {result.ltl}")
        print(f"English:    {result.english}")
        print(f"Translator: {result.translator}")
    return 0
