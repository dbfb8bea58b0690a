"""Table I as Markdown and as a bar chart, from `Evaluation.summary()`."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from clarinav.language.ambiguity.evaluation import PAPER_TABLE_I

PROTOCOL_TITLES = {"cv": "grouped 5-fold CV", "holdout": "paper protocol (20 + 20 held out)"}


def _cell(value: float | None, digits: int = 3) -> str:
    return "—" if value is None else f"{value:.{digits}f}"


def markdown_table(summary: dict[str, Any]) -> str:
    """One row per method: CV accuracy ± std, precision, recall, F1, hold-out accuracy, latency."""
    cv = summary["protocols"].get("cv", {})
    holdout = summary["protocols"].get("holdout", {})
    folds = summary["settings"]["folds"]
    header = (f"| Method | Accuracy ({folds}-fold grouped CV) | Precision | Recall | F1 | "
              f"Accuracy (20 + 20 hold-out) | Latency (ms / instruction) |")
    lines = [header,
             "|---|---|---|---|---|---|---|"]
    names = list(dict.fromkeys([*cv, *holdout]))
    for name in sorted(names, key=lambda n: -(cv.get(n) or holdout.get(n, {})).get("accuracy", 0)):
        row, held = cv.get(name), holdout.get(name, {})
        cv_text = f"{row['accuracy']:.3f} ± {row['accuracy_std']:.3f}" if row and row["n"] else "—"
        lines.append(f"| {name} | {cv_text} | {_cell(row and row['precision'])} | {_cell(row and row['recall'])} | "
                     f"{_cell(row and row['f1'])} | {_cell(held.get('accuracy'))} | "
                     f"{_cell(held.get('latency_ms'), 1)} |")
    return "\n".join(lines)


def preference_table(summary: dict[str, Any]) -> str:
    rows = summary.get("preference_cv", {})
    lines = ["| needs_preference from | Accuracy | Precision | Recall | F1 |", "|---|---|---|---|---|"]
    for name, row in rows.items():
        lines.append(f"| {name} | {row['accuracy']:.3f} | {row['precision']:.3f} | {row['recall']:.3f} | "
                     f"{row['f1']:.3f} |")
    return "\n".join(lines)


def markdown_report(summary: dict[str, Any]) -> str:
    data = summary["data"]
    paper = "\n".join(f"| {name} | {accuracy:.2f} |" for name, accuracy in PAPER_TABLE_I.items())
    return (f"# Ambiguity detection (Table I on clarinav's data)\n\n"
            f"{data['instructions']} labelled instructions ({data['ambiguous']} ambiguous, {data['preference']} "
            f"preference, the rest clear) in {data['groups']} paraphrase groups; "
            f"{data['public_clear_added_to_training']} clear commands from the public datasets added to every "
            f"training set. Embedder: {summary['settings']['embedder']}, seed {summary['settings']['seed']}. "
            f"Positive class: ambiguous (preference instructions count as not ambiguous).\n\n"
            f"{markdown_table(summary)}\n\n## needs_preference (grouped CV)\n\n{preference_table(summary)}\n\n"
            f"## The paper's Table I (its own data, accuracy on 20 + 20)\n\n| Model | Accuracy |\n|---|---|\n"
            f"{paper}\n")


def bar_chart(summary: dict[str, Any], path: Path) -> None:
    """Accuracy per method under both protocols, next to the paper's reported numbers."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    cv, holdout = summary["protocols"].get("cv", {}), summary["protocols"].get("holdout", {})
    names = sorted(dict.fromkeys([*cv, *holdout]), key=lambda n: (cv.get(n) or holdout[n])["accuracy"])
    figure, (ours, paper) = plt.subplots(1, 2, figsize=(13, 0.5 * max(len(names), len(PAPER_TABLE_I)) + 1.8),
                                         gridspec_kw={"width_ratios": [3, 2]})
    positions = range(len(names))
    ours.barh([p + 0.2 for p in positions], [cv[n]["accuracy"] if n in cv and cv[n]["n"] else 0 for n in names],
              height=0.4, label=PROTOCOL_TITLES["cv"], color="#3b6ea8",
              xerr=[cv[n]["accuracy_std"] if n in cv else 0 for n in names])
    ours.barh([p - 0.2 for p in positions], [holdout.get(n, {}).get("accuracy", 0) for n in names], height=0.4,
              label=PROTOCOL_TITLES["holdout"], color="#9cc3e6")
    ours.set_yticks(list(positions), names, fontsize=8)
    ours.set_xlim(0, 1)
    ours.set_xlabel("accuracy")
    ours.set_title("clarinav data")
    ours.legend(loc="lower right", fontsize=8)
    paper_names = list(PAPER_TABLE_I)[::-1]
    paper.barh(range(len(paper_names)), [PAPER_TABLE_I[n] for n in paper_names], color="#c8a165")
    paper.set_yticks(range(len(paper_names)), paper_names, fontsize=8)
    paper.set_xlim(0, 1)
    paper.set_xlabel("accuracy")
    paper.set_title("paper, Table I (its data)")
    figure.tight_layout()
    figure.savefig(path, dpi=120)
    plt.close(figure)
