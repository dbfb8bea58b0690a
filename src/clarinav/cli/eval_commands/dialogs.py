"""`clarinav eval dialogs`: run the scripted multi-session dialogs of data/dialogs.jsonl and report the pass rate."""

from __future__ import annotations

import argparse
from pathlib import Path

from clarinav.cli.common import add_json_flag, print_json


def register(subparsers: argparse._SubParsersAction) -> None:
    parser = subparsers.add_parser(
        "dialogs", help="scripted dialog scenarios: expected formula, outcome and question budget",
        description="Run every scenario of the scenario file, each with a fresh temporary preference memory "
                    "shared by its sessions; a session passes when its outcome is the expected one, its formula "
                    "is LTL-equivalent to the expected one over the world's ids, and it asked no more questions "
                    "than allowed. Prints the table and writes it as Markdown, JSON and a chart (pass/fail per world).")
    parser.add_argument("--scenarios", default=None, metavar="FILE", help="scenario file (default: data/dialogs.jsonl)")
    parser.add_argument("--out", default="out/eval/dialogs", metavar="DIR",
                        help="output directory (default: out/eval/dialogs)")
    add_json_flag(parser)
    parser.set_defaults(handler=run)


def run(args: argparse.Namespace) -> int:
    import json

    from clarinav.dialog import DialogSession
    from clarinav.dialog.scenarios import DEFAULT_SCENARIOS, load_scenarios, markdown, run_scenario, summary
    from clarinav.language.ambiguity.data import world_named

    import sys

    from tqdm import tqdm

    scenarios = load_scenarios(args.scenarios or DEFAULT_SCENARIOS)
    results = [run_scenario(s, world_named, DialogSession)
               for s in tqdm(scenarios, desc="scripted dialogs", unit="scenario", file=sys.stderr)]
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    table = markdown(results)
    stats = summary(results)
    (out / "table.md").write_text("# Scripted dialogs\n\n" + table + "\n", encoding="utf-8")
    (out / "results.json").write_text(json.dumps(stats, indent=2), encoding="utf-8")
    chart(results, out / "dialogs.png")
    if args.json:
        print_json(stats)
    else:
        print(table)
        print(f"wrote {out / 'table.md'}, {out / 'results.json'} and {out / 'dialogs.png'}")
    return 0


def chart(results, path: Path) -> None:  # results: list[clarinav.dialog.scenarios.ScenarioResult]
    """Scenarios passed and failed per world, as horizontal stacked bars (PNG)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    worlds = sorted({r.scenario.world for r in results})
    passed = [sum(r.passed for r in results if r.scenario.world == w) for w in worlds]
    failed = [sum(not r.passed for r in results if r.scenario.world == w) for w in worlds]
    fig, ax = plt.subplots(figsize=(7, 0.5 * len(worlds) + 1.5))
    ax.barh(worlds, passed, color="#2a9d8f", label="passed")
    ax.barh(worlds, failed, left=passed, color="#b00020", label="failed")
    ax.set_xlabel("scenarios")
    total = sum(passed) + sum(failed)
    ax.set_title(f"Scripted dialogs: {sum(passed)} / {total} scenarios pass")
    ax.legend(loc="lower right")
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=120)
    plt.close(fig)
