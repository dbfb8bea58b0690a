"""Leave-one-writer-out accuracy of the one-pattern-or-several decision (translate/combination_decision.py).

For each writer of data/pattern_wordings.jsonl and data/combination_wordings.jsonl, the classifier is trained
on every other writer's single-pattern and combination wordings and scores that writer's own: how many of
its combinations it calls combinations, and how many of its single patterns it wrongly calls combinations,
at each threshold. No sentence is scored by a classifier that learned it (the team's "test" split is never
learned at all).

    .venv/bin/python benchmarks/combination_decision.py [--C 1.0] [--details out.jsonl]
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "src"))

from clarinav.language.translate.combination_decision import (  # noqa: E402
    COMBINATION,
    SINGLE,
    SINGLES_PER_WORDING,
    CombinationClassifier,
)
from clarinav.language.translate.combination_wordings import lifted, load_combination_wordings  # noqa: E402
from clarinav.language.translate.wordings import load_wordings, rendered_examples  # noqa: E402

THRESHOLDS = (0.3, 0.5, 0.7, 0.8, 0.9, 0.95)


def sentences() -> list[tuple[str, str, int, bool]]:
    """(writer, lifted, label, learnable) of every wording: singles rendered as the classifier learns them."""
    rows = [(r.writer, r.lifted, SINGLE, True)
            for r in rendered_examples([w for w in load_wordings() if w.split != "test"], SINGLES_PER_WORDING, 0)]
    rows += [(r.writer, r.lifted, SINGLE, False)
             for r in rendered_examples([w for w in load_wordings() if w.split == "test"], SINGLES_PER_WORDING, 0)]
    rows += [(w.writer, lifted(w), COMBINATION, True) for w in load_combination_wordings()]
    return rows


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--C", type=float, default=1.0)
    parser.add_argument("--details", type=Path)
    args = parser.parse_args()
    rows = sentences()
    writers = sorted({r[0] for r in rows})
    scored: list[tuple[str, str, int, float]] = []
    for writer in writers:
        train = [r for r in rows if r[0] != writer and r[3]]
        model = CombinationClassifier(C=args.C).fit([r[1] for r in train], [r[2] for r in train])
        test = [r for r in rows if r[0] == writer]
        column = list(model.classes_).index(COMBINATION)
        for row, p in zip(test, model.predict_proba([r[1] for r in test])[:, column]):
            scored.append((writer, row[1], row[2], float(p)))
        print(f"  {writer}: {len(test)} sentences", file=sys.stderr)
    if args.details:
        with args.details.open("w") as out:
            for writer, text, gold, p in scored:
                out.write(json.dumps({"writer": writer, "lifted": text, "label": gold, "p": round(p, 4)}) + "\n")
    print(f"{'threshold':>9} {'combinations called so':>24} {'singles called combinations':>28}")
    for threshold in THRESHOLDS:
        combos = [s for s in scored if s[2] == COMBINATION]
        singles = [s for s in scored if s[2] == SINGLE]
        hit = sum(s[3] >= threshold for s in combos)
        false = sum(s[3] >= threshold for s in singles)
        print(f"{threshold:9.2f} {hit:>14d} / {len(combos)} {hit / len(combos):6.1%} "
              f"{false:>16d} / {len(singles)} {false / len(singles):6.2%}")
    print("\nper writer at 0.5 / 0.8 (combinations called so; singles called combinations)")
    for writer in writers:
        mine = [s for s in scored if s[0] == writer]
        parts = []
        for label, name in ((COMBINATION, "combinations"), (SINGLE, "singles")):
            chosen = [s for s in mine if s[2] == label]
            if chosen:
                parts.append(f"{name} {len(chosen)}: " + " / ".join(
                    f"{sum(s[3] >= t for s in chosen) / len(chosen):.1%}" for t in (0.5, 0.8)))
        print(f"  {writer:6} " + "; ".join(parts))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
