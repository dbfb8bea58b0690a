"""Build data/patterns.jsonl: mission-pattern commands (our own wordings) on the maps of data/patterns/ and
two example worlds, each labelled with its pattern, its places in mission order and its LTL formula.

The wordings are the team's lines (writer "team") of data/pattern_wordings.jsonl. Each is a command with
slots: {L} a list of places, {A} {B} single places, {N} a number of visits said in words, {D} the same
number in digits. Wordings are split in two: "dev" wordings were used
to write the recogniser's rules, "test" wordings were written apart and are only scored (tests and
`benchmarks/patterns.py`). Places are drawn with a fixed seed.

    .venv/bin/python data/build_patterns.py          # writes data/patterns.jsonl
    .venv/bin/python data/build_patterns.py --check  # exit 1 if the committed file differs
"""

from __future__ import annotations

import json
import random
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "src"))

from clarinav.ltl import patterns  # noqa: E402
from clarinav.ltl import Atom, to_spot  # noqa: E402
from clarinav.world import load_world  # noqa: E402

MAPS = ("data/patterns/harbor_town.yaml", "data/patterns/campus.yaml", "data/patterns/downtown.yaml",
        "worlds/office.yaml", "worlds/hospital.yaml")
PER_WORDING = 3
NUMBER_WORDS = {1: "one", 2: "two", 3: "three", 4: "four", 5: "five"}
TIMES_WORDS = {1: "once", 2: "twice", 3: "three times", 4: "four times", 5: "five times"}

# pattern -> how many places {L} may hold
SIZES = {
    "visit": (1, 5),
    "sequenced_visit": (2, 5),
    "ordered_visit": (2, 5),
    "strictly_ordered_visit": (2, 5),
    "fair_visit": (2, 4),
    "patrolling": (1, 5),
    "sequenced_patrolling": (2, 4),
    "past_avoidance": (2, 2),
    "global_avoidance": (1, 5),
    "future_avoidance": (2, 2),
    "lower_restricted_avoidance": (1, 1),
    "upper_restricted_avoidance": (1, 1),
    "exact_restricted_avoidance": (1, 1),
    "instantaneous_reaction": (2, 2),
    "delayed_reaction": (2, 2),
    "prompt_reaction": (2, 2),
    "bound_reaction": (2, 2),
    "bound_delay": (2, 2),
    "wait": (2, 2),
}


def team_wordings() -> dict[str, tuple[tuple[int, int], list[str], list[str]]]:
    """pattern -> (list sizes, dev wordings, test wordings): the team's wordings of pattern_wordings.jsonl."""
    table: dict[str, tuple[tuple[int, int], list[str], list[str]]] = {}
    for line in (ROOT / "data" / "pattern_wordings.jsonl").read_text(encoding="utf-8").splitlines():
        record = json.loads(line)
        if record["writer"] != "team":
            continue
        sizes, dev, test = table.setdefault(record["pattern"], (SIZES[record["pattern"]], [], []))
        (dev if record["split"] == "dev" else test).append(record["wording"])
    return table


def _list(names: list[str]) -> str:
    return names[0] if len(names) == 1 else ", ".join(names[:-1]) + " and " + names[-1]


def examples() -> list[dict]:
    rng = random.Random(0)
    worlds = [load_world(ROOT / path) for path in MAPS]
    rows = []
    for name, (sizes, dev, test) in team_wordings().items():
        pattern = patterns.PATTERNS[name]
        for split, wordings in (("dev", dev), ("test", test)):
            for wording in wordings:
                for _ in range(PER_WORDING):
                    world = rng.choice(worlds)
                    rooms = [r for r in world.regions if r.kind == "room"]
                    pairs = "{A}" in wording or "{B}" in wording
                    size = 2 if pairs and pattern.kind != "count" else 1 if pattern.kind == "count" else \
                        rng.randint(*sizes)
                    chosen = rng.sample(rooms, size)
                    names = [f"the {r.name}" if r.name.islower() else r.name for r in chosen]
                    lowest = 2 if name == "lower_restricted_avoidance" or "{N}" in wording or "{D}" in wording else 1
                    n = rng.randint(lowest, patterns.MAX_COUNT) if pattern.kind == "count" else None
                    text = wording.format(L=_list(names), A=names[0], B=names[-1],
                                          N=NUMBER_WORDS.get(n, ""), T=TIMES_WORDS.get(n, ""), D=n)
                    places = [Atom(r.id) for r in chosen]
                    formula = patterns.build(name, places, n)
                    rows.append({"text": text, "world": world.name, "pattern": name,
                                 "places": [r.id for r in chosen], "count": n, "ltl": to_spot(formula),
                                 "split": split})
    return rows


def main() -> int:
    target = ROOT / "data" / "patterns.jsonl"
    text = "".join(json.dumps(row, ensure_ascii=False) + "\n" for row in examples())
    if "--check" in sys.argv:
        return 0 if target.read_text(encoding="utf-8") == text else 1
    target.write_text(text, encoding="utf-8")
    print(f"wrote {text.count(chr(10))} commands to {target.relative_to(ROOT)}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
