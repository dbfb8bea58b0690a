"""Leave-one-writer-out accuracy of the embedded translator on mission-pattern commands.

Each writer of data/pattern_wordings.jsonl wrote wordings for the 22 patterns in their own style. For each
writer, the mission-pattern model and the decision of one pattern or several (combination_decision.py) are
trained on the other writers only, and the whole embedded translator (grounding, recogniser, grammar, models,
final check) translates that writer's wordings, rendered with real place names on the maps of data/patterns/
and two example worlds. A translation is right when it is equivalent to the pattern's formula under Spot
(infinite traces); a refusal is counted apart, as it is not a wrong plan. This is how a command worded by
someone new is read; it is also how the model's probability threshold is chosen (the table's last part: what
each threshold trades).

    .venv/bin/python benchmarks/mission_writers.py [--per-wording 1] [--writers w1,w2,w3] [--quick]
        [--details out.jsonl] [--wordings file.jsonl] [--unseen new_writer.jsonl ...]

`--quick` scores the shipped translator only (no threshold tables); `--unseen` adds the wordings of writers the
data file does not hold yet, as test writers only (how the shipped model reads a new style); `--details`
writes one JSON object per command (text, gold, answer or refusal, which reader answered) for error analysis. The last table splits
the shipped translator's misses per pattern, and tells place-reading errors (the grounding found a different
number of places than the command names) from pattern errors.
"""

from __future__ import annotations

import argparse
import json
import random
import re
import sys
from collections import Counter
from dataclasses import replace
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "src"))

from clarinav.ltl import patterns  # noqa: E402
from clarinav.language.translate.combination_decision import train_classifier  # noqa: E402
from clarinav.language.translate.embedded import EmbeddedTranslator  # noqa: E402
from clarinav.language.translate.lifting import fill, lift_instruction  # noqa: E402
from clarinav.language.translate.mission_training import (  # noqa: E402
    combination_sentences,
    train_mission_model,
    uses_embeddings,
)
from clarinav.language.translate.types import TranslationError  # noqa: E402
from clarinav.language.translate.validation import problem  # noqa: E402
from clarinav.language.translate.wordings import load_wordings, render  # noqa: E402
from clarinav.ltl import Atom, to_spot  # noqa: E402
from clarinav.world import load_world  # noqa: E402

MAPS = ("data/patterns/harbor_town.yaml", "data/patterns/campus.yaml", "data/patterns/downtown.yaml",
        "worlds/office.yaml", "worlds/hospital.yaml")
THRESHOLDS = (0.0, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8)
OVER_CUES = (0.4, 0.6, 0.8, 0.9, 1.01)
MAX_COMPARED = 400  # characters of the longer formula


def commands(wordings, per_wording: int, seed: int = 0):
    """(text, world, gold Spot formula, pattern) for renderings of each wording with real names."""
    rng = random.Random(seed)
    worlds = [load_world(ROOT / path) for path in MAPS]
    for wording in wordings:
        for _ in range(per_wording):
            rendered = render(wording, rng)
            if rendered is None:
                continue
            world = rng.choice(worlds)
            placeholders = sorted(set(re.findall(r"\bph\d+\b", rendered.lifted)), key=lambda p: int(p[2:]))
            rooms = rng.sample([r for r in world.regions if r.kind == "room"], len(placeholders))
            names = {p: (f"the {r.name}" if r.name.islower() else r.name) for p, r in zip(placeholders, rooms)}
            ids = {p: r.id for p, r in zip(placeholders, rooms)}
            text = re.sub(r"\bph\d+\b", lambda m: names[m.group(0)], rendered.lifted)
            text = re.sub(r" ([,.;!?])", r"\1", text)
            gold = patterns.build(rendered.pattern, [Atom(ids[p]) for p in rendered.order], rendered.count)
            yield text, world, to_spot(gold), rendered.pattern, len(placeholders)


