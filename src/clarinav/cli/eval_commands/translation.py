"""`clarinav eval translation`: semantic accuracy and latency of the translators on CleanUp and Drone."""

from __future__ import annotations

import argparse
from pathlib import Path

PROTOCOLS = ("cv", "grouped", "across")
PUBLIC_SET_NAMES = ("cleanup", "drone")
TITLES = {"cleanup": "CleanUp", "drone": "Drone"}


def register(subparsers: argparse._SubParsersAction) -> None:
    parser = subparsers.add_parser("translation", help="NL-to-LTL accuracy on the public CleanUp and Drone sets",
                                   description="Standard shuffled 5-fold CV (cv), grouped 5-fold CV, a lifted "
                                               "wording never in both train and test (grouped), and "
                                               "train-on-one, test-on-the-other (across), seeded and scored "
                                               "by LTL equivalence against the gold labels as given, without "
                                               "the known label noise, and against the labels with that "
                                               "noise corrected.")
    parser.add_argument("--sets", nargs="+", choices=PUBLIC_SET_NAMES, default=list(PUBLIC_SET_NAMES),
                        help="data sets to test on (default: both; 'across' trains on the other one)")
    parser.add_argument("--protocols", nargs="*", choices=PROTOCOLS, default=list(PROTOCOLS),
                        help="evaluations of the embedded translator to run (default: all; none with --llm "
                             "scores the LLM only)")
    parser.add_argument("--limit", type=int, default=None, metavar="N",
                        help="use a seeded sample of N sentences per set (default: all)")
    parser.add_argument("--out", default="out/eval/translation", help="folder for the Markdown table and chart")
    parser.add_argument("--llm", metavar="SPEC", default=None,
                        help="also score this LLM translator alone (an answer it cannot make valid counts "
                             "as wrong; the shipped translator would fall back to the embedded one)")
    parser.add_argument("--llm-limit", type=int, default=200, help="sentences per set for the LLM (default 200)")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--json", action="store_true", help="print the rows as JSON instead of a table")
    parser.set_defaults(handler=run)


def run(args: argparse.Namespace) -> int:
    import random
    import sys

    from clarinav.errors import InfeasibleError, InputError, Location
    from clarinav.datasets import datasets_root
    from clarinav.language.translate.corpus import public_available, public_examples
    from clarinav.language.translate.evaluation import across, cross_validate

    if args.limit is not None and args.limit < 10:
        raise InputError("--limit must be at least 10 (five folds need two sentences each)",
                         Location(field="--limit"))
    if not args.protocols and not args.llm:
        raise InputError("nothing to evaluate: give --protocols or --llm", Location(field="--protocols"))
    needed = set(args.sets) | ({"cleanup", "drone"} if "across" in args.protocols else set())
    missing = [name for name in sorted(needed) if not public_available(name)]
    if missing:
        raise InfeasibleError(f"the public data sets {', '.join(missing)} are not in {datasets_root()} "
                              "(run 'clarinav data fetch' or set CLARINAV_DATASETS)")
    sets = {}
    for name in sorted(needed):
        examples = public_examples(name)
        if args.limit is not None and args.limit < len(examples):
            examples = random.Random(args.seed).sample(examples, args.limit)
        sets[name] = examples
    rows = []
    for protocol in args.protocols:
        for name in args.sets:
            print(f"{protocol}: {TITLES[name]} ...", file=sys.stderr, flush=True)
            if protocol == "across":
                other = next(n for n in PUBLIC_SET_NAMES if n != name)
                rows.append(across(sets[other], sets[name], f"train {TITLES[other]}, test {TITLES[name]}",
                                   seed=args.seed))
            else:
                rows.append(cross_validate(sets[name], TITLES[name], protocol == "grouped", seed=args.seed))
    if args.llm:
        rows.extend(_llm_rows(args, sets))
    write_report(rows, Path(args.out), as_json=args.json)
    return 0


