"""Calibrate the synonym thresholds of `clarinav.language.grounding.synonyms` on data/referring/synonyms.jsonl.

For each candidate grounding threshold (with the module's MARGIN and ASK_SIMILARITY) it prints how many
phrases would be grounded right, grounded wrong (a place it does not mean, or any place for a phrase the map
lacks), asked about with the right place among the offers, or left unknown. Usage:

    python benchmarks/synonyms.py [--margin M] [--ask A] [--data data/referring/synonyms_check.jsonl]

data/referring/synonyms.jsonl is what the thresholds and the synonym table were written with;
data/referring/synonyms_check.jsonl was written afterwards, to check them.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from clarinav.language import ground
from clarinav.language.grounding import synonyms
from clarinav.language.grounding.index import index_of
from clarinav.world import load_world

DATA = Path(__file__).resolve().parents[1] / "data" / "referring"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--margin", type=float, default=synonyms.MARGIN)
    parser.add_argument("--ask", type=float, default=synonyms.ASK_SIMILARITY)
    parser.add_argument("--data", type=Path, default=DATA / "synonyms.jsonl", help="phrases to score (jsonl)")
    args = parser.parse_args()
    records = [json.loads(line) for line in args.data.read_text().splitlines() if line]
    worlds = {name: load_world(DATA / "worlds" / f"{name}.yaml") for name in {r["world"] for r in records}}
    scored = []
    for record in records:
        match = synonyms.similar(index_of(worlds[record["world"]]), record["phrase"])
        if match is None:
            raise SystemExit("the MiniLM model is not installed")
        kind = {r for r in match.regions[: len(record["regions"]) or 1]}
        scored.append((record, match, kind == set(record["regions"])))
    positives = sum(1 for r in records if r["regions"])
    print(f"{len(records)} phrases ({positives} with a meaning on their map), margin {args.margin}, ask {args.ask}")
    print(f"{'ground at':>9} | {'right':>5} | {'wrong':>5} | {'asked, offers it':>16} | {'asked, wrong':>12} | {'unknown':>7}")
    for threshold in (0.60, 0.65, 0.70, 0.75, 0.80, 0.85, 0.90):
        right = wrong = asked = asked_wrong = unknown = 0
        for record, match, correct in scored:
            if match.similarity >= threshold and match.lead >= args.margin:
                right += bool(record["regions"]) and correct
                wrong += not (record["regions"] and correct)
            elif match.similarity >= args.ask:
                offered = set(match.regions)
                if record["regions"] and set(record["regions"]) <= offered:
                    asked += 1
                else:
                    asked_wrong += 1
            else:
                unknown += 1
        print(f"{threshold:>9.2f} | {right:>5} | {wrong:>5} | {asked:>16} | {asked_wrong:>12} | {unknown:>7}")
    print()
    print("the whole grounding (synonym table, then MiniLM) on 'go to the <phrase>' (an ambiguous or unknown mention"
          " with candidates is asked about):")
    outcome = {"right": 0, "wrong": 0, "asked, offers it": 0, "asked, wrong offers": 0, "asked, not on the map": 0,
               "unknown": 0}
    misses = []
    for record in records:
        world = worlds[record["world"]]
        [mention] = ground(f"go to the {record['phrase']}", world).mentions or [None]
        if mention is None or (mention.status == "unknown" and not mention.candidates):
            kind = "unknown"
        elif mention.status == "ambiguous" and set(mention.candidates) == set(record["regions"]):
            kind = "right"  # "the washroom" with two restrooms: the meaning is found, the robot asks which
        elif mention.status in ("unknown", "ambiguous") and not record["regions"]:
            kind = "asked, not on the map"
        elif mention.status in ("unknown", "ambiguous"):
            offers = set(record["regions"]) <= set(mention.candidates)
            kind = "asked, offers it" if offers else "asked, wrong offers"
        else:
            kind = "right" if set(mention.candidates) == set(record["regions"]) else "wrong"
        outcome[kind] += 1
        if kind in ("wrong", "asked, wrong offers") or (kind == "unknown" and record["regions"]):
            got = "nothing" if mention is None else f"{mention.status} {', '.join(mention.candidates[:4])}"
            misses.append(f"  {kind:>19}: {record['world']} {record['phrase']!r} -> {got} "
                          f"(means {', '.join(record['regions']) or 'nothing here'})")
    print("  " + ", ".join(f"{k}: {v}" for k, v in outcome.items()))
    print("\n".join(misses))
    print()
    for record, match, correct in sorted(scored, key=lambda item: -item[1].similarity):
        mark = "ok " if correct and record["regions"] else "   " if not record["regions"] else "BAD"
        print(f"{mark} {match.similarity:.2f} lead {match.lead:.2f}  {record['world']:>13}  {record['phrase']!r} -> "
              f"{', '.join(match.regions[:3])}  (means {', '.join(record['regions']) or 'nothing here'})")


if __name__ == "__main__":
    main()
