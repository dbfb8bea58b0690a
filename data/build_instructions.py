"""Build data/instructions.jsonl from the hand-written seeds in data/seeds/*.yaml.

    .venv/bin/python data/build_instructions.py            # writes data/instructions.jsonl
    .venv/bin/python data/build_instructions.py --check    # fails if the file is not what the seeds give

Every record is validated before anything is written: region ids must exist in the record's world (loaded
with clarinav.world.load_world), spans must index the text, every formula must parse (with clarinav.ltl
when it offers `parse`, else with Spot) and use only the world's region ids, and no text may carry two
labels on the same map. Any failure stops the build with the file and field at fault.
"""

from __future__ import annotations

import argparse
import json
import re
import sys
from collections import Counter
from pathlib import Path

import yaml

from clarinav.datasets.schema import Instruction, instruction_from_dict
from clarinav.datasets.seeds import expand_seed_file
from clarinav.errors import ClarinavError, InputError, Location
from clarinav.world import World, load_world

DATA = Path(__file__).resolve().parent
WORLDS = DATA.parent / "worlds"
OUTPUT = DATA / "instructions.jsonl"
VARIANTS = {"ambiguous": 3, "clear": 3, "preference": 2}


def build() -> list[Instruction]:
    worlds = {path.stem: load_world(path) for path in sorted(WORLDS.glob("*.yaml"))}
    records: list[Instruction] = []
    for path in sorted((DATA / "seeds").glob("*.yaml")):
        data = yaml.safe_load(path.read_text(encoding="utf-8"))
        records.extend(expand_seed_file(data, path.stem, worlds, VARIANTS, str(path)))
    validate(records, worlds)
    return records


def validate(records: list[Instruction], worlds: dict[str, World]) -> None:
    parse = _formula_parser()
    seen_ids: set[str] = set()
    labels: dict[tuple[str, str], str] = {}
    for record in records:
        where = Location(file=str(OUTPUT), field=record.id)
        instruction_from_dict(record.to_dict(), file=str(OUTPUT))
        if record.id in seen_ids:
            raise InputError("duplicate id", where)
        seen_ids.add(record.id)
        world = worlds[record.world]
        regions = [c for s in record.spans for c in s.candidates] + [r for a in record.answers for r in a.regions]
        for region_id in regions:
            world.region(region_id)
        for formula in [record.ltl] + [a.ltl for a in record.answers]:
            if formula is not None:
                unknown = parse(formula) - set(world.ids)
                if unknown:
                    raise InputError(f"formula {formula!r} uses unknown atoms {sorted(unknown)}", where)
        for phrase in [record.question or ""] + [f"{a.answer} {a.rewrite}" for a in record.answers]:
            if re.search(r"[{}\[\]]", phrase):
                raise InputError(f"unfilled placeholder or bracket in {phrase!r}", where)
        key = (record.world, " ".join(record.text.lower().split()))
        if labels.setdefault(key, record.label) != record.label:
            raise InputError(f"text {record.text!r} is both {labels[key]} and {record.label}", where)


def _formula_parser():
    """A function returning the atoms of a formula, raising InputError when it does not parse.

    clarinav.ltl reads it when present (the project's own parser); Spot is the fallback. Spot also
    re-reads it when installed, so the file stays valid input for both.
    """
    try:
        from clarinav.ltl.parse import parse as project_parse
    except ImportError:
        project_parse = None
    try:
        import spot
    except ImportError:
        spot = None
    if project_parse is None and spot is None:
        raise InputError("cannot check formulas: neither clarinav.ltl nor spot is importable")

    def atoms(formula: str) -> set[str]:
        found: set[str] = set()
        if project_parse is not None:
            found = set(project_parse(formula).atoms())
        if spot is not None:
            try:
                parsed = spot.formula(formula)
            except SyntaxError as exc:
                raise InputError(f"formula {formula!r} does not parse in Spot: {exc}") from None
            found = {str(a) for a in spot.atomic_prop_collect(parsed)}
        return found

    return atoms


def render(records: list[Instruction]) -> str:
    return "".join(json.dumps(r.to_dict(), ensure_ascii=False) + "\n" for r in records)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--check", action="store_true", help="verify the file instead of writing it")
    args = parser.parse_args()
    try:
        records = build()
    except ClarinavError as error:
        print(f"build_instructions: error: {error}", file=sys.stderr)
        return 2
    text = render(records)
    counts = Counter(r.label for r in records)
    summary = ", ".join(f"{counts[label]} {label}" for label in ("ambiguous", "clear", "preference"))
    if args.check:
        if not OUTPUT.exists() or OUTPUT.read_text(encoding="utf-8") != text:
            print(f"build_instructions: {OUTPUT} is out of date; rebuild it", file=sys.stderr)
            return 1
        print(f"{OUTPUT} is up to date ({summary})")
        return 0
    OUTPUT.write_text(text, encoding="utf-8")
    print(
        f"wrote {len(records)} records to {OUTPUT} ({summary}; "
        f"{len({r.group for r in records})} groups, {len({r.world for r in records})} worlds)"
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
