"""Short forms of long proper names, grounded and translated: right / asked / wrong place / dropped / spurious.

    python benchmarks/short_names.py [--data data/referring/short_names.jsonl] [--show] [--no-translate]

Each record (schema in data/README.md, "Referring expressions") lists the place mentions its text must have:
`{"regions": [id], "status": "resolved"}` for a short form that fits one place ("the Kroger", "Main and 3rd",
"St. Catherine's") or `{"offers": [...], "status": "ask"}` for one that fits several ("the Holiday Inn" with two);
words that are not places ("each landmark", "any order", "a detour to") have no entry. Per expected mention:
- right: resolved to that place, or (ask) ambiguous/unknown offering at least those places;
- asked: a unique place asked about instead (ambiguous or unknown offering it);
- wrong: grounded to another place, or (ask) grounded to one place without asking;
- dropped: no mention covers it, or an unknown mention that offers nothing (the robot cannot act on it).
Per record, spurious counts mentions found beyond the expected ones (a non-place read as a place).
Translation (unless --no-translate), on records whose mentions are all unique places: kept = the formula
names exactly those places; dropped = a place is missing; extra = it names another; refused = no formula.
"""

from __future__ import annotations

import argparse
import collections
import json
import time
from pathlib import Path

import spot

from clarinav.errors import ClarinavError
from clarinav.language import ground
from clarinav.language.grounding.model import Mention
from clarinav.language.translate import translate
from clarinav.world import World, load_world

DATA = Path(__file__).resolve().parents[1] / "data" / "referring"
OUTCOMES = ("right", "asked", "wrong", "dropped")


def _outcome(expected: dict, mention: Mention | None) -> str:
    if mention is None or (mention.status == "unknown" and not mention.candidates):
        return "dropped"
    asking = mention.status in ("ambiguous", "unknown")
    if expected["status"] == "ask":
        if asking and set(expected["offers"]) <= set(mention.candidates):
            return "right"
        return "wrong"
    if mention.status == expected["status"] and set(mention.candidates) == set(expected["regions"]):
        return "right"
    if asking and set(expected["regions"]) <= set(mention.candidates):
        return "asked"
    return "wrong"


def _aligned(expected: list[dict], mentions: tuple[Mention, ...]) -> tuple[list[Mention | None], int]:
    """Each expected mention's found mention and the spurious count: in text order one to one when there are
    as many as expected, else by the regions they share."""
    if len(mentions) == len(expected):
        return list(mentions), 0
    out: list[Mention | None] = []
    k = 0
    for item in expected:
        want = set(item.get("regions") or item.get("offers"))
        found = next((m for m in mentions[k:] if want & set(m.candidates)), None)
        if found is None:
            out.append(None)
            continue
        k = mentions.index(found) + 1
        out.append(found)
    used = {id(m) for m in out if m is not None}
    return out, sum(1 for m in mentions if id(m) not in used)


def _translation(record: dict, world: World) -> str:
    wanted = {item["regions"][0] for item in record["mentions"]}
    try:
        got = translate(record["text"], world).ltl
    except ClarinavError:
        return "refused"
    atoms = {str(ap) for ap in spot.atomic_prop_collect(spot.formula(got))} & {p.id for p in world.places}
    if wanted - atoms:
        return "dropped"
    return "extra" if atoms - wanted - {world.start_region} else "kept"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--data", type=Path, default=DATA / "short_names.jsonl", help="records to score (jsonl)")
    parser.add_argument("--show", action="store_true", help="print every record that is not right")
    parser.add_argument("--no-translate", action="store_true", help="score the grounding only")
    args = parser.parse_args()
    records = [json.loads(line) for line in args.data.read_text(encoding="utf-8").splitlines() if line.strip()]
    worlds: dict[str, World] = {}
    by_form: dict[str, collections.Counter] = collections.defaultdict(collections.Counter)
    translated: collections.Counter = collections.Counter()
    shown, times = [], []
    for record in records:
        if record["world"] not in worlds:
            worlds[record["world"]] = load_world(DATA / "worlds" / f"{record['world']}.yaml")
        world = worlds[record["world"]]
        started = time.perf_counter()
        mentions = ground(record["text"], world).mentions
        times.append(time.perf_counter() - started)
        found, spurious = _aligned(record["mentions"], mentions)
        outcomes = [_outcome(item, m) for item, m in zip(record["mentions"], found)]
        row = by_form[record["form"]]
        row.update(outcomes)
        row["spurious"] += spurious
        row["records"] += 1
        row["records right"] += spurious == 0 and all(o == "right" for o in outcomes)
        said = "; ".join(f"{m.text!r} {m.status} {list(m.candidates)[:4]}" for m in mentions)
        trans = ""
        if not args.no_translate and all(item["status"] == "resolved" for item in record["mentions"]):
            trans = _translation(record, world)
            translated[trans] += 1
        if spurious or any(o != "right" for o in outcomes) or trans not in ("", "kept"):
            shown.append(f"{record['id']:<22} {record['text']!r}\n    {outcomes} spurious {spurious} "
                         f"translation {trans or '-'}\n    got {said}")
    total: collections.Counter = collections.Counter()
    print(f"{'form':<13} {'records':>7} {'all right':>9} {'mentions':>8} "
          + " ".join(f"{o:>7}" for o in OUTCOMES) + f" {'spurious':>8}")
    for form in [*sorted(by_form), "OVERALL"]:
        row = total if form == "OVERALL" else by_form[form]
        if form != "OVERALL":
            total.update(row)
        n = sum(row[o] for o in OUTCOMES)
        print(f"{form:<13} {row['records']:>7} {row['records right']:>9} {n:>8} "
              + " ".join(f"{row[o]:>7}" for o in OUTCOMES) + f" {row['spurious']:>8}")
    n = sum(total[o] for o in OUTCOMES)
    print(f"\nmentions right {total['right'] / n:.1%}, records right {total['records right'] / total['records']:.1%}; "
          f"median ground {sorted(times)[len(times) // 2] * 1000:.2f} ms (first call per map builds its index)")
    if translated:
        print("translation of the records with unique places only: "
              + ", ".join(f"{k} {translated[k]}" for k in ("kept", "dropped", "extra", "refused")))
    if args.show:
        print("\n" + "\n".join(shown))


if __name__ == "__main__":
    main()
