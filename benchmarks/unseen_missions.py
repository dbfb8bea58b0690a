"""Accuracy of the shipped embedded translator on hand-written mission commands with their parts' patterns
(data/patterns_unseen.jsonl, data/patterns_clauses.jsonl, data/patterns_clauses_check.jsonl: the schema of
tests/language/translate/test_unseen_missions.py; maps in data/patterns/). A translation is right when it is
equivalent to the parts' formula under Spot (infinite traces); a refusal is counted apart; "dropped" counts
answers whose places differ from the command's, "contradicted" answers that may enter a place the command
forbids. Both must stay at zero.

    .venv/bin/python benchmarks/unseen_missions.py [--data data/patterns_clauses.jsonl ...] [--details out.jsonl]
"""

from __future__ import annotations

import argparse
import json
import sys
from collections import Counter
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "src"))

from clarinav.datasets import read_jsonl  # noqa: E402
from clarinav.errors import ClarinavError  # noqa: E402
from clarinav.language.translate import EmbeddedTranslator  # noqa: E402
from clarinav.language.translate.combination_wordings import part_formula  # noqa: E402
from clarinav.ltl import Atom, conj, to_spot  # noqa: E402
from clarinav.world import load_world  # noqa: E402


def forbidden(parts: list[dict]) -> list[str]:
    return [p for part in parts if part["pattern"] == "global_avoidance" for p in part["places"]]


def shape(parts: list[dict]) -> str:
    return "+".join(part["pattern"] for part in parts)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--data", nargs="+", type=Path, default=[ROOT / "data" / "patterns_clauses.jsonl"])
    parser.add_argument("--details", type=Path, help="write each answer as a JSON line here")
    args = parser.parse_args(argv)
    import spot

    translator = EmbeddedTranslator()
    worlds: dict = {}
    tally: Counter = Counter()
    per_shape: dict[str, Counter] = {}
    details = []
    for path in args.data:
        for where, command in read_jsonl(path):
            world = worlds.setdefault(command["world"], load_world(ROOT / "data" / "patterns" / f"{command['world']}.yaml"))
            atoms = {place.id: Atom(place.id) for place in world.places}
            gold = conj(*(part_formula(p, atoms) for p in command["parts"]))
            row = {"file": path.name, "line": where.line, "text": command["text"], "gold": to_spot(gold)}
            try:
                answer = translator.translate(command["text"], world)
            except ClarinavError as error:
                row.update(outcome="refused", reason=str(error))
            else:
                right = spot.are_equivalent(spot.formula(answer.ltl), spot.formula(row["gold"]))
                row.update(outcome="right" if right else "wrong", ltl=answer.ltl, translator=answer.translator)
                if answer.formula.atoms() != gold.atoms():
                    tally["dropped"] += 1
                    row["dropped"] = True
                for place in forbidden(command["parts"]):
                    if not spot.translate(spot.formula(f"({answer.ltl}) & F {place}")).is_empty():
                        tally["contradicted"] += 1
                        row["contradicted"] = True
            tally[row["outcome"]] += 1
            per_shape.setdefault(shape(command["parts"]), Counter())[row["outcome"]] += 1
            details.append(row)
    total = sum(tally[k] for k in ("right", "wrong", "refused"))
    print(f"| pattern(s) | n | right | wrong | refused |\n|---|---:|---:|---:|---:|")
    for name, counts in sorted(per_shape.items()):
        print(f"| {name} | {sum(counts.values())} | {counts['right']} | {counts['wrong']} | {counts['refused']} |")
    print(f"| **all** | {total} | {100 * tally['right'] / total:.1f} % | {100 * tally['wrong'] / total:.1f} % | "
          f"{100 * tally['refused'] / total:.1f} % |")
    print(f"dropped places: {tally['dropped']}, contradicted prohibitions: {tally['contradicted']}")
    if args.details:
        args.details.write_text("".join(json.dumps(r, ensure_ascii=False) + "\n" for r in details), "utf-8")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
