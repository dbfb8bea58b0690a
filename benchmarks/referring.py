"""Referring expressions translated end to end, per kind and per style: right / wrong / asked, and how many
places were grounded against an attribute the instruction states.

    python benchmarks/referring.py [--data data/referring/wild.jsonl ...] [--show] [--colour NAME=VALUE ...]

Each record is {"id", "world", "kind", "style", "text"} with "ltl" (the gold formula, Spot syntax over the
region ids of data/referring/worlds/WORLD.yaml) or "expect": "ask" (two places fit, or none has all that was
said, or the place is not on the map). For a gold formula: right = a Spot-equivalent formula, wrong = another
formula (a confident wrong answer), asked = the robot refused (a `ClarinavError`) or the analyzer reports
ambiguity, so it would ask instead of acting. For an "ask" record: right = asked, wrong = a formula with no
ambiguity reported. "contradicts" counts the records where grounding settled a mention (resolved,
collective, any) on a place whose recorded colour or size contradicts one the mention states
(`colours.contradicts`: sharing no basic colour and farther than ASK_DISTANCE, or two basic colour names that
differ; a size said that is not the recorded one, or for a comparative, "the larger X", the other end of the
scale); it must stay 0. `--show` prints every record that is not right; `--colour GROUND_AFFINITY=0.2`
overrides a threshold of `colours.choose` for the run (how docs/grounding.md calibrates them). Several --data files are scored
together and per file. The data was written for this benchmark, on worlds written for it; it is not a
blind set.
"""

from __future__ import annotations

import argparse
import collections
import json
from pathlib import Path

import spot

from clarinav.errors import ClarinavError
from clarinav.language import ground
from clarinav.language.ambiguity import AmbiguityDetector
from clarinav.language.grounding import colours
from clarinav.language.grounding.colours import colour_name, contradicts, family
from clarinav.language.grounding.index import index_of
from clarinav.language.text import tokenize
from clarinav.language.grounding.vocabulary import RELATIVE_SIZE, SIZE_WORD
from clarinav.language.translate import translate
from clarinav.world import World, load_world

DATA = Path(__file__).resolve().parents[1] / "data" / "referring"
SETTLED = ("resolved", "collective", "any")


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


def _clashes(said: str, shades: tuple[str, ...]) -> bool:
    if not shades:
        return False
    named = family(said)
    return all((named is not None and family(shade) not in (None, named)) or contradicts(said, shade)
               for shade in shades)


def contradiction(text: str, world: World) -> str | None:
    """The first settled mention grounded on a place whose colour or size contradicts one it states."""
    index = index_of(world)
    for mention in ground(text, world).mentions:
        if mention.status not in SETTLED:
            continue
        words = [t.norm for t in tokenize(mention.text)]
        # "whichever room is maroon or sage", "the red and purple rooms": a place needs one of the colours said
        either = "or" in words or "and" in words
        colours = [name for w in words if (name := colour_name(w)) is not None]
        sizes = [SIZE_WORD[w] for w in words if w in SIZE_WORD and w not in RELATIVE_SIZE]
        # "the larger X" compares the places said: it contradicts only the other end of the scale
        opposite = [{"large": "small", "small": "large"}[RELATIVE_SIZE[w]] for w in words if w in RELATIVE_SIZE
                    and RELATIVE_SIZE[w] != "medium"]
        for region in mention.candidates:
            entry = index.by_id[region]
            name_words = {w for label in (entry.id, world.region(region).name) for w in label.lower().replace("_", " ").split()}
            clashing = [said for said in colours if said not in name_words and _clashes(said, entry.shades)]
            if clashing and (not either or len(clashing) == len(colours)):
                return f"{mention.text!r} -> {region} ({', '.join(entry.shades)})"
            if entry.size is not None and (any(size != entry.size for size in sizes) or entry.size in opposite):
                return f"{mention.text!r} -> {region} (size {entry.size})"
    return None


def table(title: str, rows: dict[str, collections.Counter]) -> None:
    total: collections.Counter = collections.Counter()
    print(f"\n{title:<12} {'n':>4} {'(ask)':>6} {'right':>6} {'wrong':>6} {'asked':>6} {'right %':>8} {'contradicts':>12}")
    for key in [*sorted(rows), "OVERALL"]:
        row = total if key == "OVERALL" else rows[key]
        if key != "OVERALL":
            total.update(row)
        n = row["right"] + row["wrong"] + row["asked"]
        print(f"{key:<12} {n:>4} {row['ask items']:>6} {row['right']:>6} {row['wrong']:>6} {row['asked']:>6} "
              f"{row['right'] / n:>8.1%} {row['contradicts']:>12}")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--data", type=Path, nargs="+", default=[DATA / "wild.jsonl"], help="records to score (jsonl)")
    parser.add_argument("--show", action="store_true", help="print every record that is not right")
    parser.add_argument("--colour", action="append", default=[], metavar="NAME=VALUE",
                        help="override a colour threshold (colours.GROUND_AFFINITY, ...) for this run")
    args = parser.parse_args()
    for setting in args.colour:
        name, _, value = setting.partition("=")
        if not hasattr(colours, name) or not name.isupper():
            parser.error(f"--colour {setting}: colours has no threshold {name!r}")
        setattr(colours, name, float(value))
    worlds: dict[str, World] = {}
    detector = AmbiguityDetector.load_default()
    tables: dict[str, dict[str, collections.Counter]] = {
        name: collections.defaultdict(collections.Counter) for name in ("file", "kind", "style")}
    shown = []
    for path in args.data:
        for line in path.read_text(encoding="utf-8").splitlines():
            if not line.strip():
                continue
            record = json.loads(line)
            if record["world"] not in worlds:
                worlds[record["world"]] = load_world(DATA / "worlds" / f"{record['world']}.yaml")
            place = worlds[record["world"]]
            outcome, said = verdict(record, place, detector)
            clash = contradiction(record["text"], place)
            for name, key in (("file", path.stem), ("kind", record["kind"]), ("style", record["style"])):
                tables[name][key][outcome] += 1
                tables[name][key]["ask items"] += record.get("expect") == "ask"
                tables[name][key]["contradicts"] += clash is not None
            if outcome != "right" or clash:
                shown.append(f"{outcome:>5}  {record['id']:<18} {record['text']!r}\n       gold {record.get('ltl', 'ask')}; "
                             f"got {said}" + (f"\n       CONTRADICTS {clash}" if clash else ""))
    for name in ("file", "kind", "style") if len(args.data) > 1 else ("kind", "style"):
        table(name, tables[name])
    if args.show:
        print("\n" + "\n".join(shown))


if __name__ == "__main__":
    main()