def main() -> int:
    import spot

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--per-wording", type=int, default=1)
    parser.add_argument("--writers", default="")
    parser.add_argument("--quick", action="store_true")
    parser.add_argument("--min-probabilities", default="",
                        help="comma-separated MISSION_MIN_PROBABILITY values to score the shipped translator at "
                             "besides the shipped one (e.g. 0.5)")
    parser.add_argument("--details", type=Path)
    parser.add_argument("--wordings", type=Path, help="the wordings file (default: data/pattern_wordings.jsonl)")
    parser.add_argument("--unseen", type=Path, nargs="*", default=[],
                        help="wordings files of new writers (data/README.md schema, writer = file stem), scored with the "
                             "model trained on every writer of data/pattern_wordings.jsonl")
    args = parser.parse_args()
    wordings = load_wordings(args.wordings)
    for path in args.unseen:
        wordings += [replace(w, writer=path.stem, split="unseen") for w in load_wordings(path)]
    writers = [w for w in args.writers.split(",") if w] or sorted({w.writer for w in wordings} - {"team"})
    equivalent: dict[tuple[str, str], bool] = {}

    def right(ltl: str, gold: str) -> bool:
        """Equivalence under Spot; formulas Spot builds the same way (it sorts the operands of & and |) are
        equal without building automata, and only small ones are compared by automata (a 5-place strictly
        ordered patrol against a wrong reading can take minutes)."""
        if (ltl, gold) not in equivalent:
            answer, expected = spot.formula(ltl), spot.formula(gold)
            same = answer == expected
            if not same and max(len(ltl), len(gold)) <= MAX_COMPARED:
                try:
                    same = spot.are_equivalent(answer, expected)
                except RuntimeError:  # more acceptance sets than Spot's build allows
                    same = False
            equivalent[ltl, gold] = same
        return equivalent[ltl, gold]

    print(f"mission model with MiniLM features: {uses_embeddings()}, per wording: {args.per_wording}")
    ordered: dict[float, Counter] = {over: Counter() for over in OVER_CUES}
    outcomes: list[tuple[str, str, float, str, bool, str]] = []  # writer, outcome without the model, p,
    # the model's outcome, whether the two readings agree, pattern
    shipped: list[tuple[str, str, str]] = []  # writer, pattern, outcome: right / wrong / refused / places
    alternatives = [float(p) for p in args.min_probabilities.split(",") if p]
    at_threshold: dict[float, list[tuple[str, str, str]]] = {p: [] for p in alternatives}
    details = args.details.open("w") if args.details else None
    combinations = combination_sentences()
    for writer in writers:
        train = [w for w in wordings if w.writer != writer and w.split not in ("test", "unseen")]
        model = train_mission_model(train, embeddings=uses_embeddings(), combinations=combinations)
        decider = train_classifier(exclude_writers=[writer])
        translator = EmbeddedTranslator(mission=model, decider=decider)
        without = EmbeddedTranslator(mission=model, mission_min_probability=2.0, decider=decider)
        at = {p: EmbeddedTranslator(mission=model, mission_min_probability=p, decider=decider) for p in alternatives}
        variants = {} if args.quick else {
            over: EmbeddedTranslator(mission=model, mission_over_cues=over, decider=decider) for over in OVER_CUES}
        for text, world, gold, pattern, named in commands([w for w in wordings if w.writer == writer],
                                                         args.per_wording):
            answer, why = None, ""
            try:
                answer = translator.translate(text, world)
                outcome = "right" if right(answer.ltl, gold) else "wrong"
            except TranslationError as error:
                outcome, why = "refused", str(error)
            probability, learned, agree, found, reading = 0.0, "refused", False, None, None
            try:
                lifted = lift_instruction(text, world)
                found = len(lifted.slots)
                reading = model.read(lifted.lifted)
            except TranslationError:
                pass
            places_misread = found != named
            for p, variant in at.items():
                try:
                    result = "right" if right(variant.translate(text, world).ltl, gold) else "wrong"
                except TranslationError:
                    result = "refused"
                at_threshold[p].append((writer, pattern, result))
            shipped.append((writer, pattern, f"{outcome}:places" if places_misread and outcome != "right"
                            else outcome))
            if details is not None:
                details.write(json.dumps({
                    "writer": writer, "pattern": pattern, "text": text, "world": world.name, "gold": gold,
                    "outcome": outcome, "answer": answer.ltl if answer else None,
                    "source": answer.translator if answer else why, "places": [named, found],
                    "lifted": lifted.lifted if found is not None else None,
                    "model": [reading.pattern, list(reading.places), round(reading.probability, 3)]
                    if reading else None}) + "\n")
            if args.quick:
                continue
            chain_ltl = None
            try:
                chain_ltl = without.translate(text, world).ltl
                chain = "right" if right(chain_ltl, gold) else "wrong"
            except TranslationError:
                chain = "refused"
            if reading is not None:
                probability = reading.probability
                formula, _ = fill(reading.formula, lifted.slots, world)
                if problem(formula, lifted, world) is None:
                    learned = "right" if right(to_spot(formula), gold) else "wrong"
                    agree = chain_ltl is not None and spot.formula(chain_ltl) == spot.formula(to_spot(formula))
            outcomes.append((writer, chain, probability, learned, agree, pattern))
            for over, variant in variants.items():
                try:
                    ordered[over][right(variant.translate(text, world).ltl, gold)] += 1
                except TranslationError:
                    ordered[over]["refused"] += 1
        print(f"  {writer}: {sum(o[0] == writer for o in shipped)} commands", file=sys.stderr)
    shipped_table(shipped, writers)
    for p, rows in at_threshold.items():
        print(f"\nMISSION_MIN_PROBABILITY {p} instead of the shipped {EmbeddedTranslator().mission_min_probability}")
        shipped_table(rows, writers)
    if args.quick:
        return 0

    def outcome(row: tuple[str, str, float, str, bool, str], threshold: float, policy: str) -> str:
        """fallback: the model when sure, else the rest of the translator; agree: the model when sure or when
        the rest agrees with it, else refuse; model only: the model when sure, else refuse."""
        _, chain, probability, learned, agree, _ = row
        if policy == "fallback":
            return learned if probability >= threshold and learned != "refused" else chain
        if policy == "agree":
            return learned if probability >= threshold or agree else "refused"
        return learned if probability >= threshold else "refused"

    for policy in ("fallback", "agree", "model only"):
        table(policy, outcome, outcomes, writers)
    print("\nthe shipped order at the shipped threshold, by the probability from which the model goes before the"
          " cue rules' reading")
    for over, counts in ordered.items():
        n = sum(counts.values())
        print(f"  over cues from {over:.1f}: right {counts[True] / n:6.1%} wrong {counts[False] / n:6.1%} "
              f"refused {counts['refused'] / n:6.1%}")
    by_pattern: dict[str, Counter[str]] = {}
    for row in outcomes:
        by_pattern.setdefault(row[5], Counter())[row[3] if row[2] >= 0.4 else "unsure"] += 1
    print("\nthe model alone at p >= 0.4, per pattern (all writers)")
    for pattern, counts in sorted(by_pattern.items()):
        n = sum(counts.values())
        print(f"{pattern:30} {n:4d} right {counts['right'] / n:6.1%} wrong {counts['wrong'] / n:6.1%} "
              f"unsure {counts['unsure'] / n:6.1%}")
    return 0


