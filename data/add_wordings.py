"""Append a new writer's mission-pattern wordings to data/pattern_wordings.jsonl, checked.

Each line of the writer's file is `{"pattern", "wording"}` (data/README.md). A line is refused, with its line
number, when it is not JSON, names no catalogue pattern, or does not render (a slot its pattern needs is
missing, or one it cannot have is there). Lines that repeat a wording already in the file word for word, and
lines that are a team `test` wording in another case (those are never learned), are left out and counted.

    .venv/bin/python data/add_wordings.py /work/wordings/w10.jsonl --writer w10 [--dry-run]
"""

from __future__ import annotations

import argparse
import json
import random
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "src"))

from clarinav.language.translate import patterns  # noqa: E402
from clarinav.language.translate.wordings import Wording, render  # noqa: E402

TARGET = ROOT / "data" / "pattern_wordings.jsonl"


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("source", type=Path, help="the writer's file, one {pattern, wording} object per line")
    parser.add_argument("--writer", required=True, help="the writer id the lines are recorded with")
    parser.add_argument("--dry-run", action="store_true", help="check and count only")
    args = parser.parse_args()
    existing = [json.loads(line) for line in TARGET.read_text(encoding="utf-8").splitlines() if line.strip()]
    if any(record["writer"] == args.writer for record in existing):
        print(f"{TARGET}: writer '{args.writer}' is already there", file=sys.stderr)
        return 2
    seen = {record["wording"] for record in existing}
    held_out = {record["wording"].lower() for record in existing if record["split"] == "test"}
    rng = random.Random(0)
    added, repeated, held = [], 0, 0
    try:
        lines = args.source.read_text(encoding="utf-8").splitlines()
    except OSError as error:
        print(f"{args.source}: cannot read ({error.strerror})", file=sys.stderr)
        return 2
    for number, line in enumerate(lines, 1):
        if not line.strip():
            continue
        try:
            record = json.loads(line)
        except json.JSONDecodeError as error:
            print(f"{args.source}, line {number}, column {error.colno}: not JSON ({error.msg})", file=sys.stderr)
            return 2
        pattern, wording = record.get("pattern"), record.get("wording")
        if pattern not in patterns.PATTERNS or not isinstance(wording, str):
            print(f"{args.source}, line {number}, field 'pattern': not a catalogue pattern with a wording",
                  file=sys.stderr)
            return 2
        if render(Wording(pattern, wording, args.writer), rng) is None:
            print(f"{args.source}, line {number}, field 'wording': its slots do not fit {pattern}", file=sys.stderr)
            return 2
        if wording in seen:
            repeated += 1
            continue
        if wording.lower() in held_out:
            held += 1
            continue
        seen.add(wording)
        added.append({"pattern": pattern, "wording": wording, "writer": args.writer, "split": "train"})
    print(f"{len(added)} lines of {args.writer} added, {repeated} left out as repeats of a line already there, "
          f"{held} as team test wordings")
    if not args.dry_run:
        with TARGET.open("a", encoding="utf-8") as handle:
            for record in added:
                handle.write(json.dumps(record) + "\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
