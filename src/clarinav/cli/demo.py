"""`clarinav demo`: the paper's dialog figure, end to end, offline: questions, answers, spec, plan, plot."""

from __future__ import annotations

import argparse
from pathlib import Path

from clarinav.cli.common import EXIT_INFEASIBLE, EXIT_OK, report_error

WORLD = "paper.yaml"
SESSIONS = (
    ("Go to the room, then my favourite room, and avoid the blue room",
     ("the green one", "I like the red room best", "yes", "now go back to where you started", "yes")),
    ("Go to my favourite room and then the green room", ("yes", "where are you?")),
)


def register(subparsers: argparse._SubParsersAction) -> None:
    parser = subparsers.add_parser(
        "demo", help="scripted dialog on worlds/paper.yaml: questions, preference memory, spec, plan",
        description="Play the paper's dialog on worlds/paper.yaml with a temporary preference memory: an "
                    "ambiguous instruction with a preference, the clarifying questions and answers, the LTL "
                    "formula said back, the plan and its plot, then a second errand from where the robot "
                    "stopped; then a second conversation that reuses the remembered preference without "
                    "asking. Runs offline.")
    parser.add_argument("--out", default="out/demo", metavar="DIR", help="where to write plan.png "
                                                                         "(default: out/demo)")
    parser.set_defaults(handler=run)


def run(args: argparse.Namespace) -> int:
    import tempfile

    from clarinav.dialog import DialogSession
    from clarinav.dialog.transcript import USER, render
    from clarinav.memory import open_store
    from clarinav.planning import plot_plan
    from clarinav.resources import worlds_dir
    from clarinav.world import load_world

    world = load_world(worlds_dir() / WORLD)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    print(f"Map '{world.name}': {world.description}")
    path = out / "plan.png"
    drawn = False
    with tempfile.TemporaryDirectory() as memory_dir, open_store(Path(memory_dir) / "memory.sqlite3") as store:
        for number, (instruction, answers) in enumerate(SESSIONS, start=1):
            print(f"\n--- session {number} (user: alice) ---")
            session = DialogSession(world, "alice", store=store)
            for turn in (instruction, *answers):
                print(f"{USER}{turn}")
                for event in session.reply(turn):
                    print(render(event))
                if session.plan is not None and not drawn:
                    plot_plan(world, session.plan, path)
                    drawn = True
            if session.outcome != "plan" or session.busy:
                report_error(f"the demo dialog ended without a plan (state {session.state.value})")
                return EXIT_INFEASIBLE
            session.end()
        remembered = ", ".join(f"{p.key} = {', '.join(p.regions)}" for p in store.list("alice", world.name))
    print(f"\nremembered for alice on '{world.name}': {remembered}")
    print(f"wrote {path}")
    return EXIT_OK
