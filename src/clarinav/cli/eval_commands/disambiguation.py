"""`clarinav eval disambiguation`: the paper's figure of ambiguity likelihood before and after disambiguation."""

from __future__ import annotations

import argparse
from pathlib import Path

from clarinav.cli.common import add_json_flag, print_json


def register(subparsers: argparse._SubParsersAction) -> None:
    parser = subparsers.add_parser(
        "disambiguation", help="ambiguity likelihood before and after the dialog's rewrites",
        description="For every (ambiguous sentence, answer) pair of data/instructions.jsonl, let a dialog session "
                    "ask and rewrite from the answer, and score the sentence before and the rewrite after with "
                    "a detector trained on the other folds (grouped by paraphrase group). Prints the table and "
                    "writes Markdown, JSON and a bar chart.")
    parser.add_argument("--out", default="out/eval/disambiguation", metavar="DIR",
                        help="output directory (default: out/eval/disambiguation)")
    parser.add_argument("--embedder", choices=("minilm", "tfidf"), default="minilm",
                        help="embedder of the detector (default: minilm)")
    parser.add_argument("--folds", type=int, default=5, help="cross-validation folds (default: 5)")
    parser.add_argument("--seed", type=int, default=0, help="seed of folds, models and samples (default: 0)")
    parser.add_argument("--limit", type=int, default=None, metavar="N",
                        help="score at most N pairs per fold (seeded sample; default: all)")
    add_json_flag(parser)
    parser.set_defaults(handler=run)


def run(args: argparse.Namespace) -> int:
    import json

    from clarinav.dialog import disambiguation
    from clarinav.errors import InputError

    if args.folds < 2:
        raise InputError(f"--folds must be at least 2, got {args.folds}")
    if args.limit is not None and args.limit < 1:
        raise InputError(f"--limit must be at least 1, got {args.limit}")
    pairs = disambiguation.run(args.embedder, args.folds, args.seed, args.limit)
    summary = disambiguation.summarise(pairs, {"embedder": args.embedder, "folds": args.folds, "seed": args.seed,
                                               "limit": args.limit})
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    table = disambiguation.markdown(summary)
    (out / "table.md").write_text(table + "\n", encoding="utf-8")
    (out / "results.json").write_text(json.dumps(summary, indent=2), encoding="utf-8")
    disambiguation.bar_chart(pairs, summary, out / "likelihood.png", seed=args.seed)
    if args.json:
        print_json(summary)
    else:
        print(table)
        print(f"wrote {out / 'table.md'}, {out / 'results.json'} and {out / 'likelihood.png'}")
    return 0
