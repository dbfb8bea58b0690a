"""`clarinav eval translation`: semantic accuracy and latency of the translators on CleanUp and Drone."""

from __future__ import annotations

import argparse
from pathlib import Path


def register(subparsers: argparse._SubParsersAction) -> None:
    parser = subparsers.add_parser("translation", help="NL-to-LTL accuracy on the public CleanUp and Drone sets",
                                   description="Standard shuffled 5-fold CV, grouped 5-fold CV (a lifted "
                                               "wording never in both train and test) and cross-dataset "
                                               "accuracy, seeded, trained on the labels as given and scored "
                                               "by LTL equivalence against the gold labels (with and without "
                                               "the known label noise).")
    parser.add_argument("--out", default="out/eval/translation", help="folder for the Markdown table and chart")
    parser.add_argument("--llm", metavar="SPEC", default=None, help="also score this LLM translator")
    parser.add_argument("--llm-limit", type=int, default=200, help="sentences per set for the LLM (default 200)")
    parser.add_argument("--seed", type=int, default=0)
    parser.set_defaults(handler=run)


def run(args: argparse.Namespace) -> int:
    import dataclasses
    import random

    from clarinav.errors import InfeasibleError
    from clarinav.language.translate.corpus import PUBLIC_SETS, datasets_dir, public_available, public_examples
    from clarinav.language.translate.evaluation import across, cross_validate, score

    missing = [name for name in PUBLIC_SETS if not public_available(name)]
    if missing:
        raise InfeasibleError(f"the public data sets are not in {datasets_dir()} (set CLARINAV_DATASETS)")
    sets = {name: public_examples(name) for name in PUBLIC_SETS}
    rows = []
    for grouped in (False, True):
        for name, examples in sets.items():
            rows.append(cross_validate(examples, name, grouped, seed=args.seed))
    rows.append(across(sets["drone"], sets["cleanup"], "train Drone, test CleanUp", seed=args.seed))
    rows.append(across(sets["cleanup"], sets["drone"], "train CleanUp, test Drone", seed=args.seed))
    if args.llm:
        from clarinav.language.translate.choice import translator_for

        translator = translator_for(args.llm)
        for name, examples in sets.items():
            sample = random.Random(args.seed).sample(examples, min(args.llm_limit, len(examples)))
            rows.append(dataclasses.replace(score(translator, sample, name),
                                            protocol=f"{len(sample)} sentences, no training"))
    write_report(rows, Path(args.out))
    return 0


def write_report(rows, out: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    header = ("| protocol | data | translator | accuracy | correct / total | accuracy without known noise "
              "| median ms |\n|---|---|---|---:|---:|---:|---:|\n")
    lines = [f"| {r.protocol} | {r.setting} | {r.translator} | {100 * r.accuracy:.1f} % | {r.correct} / {r.total} | "
             f"{100 * r.clean_accuracy:.1f} % ({r.clean_total}) | {r.median_ms:.2f} |" for r in rows]
    table = header + "\n".join(lines) + "\n"
    print(table)
    out.mkdir(parents=True, exist_ok=True)
    note = ("Models are trained on the training part's labels as given (no relabelling); \"without known "
            "noise\" leaves the documented noisy Drone sentences out of the score only. The shipped default "
            "model is trained on every set with Drone's F(a & !b) noise corrected.\n\n")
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
    print(f"wrote {out / 'translation.md'} and {out / 'translation.png'}")
