"""`clarinav eval ambiguity`: reproduce the paper's Table I (ambiguity detection) on clarinav's data."""

from __future__ import annotations

import argparse
from pathlib import Path

from clarinav.cli.common import add_json_flag, print_json


def register(subparsers: argparse._SubParsersAction) -> None:
    from clarinav.llm import add_llm_option

    parser = subparsers.add_parser(
        "ambiguity", help="Table I: ambiguity classifiers, hold-out and grouped cross-validation",
        description="Train and score the ambiguity classifiers (embedding + random forest or SVM, TF-IDF + "
                    "random forest, the map-aware detector, map rules alone, and zero-/few-shot LLM "
                    "classification when an LLM is configured) under the paper's protocol (20 ambiguous + 20 "
                    "other instructions held out) and grouped k-fold cross-validation. Prints the table and "
                    "writes it as Markdown, JSON and a bar chart.")
    parser.add_argument("--out", default="out/eval/ambiguity", metavar="DIR",
                        help="output directory (default: out/eval/ambiguity)")
    parser.add_argument("--embedder", choices=("minilm", "tfidf", "openai"), default="minilm",
                        help="embedder of the detector and the embedding classifiers (default: minilm)")
    parser.add_argument("--folds", type=int, default=5, help="cross-validation folds (default: 5)")
    parser.add_argument("--seed", type=int, default=0, help="seed of splits and models (default: 0)")
    parser.add_argument("--holdout-per-class", type=int, default=20, metavar="N",
                        help="held-out instructions per class in the paper's protocol (default: 20)")
    add_llm_option(parser)
    add_json_flag(parser)
    parser.set_defaults(handler=_evaluate)


def _evaluate(args: argparse.Namespace) -> int:
    import json

    from clarinav.errors import InputError
    from clarinav.language.ambiguity.data import load_examples, public_clear_texts
    from clarinav.language.ambiguity.evaluation import Evaluation
    from clarinav.language.ambiguity.report import bar_chart, markdown_report, markdown_table
    from clarinav.llm import chat_model_from_args

    if args.folds < 2:
        raise InputError(f"--folds must be at least 2, got {args.folds}")
    if args.holdout_per_class < 1:
        raise InputError(f"--holdout-per-class must be at least 1, got {args.holdout_per_class}")
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    evaluation = Evaluation(load_examples(), public_clear_texts(), embedder=args.embedder, folds=args.folds,
                            per_class=args.holdout_per_class, seed=args.seed, chat_model=chat_model_from_args(args))
    try:
        summary = evaluation.run().summary()
    except ValueError as error:
        raise InputError(str(error)) from error
    (out / "table.md").write_text(markdown_report(summary), encoding="utf-8")
    (out / "results.json").write_text(json.dumps(summary, indent=2), encoding="utf-8")
    bar_chart(summary, out / "accuracy.png")
    if args.json:
        print_json(summary)
    else:
        print(markdown_table(summary))
        print(f"wrote {out / 'table.md'}, {out / 'results.json'} and {out / 'accuracy.png'}")
    return 0
