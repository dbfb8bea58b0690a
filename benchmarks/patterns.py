"""Mission-pattern accuracy of the embedded translator on data/patterns.jsonl, per pattern and split.

A translation is right when it is LTL-equivalent to the labelled formula over infinite traces (Spot's
`are_equivalent`, no assumption that regions exclude each other: the strictest reading, as NL-to-LTL
benchmarks score). "dev" wordings were used to write the rules, "test" wordings were not.

    .venv/bin/python benchmarks/patterns.py [--split test] [--show-errors]
"""

from __future__ import annotations

import argparse
import json
import sys
from collections import defaultdict
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def main() -> int:
    import spot

    from clarinav.errors import ClarinavError
    from clarinav.language.translate import EmbeddedTranslator
    from clarinav.ltl import to_spot
    from clarinav.world import load_world

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--split", choices=("dev", "test", "all"), default="all")
    parser.add_argument("--show-errors", action="store_true")
    args = parser.parse_args()
    rows = [json.loads(line) for line in (ROOT / "data" / "patterns.jsonl").read_text().splitlines()]
    rows = [r for r in rows if args.split == "all" or r["split"] == args.split]
    worlds = {}
    for path in [*(ROOT / "data" / "patterns").glob("*.yaml"), *(ROOT / "worlds").glob("*.yaml")]:
        world = load_world(path)
        worlds[world.name] = world
    translator = EmbeddedTranslator().load()
    table: dict[tuple[str, str], list[int]] = defaultdict(lambda: [0, 0, 0])  # right, refused, total
    for row in rows:
        world = worlds[row["world"]]
        try:
            got = translator.translate(row["text"], world)
            right = spot.are_equivalent(spot.formula(to_spot(got.formula)), spot.formula(row["ltl"]))
            refused = False
        except ClarinavError as error:
            got, right, refused = error, False, True
        cell = table[(row["pattern"], row["split"])]
        cell[0] += right
        cell[1] += refused
        cell[2] += 1
        if args.show_errors and not right:
            said = f"refused: {got}" if refused else f"{got.ltl}  [{got.translator}]"
            print(f"  {row['split']:4} {row['pattern']:28} {row['text']!r}\n       got {said}\n       want {row['ltl']}",
                  file=sys.stderr)
    print(f"| pattern | split | right | refused | commands |\n|---|---|---:|---:|---:|")
    totals: dict[str, list[int]] = defaultdict(lambda: [0, 0, 0])
    for (pattern, split), (right, refused, total) in sorted(table.items()):
        print(f"| {pattern} | {split} | {right / total:.0%} | {refused} | {total} |")
        for key in (split, "all"):
            totals[key] = [a + b for a, b in zip(totals[key], (right, refused, total))]
    for split, (right, refused, total) in sorted(totals.items()):
        print(f"| **all** | {split} | **{right / total:.1%}** ({right}/{total}) | {refused} | {total} |")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
