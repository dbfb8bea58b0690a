"""Accuracy of the embedded translator on commands that combine mission patterns, per writer and per number of
parts.

data/combination_wordings.jsonl holds combination wordings with slots by writers who wrote blind (data/README.md).
Each wording is filled with real place names on maps with short and long proper names (data/patterns/, two
example worlds, two maps of data/referring/worlds/), and the whole embedded translator (grounding, the
combination reader, the single-pattern readers, the final check) translates it, with the decision of one pattern
or several (combination_decision.py) trained without the scored writer's wordings. A translation is right when it
is equivalent to the parts' formula under Spot (infinite traces); a refusal is counted apart, as it is not a
wrong plan. The shipped translator learns nothing from these wordings, so every writer is unseen (with
`--hold-out`, the mission model also learns the other writers' lines as its class "other", each writer read by
a model trained without its own: leave-one-writer-out for that variant). `--lifted` runs the combination reader alone on the lifted wordings (no grounding:
seconds once the models are trained), and on the single-pattern wordings, which it must leave alone.

    .venv/bin/python benchmarks/combinations.py [--per-wording 2] [--writers w9,w10] [--details out.jsonl]
        [--lifted] [--hold-out] [--wordings file.jsonl]
"""

from __future__ import annotations

import argparse
import json
import random
import re
import sys
from collections import Counter
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "src"))

from clarinav.errors import ClarinavError  # noqa: E402
from clarinav.language.translate.combination_wordings import (  # noqa: E402
    CombinationWording,
    formula,
    lifted,
    load_combination_wordings,
)
from clarinav.language.translate.combination_decision import train_classifier  # noqa: E402
from clarinav.language.translate.embedded import EmbeddedTranslator  # noqa: E402
from clarinav.ltl import Atom, to_spot  # noqa: E402
from clarinav.world import World, load_world  # noqa: E402

MAPS = ("data/patterns/harbor_town.yaml", "data/patterns/campus.yaml", "data/patterns/downtown.yaml",
        "worlds/office.yaml", "worlds/hospital.yaml", "data/referring/worlds/harbour_town.yaml",
        "data/referring/worlds/river_city.yaml")
MAX_COMPARED = 600  # characters of the longer formula compared by automata


def name_of(region) -> str:  # type: ignore[no-untyped-def]
    return f"the {region.name}" if region.name.islower() else region.name


def fill(wording: CombinationWording, world: World, rng: random.Random) -> tuple[str, str]:
    """The command with each slot a different room of `world`, and its gold formula (Spot syntax)."""
    rooms = rng.sample([r for r in world.regions if r.kind == "room"], len(wording.slots))
    chosen = dict(zip(wording.slots, rooms))
    text = re.sub(r"\{([A-E])\}", lambda m: name_of(chosen[m.group(1)]), wording.wording)
    gold = formula(wording, {slot: Atom(region.id) for slot, region in chosen.items()})
    return text, to_spot(gold)


def commands(wordings: list[CombinationWording], per_wording: int, seed: int = 0):
    """(wording, text, world, gold) for `per_wording` renderings of each wording on maps drawn with a seed."""
    rng = random.Random(seed)
    worlds = [load_world(ROOT / path) for path in MAPS]
    for wording in wordings:
        for _ in range(per_wording):
            world = rng.choice(worlds)
            text, gold = fill(wording, world, rng)
            yield wording, text, world, gold


def main() -> int:
    import spot

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--per-wording", type=int, default=2)
    parser.add_argument("--writers", default="")
    parser.add_argument("--details", type=Path)
    parser.add_argument("--wordings", type=Path)
    parser.add_argument("--lifted", action="store_true",
                        help="only the combination reader, on the lifted wordings (no grounding, seconds), and on "
                             "the single-pattern wordings of data/pattern_wordings.jsonl, which it must leave alone")
    parser.add_argument("--hold-out", action="store_true",
                        help="the mission model also learns the other writers' combinations as 'other'")
    args = parser.parse_args()
    wordings = load_combination_wordings(args.wordings)
    if args.lifted:
        return lifted_table(wordings, args.writers.split(",") if args.writers else None, args.details,
                            args.hold_out)
    writers = [w for w in args.writers.split(",") if w] or sorted({w.writer for w in wordings},
                                                                 key=lambda w: int(w[1:]) if w[1:].isdigit() else 0)
    same: dict[tuple[str, str], bool] = {}

    def right(ltl: str, gold: str) -> bool:
        if (ltl, gold) not in same:
            a, b = spot.formula(ltl), spot.formula(gold)
            equal = a == b
            if not equal and max(len(ltl), len(gold)) <= MAX_COMPARED:
                try:
                    equal = spot.are_equivalent(a, b)
                except RuntimeError:
                    equal = False
            same[ltl, gold] = equal
        return same[ltl, gold]

    rows: list[tuple[str, int, str, str]] = []  # writer, parts, outcome, who answered
    details = args.details.open("w") if args.details else None
    shipped = None if args.hold_out else EmbeddedTranslator().load()
    for writer in writers:
        mission = model_without(writer, wordings) if args.hold_out else shipped.mission
        translator = EmbeddedTranslator(mission=mission, decider=train_classifier(exclude_writers=[writer])).load()
        scored = [w for w in wordings if w.writer == writer]
        for wording, text, world, gold in commands(scored, args.per_wording):
            try:
                answer = translator.translate(text, world)
                outcome, source, ltl = ("right" if right(answer.ltl, gold) else "wrong"), answer.translator, answer.ltl
            except ClarinavError as error:
                outcome, source, ltl = "refused", str(error), None
            rows.append((writer, wording.size, outcome, source.split(":")[1] if outcome != "refused" else "-"))
            if details is not None:
                details.write(json.dumps({"writer": writer, "parts": wording.size, "text": text, "world": world.name,
                                          "gold": gold, "outcome": outcome, "answer": ltl, "source": source}) + "\n")
        print(f"  {writer}: {sum(r[0] == writer for r in rows)} commands", file=sys.stderr)
    table(rows, writers)
    return 0


