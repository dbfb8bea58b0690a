"""`clarinav data fetch|stats`: get the public NL-to-LTL sets and count what we train on."""

from __future__ import annotations

import argparse
from collections import Counter
from pathlib import Path

from clarinav.cli.common import add_json_flag, print_json


def register(subparsers: argparse._SubParsersAction) -> None:
    parser = subparsers.add_parser(
        "data",
        help="fetch and summarise data sets",
        description="Fetch the public CleanUp and Drone sets; count our instructions.",
    )
    commands = parser.add_subparsers(dest="data_command", metavar="ACTION", required=True)

    fetch = commands.add_parser(
        "fetch",
        help="download CleanUp and Drone from GitHub",
        description=(
            "Download the CleanUp (Gopalan et al. 2018) and Drone (Oh et al. 2019) sets from their public GitHub "
            "copies into DIR/cleanup_gopalan2018 and DIR/drone_oh2019 (eng.txt / ltl.txt). Exit 3 when offline."
        ),
    )
    fetch.add_argument(
        "--dest",
        metavar="DIR",
        help="target folder (default: the user cache directory, "
        "which clarinav reads when CLARINAV_DATASETS is unset and ../shared/datasets is absent)",
    )
    fetch.add_argument("--mirror", metavar="URL", help="base URL replacing https://raw.githubusercontent.com")
    fetch.set_defaults(handler=_fetch)

    stats = commands.add_parser(
        "stats",
        help="count records per label, world and data set",
        description=(
            "Count our instructions per label and world, and the pairs and distinct formulas of the public sets."
        ),
    )
    stats.add_argument(
        "--instructions", metavar="FILE.jsonl", help="instruction file (default: data/instructions.jsonl)"
    )
    stats.add_argument("--root", metavar="DIR", help="folder of the public sets (default: see `data fetch`)")
    add_json_flag(stats)
    stats.set_defaults(handler=_stats)


def _fetch(args: argparse.Namespace) -> int:
    from clarinav.datasets.fetch import GITHUB_RAW, fetch_datasets
    from clarinav.datasets.public import cache_root

    dest = Path(args.dest) if args.dest else cache_root()
    written = fetch_datasets(dest, base_url=args.mirror or GITHUB_RAW)
    print(f"fetched {len(written)} files into {dest}")
    return 0


def _stats(args: argparse.Namespace) -> int:
    from clarinav.datasets import datasets_root, load_cleanup, load_drone, load_instructions
    from clarinav.errors import InputError

    records = load_instructions(args.instructions)
    labels = Counter(r.label for r in records)
    by_text: dict[str, set[str]] = {}
    for record in records:
        by_text.setdefault(" ".join(record.text.lower().split()), set()).add(record.label)
    worlds: dict[str, Counter[str]] = {}
    for record in records:
        worlds.setdefault(record.world, Counter())[record.label] += 1
    summaries = [
        {
            "dataset": "instructions",
            "records": len(records),
            "groups": len({r.group for r in records}),
            "distinct_texts": len(by_text),
            "map_dependent_texts": sum(1 for labels in by_text.values() if {"ambiguous", "clear"} <= labels),
            "labels": dict(sorted(labels.items())),
            "worlds": {w: dict(sorted(c.items())) for w, c in sorted(worlds.items())},
        }
    ]
    root = Path(args.root) if args.root else datasets_root()
    for name, load in (
        ("cleanup", lambda: load_cleanup(root)),
        ("drone", lambda: load_drone(root)),
        ("drone_original", lambda: load_drone(root, original=True)),
    ):
        try:
            pairs = load()
        except InputError as error:
            summaries.append({"dataset": name, "root": str(root), "available": False, "error": error.message})
            continue
        summaries.append(
            {
                "dataset": name,
                "root": str(root),
                "available": True,
                "pairs": len(pairs),
                "formulas": len({p.formula for p in pairs}),
            }
        )
    if args.json:
        for summary in summaries:
            print_json(summary)
        return 0
    _print_table(summaries)
    return 0


def _print_table(summaries: list[dict]) -> None:
    ours = summaries[0]
    columns = ["ambiguous", "clear", "preference"]
    print(
        f"instructions: {ours['records']} records in {ours['groups']} groups, {ours['distinct_texts']} distinct "
        f"texts, {ours['map_dependent_texts']} clear on one map and ambiguous on another"
    )
    print(f"  {'world':<12}" + "".join(f"{c:>12}" for c in columns) + f"{'total':>8}")
    for world, counts in ours["worlds"].items():
        print(f"  {world:<12}" + "".join(f"{counts.get(c, 0):>12}" for c in columns) + f"{sum(counts.values()):>8}")
    print(f"  {'all':<12}" + "".join(f"{ours['labels'].get(c, 0):>12}" for c in columns) + f"{ours['records']:>8}")
    for summary in summaries[1:]:
        if summary["available"]:
            print(
                f"{summary['dataset']}: {summary['pairs']} pairs, {summary['formulas']} distinct formulas "
                f"({summary['root']})"
            )
        else:
            print(f"{summary['dataset']}: not available ({summary['error']})")
