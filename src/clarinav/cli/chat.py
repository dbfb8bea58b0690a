"""`clarinav chat`: talk to the robot, errand after errand; it asks what is unclear, remembers your
preferences, and plans each errand from where the last one left it."""

from __future__ import annotations

import argparse
import sys

from clarinav.cli.common import (
    EXIT_BAD_INPUT,
    EXIT_INFEASIBLE,
    EXIT_OK,
    add_json_flag,
    add_world_option,
    load_world_arg,
    print_json,
    report_error,
    report_warning,
)


def register(subparsers: argparse._SubParsersAction) -> None:
    from clarinav.llm import add_llm_option

    parser = subparsers.add_parser(
        "chat", help="talk to the robot: clarifying questions, preferences, spec, plan",
        description="A conversation: give instructions one after another; for each the robot asks about what "
                    "the map does not settle and about personal preferences (remembered per user), says the "
                    "LTL formula back, and plans from where it stands. 'where are you?', 'you are in the lab "
                    "now', 'cancel', 'what do you remember about me?', 'forget my favourite room' and "
                    "corrections ('no, I meant the small one') work too. 'exit', 'quit' or the end of input "
                    "end the conversation. With stdin not a terminal, each line is one user turn (echoed after "
                    "'you>' unless --json). Exit "
                    "status of the last errand: 0 planned (or cancelled), 3 cannot be done, 2 on bad input "
                    "or when the input ends while the robot waits for an answer.")
    add_world_option(parser)
    parser.add_argument("--user", "-u", required=True, help="who is speaking (preferences are kept per user)")
    parser.add_argument("--memory", metavar="PATH", default=None,
                        help="preference store: SQLite file or postgresql:// URL (default $CLARINAV_MEMORY, "
                             "else the user data directory)")
    parser.add_argument("--yes", "-y", action="store_true", help="do not ask to confirm the formula")
    parser.add_argument("--plot", metavar="out.png",
                        help="draw the map and the last planned path (.png or .svg)")
    parser.add_argument("--at", metavar="REGION", default=None,
                        help="region id where the robot stands at the start (default: the map's start)")
    parser.add_argument("--max-questions", type=int, default=3, metavar="N",
                        help="questions per kind and errand before giving up (default: 3)")
    add_llm_option(parser)
    add_json_flag(parser)
    parser.set_defaults(handler=run)


def _translator(llm):
    """The LLM translator when an LLM is configured, else None (the embedded translator)."""
    if llm is None:
        return None
    from clarinav.language.translate.llm import LLMTranslator

    return LLMTranslator(llm)


def _turns(interactive: bool):
    from clarinav.dialog.transcript import USER

    while True:
        try:
            line = input(USER) if interactive else sys.stdin.readline()
        except EOFError:
            return
        if not interactive and line == "":
            return
        if line.strip():
            yield line.strip()


def run(args: argparse.Namespace) -> int:
    from clarinav.dialog import DialogSession, Question
    from clarinav.dialog.transcript import USER, render
    from clarinav.errors import InputError
    from clarinav.llm import chat_model_from_args
    from clarinav.memory import open_store

    if args.plot and not args.plot.lower().endswith((".png", ".svg")):
        raise InputError(f"--plot must end in .png or .svg, got '{args.plot}'")
    world = load_world_arg(args.world, warn=not args.json)
    if args.at is not None and not world.has(args.at):
        raise InputError(f"--at: unknown region '{args.at}' in world '{world.name}' (known: {', '.join(world.ids)})")
    llm = chat_model_from_args(args)
    interactive = sys.stdin.isatty() and not args.json
    waiting = False      # the robot's last word was a question
    with open_store(args.memory) as store:
        session = DialogSession(world, args.user, store=store, translator=_translator(llm), llm=llm,
                                max_questions=args.max_questions, confirm=not args.yes, position=args.at)
        if interactive:
            print(f"Talking about the map '{world.name}' as {session.user}. Tell me where to go; 'exit' or "
                  "Ctrl-D ends.")
        shown_warnings = 0
        for turn in _turns(interactive):
            if not interactive and not args.json:
                print(f"{USER}{turn}")
            events = session.reply(turn)
            for message in session.warnings[shown_warnings:]:
                report_warning(message)
            shown_warnings = len(session.warnings)
            for event in events:
                print_json(event.to_json()) if args.json else print(render(event), flush=True)
            if events:
                waiting = isinstance(events[-1], Question)
            if session.finished:
                break
        if not session.finished:
            session.end()
            if interactive:
                print()
    if args.plot and session.plan is not None and session.plan.satisfiable:
        from clarinav.planning import plot_plan

        plot_plan(world, session.plan, args.plot)
        if not args.json:
            print(f"wrote {args.plot}")
    if waiting or session.outcome is None:
        report_error("the input ended while the robot was waiting for an answer" if waiting
                     else "the input ended before any instruction")
        return EXIT_BAD_INPUT
    return EXIT_INFEASIBLE if session.outcome == "infeasible" else EXIT_OK