def model_without(writer: str, wordings: list[CombinationWording]):  # type: ignore[no-untyped-def]
    """The mission model trained as shipped, with the combinations of every writer but `writer` as 'other'."""
    from clarinav.language.translate.mission_training import combination_sentences, train_mission_model, uses_embeddings
    from clarinav.language.translate.wordings import load_wordings

    others = [lifted(w) for w in wordings if w.writer != writer]
    single = [w for w in load_wordings() if w.split != "test"]
    return train_mission_model(single, embeddings=uses_embeddings(), combinations=combination_sentences() + others)


def lifted_table(wordings: list[CombinationWording], writers: list[str] | None, details: Path | None,
                 hold_out: bool) -> int:
    """The combination reader alone on lifted sentences: combinations (right / wrong / not read as one) and
    single-pattern wordings (how many it reads as a combination, and how many of those wrongly)."""
    import spot

    from clarinav.language.translate.combinations import read_combination
    from clarinav.language.translate.mission_training import default_mission_model
    from clarinav.language.translate.wordings import load_wordings, rendered_examples

    out = details.open("w") if details else None
    counts: dict[str, Counter] = {}
    models: dict[str, object] = {}
    for wording in wordings:
        if writers and wording.writer not in writers:
            continue
        if wording.writer not in models:
            models[wording.writer] = (model_without(wording.writer, wordings) if hold_out
                                      else default_mission_model(progress=False))
        model = models[wording.writer]
        text = lifted(wording)
        order = {slot: n for n, slot in enumerate(wording.slots)}
        gold = to_spot(formula(wording, {s: Atom(f"p{n}") for s, n in order.items()}))
        read = read_combination(text, model)
        outcome = "none" if read is None else "right" if spot.are_equivalent(
            spot.formula(to_spot(read[0])), spot.formula(gold)) else "wrong"
        counts.setdefault(wording.writer, Counter())[outcome] += 1
        if out is not None:
            out.write(json.dumps({"writer": wording.writer, "lifted": text, "gold": gold, "outcome": outcome,
                                  "answer": to_spot(read[0]) if read else None,
                                  "parts": [[r.part.lifted, r.part.then, r.source, to_spot(r.formula)] for r in read[1]]
                                  if read else None}) + "\n")
    model = default_mission_model(progress=False)
    singles = Counter()
    for rendered in rendered_examples(load_wordings(), 1, 0):
        read = read_combination(rendered.lifted, model)
        if read is None:
            singles["single"] += 1
            continue
        from clarinav.ltl import patterns

        gold = patterns.build(rendered.pattern, [Atom("p" + p[2:]) for p in rendered.order], rendered.count)
        same = spot.are_equivalent(spot.formula(to_spot(read[0])), spot.formula(to_spot(gold)))
        singles["combined, same formula" if same else "combined, other formula"] += 1
        if out is not None and not same:
            out.write(json.dumps({"writer": rendered.writer, "lifted": rendered.lifted, "gold": to_spot(gold),
                                  "outcome": "single misread", "answer": to_spot(read[0]),
                                  "parts": [[r.part.lifted, r.part.then, r.source] for r in read[1]]}) + "\n")
    print(f"{'':8} {'n':>5} {'right':>7} {'wrong':>7} {'not read':>9}")
    for writer, c in [*sorted(counts.items()), ("all", sum(counts.values(), Counter()))]:
        n = sum(c.values())
        print(f"{writer:8} {n:5d} {c['right'] / n:7.1%} {c['wrong'] / n:7.1%} {c['none'] / n:9.1%}")
    print(f"single-pattern wordings: {dict(singles)}")
    return 0


def table(rows: list[tuple[str, int, str, str]], writers: list[str]) -> None:
    print(f"\n{'':14} {'n':>5} {'right':>7} {'wrong':>7} {'refused':>8}")
    groups = [*((w, [r for r in rows if r[0] == w]) for w in writers),
              *((f"{k} parts", [r for r in rows if r[1] == k]) for k in sorted({r[1] for r in rows})),
              ("all", rows)]
    for key, chosen in groups:
        counts = Counter(r[2] for r in chosen)
        n = len(chosen) or 1
        print(f"{key:14} {len(chosen):5d} {counts['right'] / n:7.1%} {counts['wrong'] / n:7.1%} "
              f"{counts['refused'] / n:8.1%}")
    print("\nwho answered (right / wrong)")
    for source, count in Counter(r[3] for r in rows if r[2] != "refused").most_common():
        good = sum(1 for r in rows if r[3] == source and r[2] == "right")
        print(f"  {source:12} {good:5d} / {count - good:d}")


if __name__ == "__main__":
    raise SystemExit(main())
