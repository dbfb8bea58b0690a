"""Append a new writer's mission-pattern wordings to data/pattern_wordings.jsonl, checked.

Each line of the writer's file is `{"pattern", "wording"}` (data/README.md; the writers' page, SPEC.md, gives
the same schema). A line is malformed when it is not a JSON object of exactly those two fields, names no
catalogue pattern, uses a slot the page does not define, or lacks one its pattern needs: a list pattern names
`{L}` or single places `{A}`, `{B}`, ... with none skipped (never both); a pair pattern `{A}` and `{B}` only;
a counting pattern `{P}` and a count (`{N}`, `{D}` or `{T}`). Every malformed line is reported on stderr
with its line number and field, and then nothing is added (exit 2). Lines that repeat a wording already in
the file word for word, and lines that are a team `test` wording in another case (those are never learned),
are left out and counted.

    .venv/bin/python data/add_wordings.py /work/wordings/w10.jsonl --writer w10 [--dry-run]
"""

from __future__ import annotations

import argparse
import json
import random
import re
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "src"))

from clarinav.ltl import patterns  # noqa: E402
from clarinav.language.translate.wordings import SLOT, Wording, render  # noqa: E402

TARGET = ROOT / "data" / "pattern_wordings.jsonl"
FIELDS = {"pattern", "wording"}
PLACE_LETTERS = "ABCD"
SLOTS = {"L", *PLACE_LETTERS, "P", "N", "D", "T"}


def slot_problem(pattern: str, wording: str) -> str | None:
    """Why the wording's slots do not fit its pattern (the writers' page), or None."""
    slots = set(SLOT.findall(wording))
    unknown = set(re.findall(r"\{([^{}]*)\}", wording)) - SLOTS
    if unknown:
        return f"unknown slot {{{sorted(unknown)[0]}}}"
    kind = patterns.PATTERNS[pattern].kind
    if kind == "count":
        if "P" not in slots:
            return "a counting pattern needs its place {P}"
        if not slots & {"N", "D", "T"}:
            return "a counting pattern needs a count {N}, {D} or {T}"
        extra = slots - {"P", "N", "D", "T"}
        return f"a counting pattern has one place, not {{{sorted(extra)[0]}}}" if extra else None
    if slots & {"P", "N", "T"}:
        return f"{{{sorted(slots & {'P', 'N', 'T'})[0]}}} is only for counting patterns"
    letters = sorted(slots & set(PLACE_LETTERS))
    if kind == "pair":
        return None if slots == {"A", "B"} else "a pair pattern names exactly {A} and {B}"
    if "L" in slots:
        return "a list {L} and single places {A}.. are not mixed" if letters else None
    if not letters:
        return "a list pattern needs {L} or single places {A}, {B}, ..."
    if letters != list(PLACE_LETTERS[:len(letters)]):
        return f"single places must start at {{A}} with none skipped, not {', '.join(letters)}"
    return None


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
    malformed = 0
    for number, line in enumerate(lines, 1):
        if not line.strip():
            continue
        where = f"{args.source}, line {number}"
        try:
            record = json.loads(line)
        except json.JSONDecodeError as error:
            print(f"{where}, column {error.colno}: not JSON ({error.msg})", file=sys.stderr)
            malformed += 1
            continue
        if not isinstance(record, dict) or set(record) != FIELDS:
            fields = sorted(set(record) ^ FIELDS) if isinstance(record, dict) else ["(not an object)"]
            print(f"{where}, field '{fields[0]}': a line has exactly the fields 'pattern' and 'wording'",
                  file=sys.stderr)
            malformed += 1
            continue
        pattern, wording = record["pattern"], record["wording"]
        if pattern not in patterns.PATTERNS or not isinstance(wording, str):
            field = "pattern" if pattern not in patterns.PATTERNS else "wording"
            print(f"{where}, field '{field}': not a catalogue pattern with a wording", file=sys.stderr)
            malformed += 1
            continue
        why = slot_problem(pattern, wording)
        if why is None and render(Wording(pattern, wording, args.writer), rng) is None:
            why = "its slots do not render"
        if why is not None:
            print(f"{where}, field 'wording': {why} ({pattern})", file=sys.stderr)
            malformed += 1
            continue
        if wording in seen:
            repeated += 1
            continue
        if wording.lower() in held_out:
            held += 1
            continue
        seen.add(wording)
        added.append({"pattern": pattern, "wording": wording, "writer": args.writer, "split": "train"})
    if malformed:
        print(f"{args.source}: {malformed} malformed lines, nothing added", file=sys.stderr)
        return 2
    print(f"{len(added)} lines of {args.writer} added, {repeated} left out as repeats of a line already there, "
          f"{held} as team test wordings")
    if not args.dry_run:
        with TARGET.open("a", encoding="utf-8") as handle:
            for record in added:
                handle.write(json.dumps(record) + "\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
