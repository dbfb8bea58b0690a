"""Referring expressions translated end to end, per kind and per style: right / wrong / asked.

    python benchmarks/referring.py [--data data/referring/wild.jsonl] [--show]

Each record is {"id", "world", "kind", "style", "text"} with "ltl" (the gold formula, Spot syntax over the
region ids of data/referring/worlds/WORLD.yaml) or "expect": "ask" (two places fit, or none has all that was
said, or the place is not on the map). For a gold formula: right = a Spot-equivalent formula, wrong = another
formula (a confident wrong answer), asked = the robot refused (a `ClarinavError`) or the analyzer reports
ambiguity, so it would ask instead of acting. For an "ask" record: right = asked, wrong = a formula with no
ambiguity reported. `--show` prints every record that is not right. The data was written for this benchmark,
on worlds written for it (cedar_house, quay_offices, elm_district); it is not a blind set.
"""

from __future__ import annotations

import argparse
import collections
import json
from pathlib import Path

import spot

from clarinav.errors import ClarinavError
from clarinav.language.ambiguity import AmbiguityDetector
from clarinav.language.translate import translate
from clarinav.world import World, load_world

DATA = Path(__file__).resolve().parents[1] / "data" / "referring"


def verdict(record: dict, world: World, detector: AmbiguityDetector) -> tuple[str, str]:
    """("right" | "wrong" | "asked", what clarinav said) for one record."""
    try:
        got: str | None = translate(record["text"], world).ltl
    except ClarinavError as error:
        got, said = None, f"refused: {error}"
    else:
        said = got
    asked = got is None or bool(detector.analyze(record["text"], world).ambiguous)
    if record.get("expect") == "ask":
        return ("right" if asked else "wrong"), said
    if got is not None and spot.are_equivalent(spot.formula(got), spot.formula(record["ltl"])):
        return "right", said
    return ("asked" if asked else "wrong"), said


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--data", type=Path, default=DATA / "wild.jsonl", help="records to score (jsonl)")
    parser.add_argument("--show", action="store_true", help="print every record that is not right")
    args = parser.parse_args()
    records = [json.loads(line) for line in args.data.read_text(encoding="utf-8").splitlines() if line.strip()]
    worlds: dict[str, World] = {}
    detector = AmbiguityDetector.load_default()
    by_kind: dict[str, collections.Counter] = collections.defaultdict(collections.Counter)
    by_style: dict[str, collections.Counter] = collections.defaultdict(collections.Counter)
    shown = []
    for record in records:
        if record["world"] not in worlds:
            worlds[record["world"]] = load_world(DATA / "worlds" / f"{record['world']}.yaml")
        outcome, said = verdict(record, worlds[record["world"]], detector)
        for table, key in ((by_kind, record["kind"]), (by_style, record["style"])):
            table[key][outcome] += 1
            table[key]["ask items"] += record.get("expect") == "ask"
        if outcome != "right":
            shown.append(f"{outcome:>5}  {record['id']:<18} {record['text']!r}\n       gold {record.get('ltl', 'ask')}; got {said}")
    for title, table in (("kind", by_kind), ("style", by_style)):
        total: collections.Counter = collections.Counter()
        print(f"\n{title:<12} {'n':>4} {'(ask)':>6} {'right':>6} {'wrong':>6} {'asked':>6} {'right %':>8}")
        for key in [*sorted(table), "OVERALL"]:
            row = total if key == "OVERALL" else table[key]
            if key != "OVERALL":
                total.update(row)
            n = row["right"] + row["wrong"] + row["asked"]
            print(f"{key:<12} {n:>4} {row['ask items']:>6} {row['right']:>6} {row['wrong']:>6} {row['asked']:>6} "
                  f"{row['right'] / n:>8.1%}")
    if args.show:
        print("\n" + "\n".join(shown))


if __name__ == "__main__":
    main()