def _llm_rows(args: argparse.Namespace, sets: dict) -> list:
    import dataclasses
    import random
    import sys

    from clarinav.errors import InputError, Location
    from clarinav.language.translate.choice import translator_for
    from clarinav.language.translate.evaluation import score
    from clarinav.language.translate.llm import LLMTranslator

    chosen = translator_for(args.llm)
    if chosen is None:
        raise InputError("--llm names no model", Location(field="--llm"))
    translator = LLMTranslator(chosen.model, fallback=_NoFallback())
    rows = []
    for name in args.sets:
        sample = random.Random(args.seed).sample(sets[name], min(args.llm_limit, len(sets[name])))
        print(f"llm: {TITLES[name]}, {len(sample)} sentences ...", file=sys.stderr, flush=True)
        rows.append(dataclasses.replace(score(translator, sample, TITLES[name]),
                                        protocol=f"{len(sample)} sentences, no training, no fallback"))
    return rows


class _NoFallback:
    """Stands in for the embedded fallback so that the LLM is scored on its own answers."""

    name = "none"

    def translate(self, text: str, world: object) -> object:
        from clarinav.language.translate.types import TranslationError

        raise TranslationError("the LLM gave no valid answer")


def write_report(rows, out: Path, as_json: bool = False) -> None:
    import json
    import sys

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    header = ("| protocol | data | translator | accuracy | correct / total | accuracy without known noise "
              "| accuracy vs corrected labels | median ms |\n|---|---|---|---:|---:|---:|---:|---:|\n")
    lines = [f"| {r.protocol} | {r.setting} | {r.translator} | {100 * r.accuracy:.1f} % | {r.correct} / {r.total} | "
             f"{100 * r.clean_accuracy:.1f} % ({r.clean_total}) | {100 * r.fixed_accuracy:.1f} % | "
             f"{r.median_ms:.2f} |" for r in rows]
    table = header + "\n".join(lines) + "\n"
    if as_json:
        print(json.dumps([{"protocol": r.protocol, "data": r.setting, "translator": r.translator,
                           "accuracy": r.accuracy, "correct": r.correct, "total": r.total,
                           "accuracy_without_known_noise": r.clean_accuracy,
                           "accuracy_vs_corrected_labels": r.fixed_accuracy, "median_ms": r.median_ms}
                          for r in rows], indent=2))
    else:
        print(table)
    out.mkdir(parents=True, exist_ok=True)
    note = ("Cross-validation models are trained on the training folds' labels as given; cross-dataset models "
            "on the other set's labels with the documented Drone noise corrected (F(a & !b) -> F a & G !b), "
            "as the shipped model is. \"Without known noise\" leaves the documented noisy Drone sentences out "
            "of the score; \"vs corrected labels\" scores every sentence against its label with that noise "
            "corrected. The score against the labels as given never changes a label.\n\n")
    (out / "translation.md").write_text("# Translation accuracy (LTL equivalence with the gold labels)\n\n" + note
                                        + table, encoding="utf-8")
    figure, axes = plt.subplots(figsize=(9, 0.5 * len(rows) + 1.5))
    labels = [f"{r.setting}, {r.protocol.split(' (')[0]}\n({r.translator})" for r in rows]
    axes.barh(labels, [100 * r.accuracy for r in rows], color="#4c72b0")
    for y, r in enumerate(rows):
        axes.text(100 * r.accuracy + 0.5, y, f"{100 * r.accuracy:.1f} %", va="center", fontsize=8)
    axes.set_xlim(0, 105)
    axes.invert_yaxis()
    axes.set_xlabel("semantic accuracy (%)")
    axes.tick_params(axis="y", labelsize=8)
    figure.tight_layout()
    figure.savefig(out / "translation.png", dpi=120)
    plt.close(figure)
    print(f"wrote {out / 'translation.md'} and {out / 'translation.png'}", file=sys.stderr if as_json else sys.stdout)
