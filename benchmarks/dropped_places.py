"""Places the grounding found that a translation then lacks, over every command of data/ (issue 10, item 3).

    .venv/bin/python benchmarks/dropped_places.py [--show N] [--files data/patterns.jsonl ...]

Every distinct (map, text) of the data sets with a text and a map (data/*.jsonl, data/referring/*.jsonl) is
grounded and translated by the shipped translator. Per file, the table counts:
- answered: a formula came back; `lacks` counts the answers whose formula still leaves out a place a mention
  found (none of its candidates is an atom): that is a dropped place, and must be 0; `permitted` counts those
  whose missing places are only allowed ("feel free to pass through X", `recognise.permitted_places`), which
  by design asks for nothing;
- refused, leaves out: the final check (`validation.dropped_places`) refused a formula that left out a
  mention's place: the translator lost a place the grounding found;
- refused, unknown: some mention has no candidate ("no region called ..."), so nothing may be planned;
- refused, other: any other refusal.
`--show N` prints N examples of each refusal that names places, with the mentions found, to look for causes
in the grounding (a non-place read as a place, one place read as two).
"""

from __future__ import annotations

import argparse
import collections
import json
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.append(str(ROOT / "src"))  # after PYTHONPATH: --baseline runs put another checkout first

from clarinav.errors import ClarinavError  # noqa: E402
from clarinav.language import ground  # noqa: E402
from clarinav.language.translate import translate  # noqa: E402
from clarinav.language.translate.lifting import lift_instruction  # noqa: E402
from clarinav.language.translate.recognise import permitted_places  # noqa: E402
from clarinav.world import World, load_world  # noqa: E402

MAP_DIRS = (ROOT / "worlds", ROOT / "data" / "patterns", ROOT / "data" / "referring" / "worlds",
            ROOT / "data" / "place_positions")
SKIP = {"dialogs.jsonl", "pattern_wordings.jsonl", "combination_wordings.jsonl"}  # no text on a map


def _world(name: str, cache: dict[str, World | None]) -> World | None:
    if name not in cache:
        path = next((d / f"{name}.yaml" for d in MAP_DIRS if (d / f"{name}.yaml").exists()), None)
        cache[name] = load_world(path) if path else None
    return cache[name]


def _permitted(text: str, world: World) -> set[str]:
    """The words of the places the sentence only allows (`recognise.permitted_places`), which a formula
    leaves out by design."""
    try:
        lifted = lift_instruction(text, world)
    except ClarinavError:
        return set()
    allowed = permitted_places(lifted.lifted)
    return {slot.text for slot in lifted.slots if f"p{slot.token[2:]}" in allowed}


def _files(given: list[Path]) -> list[Path]:
    if given:
        return given
    return [p for p in (*sorted((ROOT / "data").glob("*.jsonl")), *sorted((ROOT / "data" / "referring").glob("*.jsonl")))
            if p.name not in SKIP]


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--files", type=Path, nargs="*", default=[], help="jsonl files (default: all of data/)")
    parser.add_argument("--show", type=int, default=0, help="examples to print per kind of refusal")
    args = parser.parse_args()
    worlds: dict[str, World | None] = {}
    seen: set[tuple[str, str]] = set()
    rows: dict[str, collections.Counter] = {}
    examples: dict[str, list[str]] = collections.defaultdict(list)
    for path in _files(args.files):
        row = rows.setdefault(path.name, collections.Counter())
        for line in path.read_text(encoding="utf-8").splitlines():
            record = json.loads(line) if line.strip() else {}
            text, name = record.get("text"), record.get("world")
            if not text or not name or (name, text) in seen:
                continue
            seen.add((name, text))
            world = _world(name, worlds)
            if world is None:
                continue
            mentions = ground(text, world).mentions
            row["commands"] += 1
            said = "; ".join(f"{m.text!r} {m.status} {list(m.candidates)[:3]}" for m in mentions)
            try:
                atoms = translate(text, world).formula.atoms()
            except ClarinavError as error:
                reason = str(error)
                kind = ("refused, leaves out" if "leaves out" in reason
                        else "refused, unknown" if "no region called" in reason else "refused, other")
                row[kind] += 1
                if kind != "refused, other" and len(examples[kind]) < args.show:
                    examples[kind].append(f"{name}: {text!r}\n    {reason}\n    got {said}")
                continue
            row["answered"] += 1
            missing = {m.text for m in mentions if m.candidates and not set(m.candidates) & atoms}
            if missing and missing <= _permitted(text, world):
                row["permitted"] += 1  # "feel free to pass through X": being allowed somewhere asks for nothing
            elif missing:
                row["lacks"] += 1
                examples["answered, lacks"].append(f"{name}: {text!r}\n    got {said}")
    columns = ("commands", "answered", "permitted", "lacks", "refused, leaves out", "refused, unknown",
               "refused, other")
    print(f"{'file':<30}" + "".join(f"{c:>20}" for c in columns))
    total: collections.Counter = collections.Counter()
    for name, row in rows.items():
        total.update(row)
        print(f"{name:<30}" + "".join(f"{row[c]:>20}" for c in columns))
    print(f"{'ALL':<30}" + "".join(f"{total[c]:>20}" for c in columns))
    for kind, found in examples.items():
        print(f"\n{kind}:\n" + "\n".join(found))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