def shipped_table(shipped: list[tuple[str, str, str]], writers: list[str]) -> None:
    """The shipped translator per writer and per pattern; a miss is a place-reading error when the grounding
    found another number of places than the command names."""
    print("\nthe shipped translator (right / wrong / refused; of the misses, how many misread the places)")
    print(f"{'':30} {'n':>5} {'right':>7} {'wrong':>7} {'refused':>8} {'places':>7}")
    for key, rows in [*((w, [r for r in shipped if r[0] == w]) for w in (*writers, "all")),
                      *((p, [r for r in shipped if r[1] == p]) for p in sorted({r[1] for r in shipped}))]:
        rows = rows if key != "all" else shipped
        counts = Counter(r[2].split(":")[0] for r in rows)
        misread = sum(r[2].endswith(":places") for r in rows)
        n = len(rows)
        print(f"{key:30} {n:5d} {counts['right'] / n:7.1%} {counts['wrong'] / n:7.1%} {counts['refused'] / n:8.1%}"
              f" {misread / n:7.1%}")


def table(policy, outcome, outcomes, writers) -> None:
    print(f"\npolicy: {policy}")
    print(f"{'threshold':>9} {'writer':8} {'n':>5} {'right':>7} {'wrong':>7} {'refused':>8}")
    for threshold in (2.0, *THRESHOLDS):
        label = "no model" if threshold > 1 else f"{threshold:.1f}"
        for writer in (*writers, "all"):
            rows = [o for o in outcomes if writer in ("all", o[0])]
            counts = Counter(outcome(o, threshold, policy) for o in rows)
            n = len(rows)
            print(f"{label:>9} {writer:8} {n:5d} {counts['right'] / n:7.1%} {counts['wrong'] / n:7.1%} "
                  f"{counts['refused'] / n:8.1%}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
