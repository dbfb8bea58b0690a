"""The paper's Fig. "ambiguity likelihood before and after disambiguation", with our own session's rewrites.

For every (ambiguous sentence, user answer) pair of data/instructions.jsonl, a `DialogSession` asks its
clarifying questions and receives the recorded answer (the same answer for every question, at most
`max_questions` times); the sentence as the session rewrote it is scored by the detector again. The
dataset's own rewrite is scored too, for comparison. Folds are grouped by paraphrase group, and the
detector scoring a fold was trained on the other folds only, so it never saw a sentence or its paraphrases.
"""

from __future__ import annotations

import random
import sys
import tempfile
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

if TYPE_CHECKING:
    from clarinav.dialog.session import DialogSession


@dataclass(frozen=True)
class Pair:
    """One sentence, one answer, and what the detector said before and after."""

    group: str
    world: str
    text: str
    answer: str
    before: float
    after: float
    rewrite: str
    settled: bool
    dataset_rewrite: str
    dataset_after: float


def _reply_until_settled(session: DialogSession, text: str, answer: str) -> bool:
    """Feed the answer to every clarifying question; True when the session got past clarification."""
    from clarinav.dialog.events import Infeasible, Question

    events = session.start(text)
    while events and isinstance(events[-1], Question) and events[-1].kind == "clarify" and events[-1].options:
        events = session.reply(answer)
    return not any(isinstance(e, Infeasible) for e in events)


def run(embedder: str = "minilm", folds: int = 5, seed: int = 0, limit: int | None = None,
        progress: bool = True) -> list[Pair]:
    """Score every pair under grouped cross-validation; `limit` caps the pairs per fold (seeded sample)."""
    from tqdm import tqdm

    from clarinav.datasets import load_instructions
    from clarinav.dialog.session import DialogSession
    from clarinav.language.ambiguity.data import examples_from_records, public_clear_texts, world_named
    from clarinav.language.ambiguity.detector import AmbiguityDetector
    from clarinav.language.ambiguity.evaluation import grouped_folds
    from clarinav.language.embedders import get_embedder
    from clarinav.memory import open_store

    records = list(load_instructions())
    examples = examples_from_records(records)
    extra = public_clear_texts()
    pairs: list[Pair] = []
    splits = grouped_folds(examples, folds, seed)
    rng = random.Random(seed)
    with tempfile.TemporaryDirectory() as folder, open_store(Path(folder) / "memory.sqlite3") as store, \
            tqdm(total=len(splits), desc="disambiguation folds", file=sys.stderr, disable=not progress) as bar:
        for train, test in splits:
            detector = AmbiguityDetector(get_embedder(embedder) if embedder == "tfidf" else embedder,
                                         random_state=seed)
            detector.fit([examples[i].text for i in train], [world_named(examples[i].world) for i in train],
                         [examples[i].label for i in train], [examples[i].group for i in train], extra)
            todo = [(records[i], answer) for i in test if records[i].label == "ambiguous"
                    for answer in records[i].answers]
            if limit is not None and len(todo) > limit:
                todo = rng.sample(todo, limit)
            for record, answer in todo:
                world = world_named(record.world)
                session = DialogSession(world, "evaluation", store=store, detector=detector, confirm=True)
                settled = _reply_until_settled(session, record.text, answer.answer)
                before, after, dataset_after = (a.ambiguity for a in detector.analyze_many(
                    [record.text, session.text, answer.rewrite], [world] * 3))
                pairs.append(Pair(record.group, record.world, record.text, answer.answer, before, after,
                                  session.text, settled, answer.rewrite, dataset_after))
            bar.update()
    return pairs


def _relative_reduction(before: np.ndarray, after: np.ndarray) -> float:
    return float(np.mean((before - after) / np.maximum(before, 1e-9)))


def summarise(pairs: list[Pair], settings: dict[str, Any]) -> dict[str, Any]:
    before = np.array([p.before for p in pairs])
    after = np.array([p.after for p in pairs])
    dataset_after = np.array([p.dataset_after for p in pairs])
    worlds = sorted({p.world for p in pairs})
    by_world = {}
    for world in worlds:
        rows = [p for p in pairs if p.world == world]
        by_world[world] = {"pairs": len(rows), "before": float(np.mean([p.before for p in rows])),
                           "after": float(np.mean([p.after for p in rows])),
                           "dataset_after": float(np.mean([p.dataset_after for p in rows]))}
    return {
        "settings": settings, "pairs": len(pairs), "groups": len({p.group for p in pairs}),
        "mean_before": float(before.mean()), "mean_after": float(after.mean()),
        "mean_relative_reduction": _relative_reduction(before, after),
        "reduction_of_means": float(1 - after.mean() / before.mean()),
        "rewrites_clear": float(np.mean(after < 0.5)), "sessions_settled": float(np.mean([p.settled for p in pairs])),
        "dataset_rewrites": {"mean_after": float(dataset_after.mean()),
                             "mean_relative_reduction": _relative_reduction(before, dataset_after),
                             "rewrites_clear": float(np.mean(dataset_after < 0.5))},
        "by_world": by_world,
        "still_ambiguous_examples": [asdict(p) for p in pairs if p.after >= 0.5][:20],
    }


def markdown(summary: dict[str, Any]) -> str:
    s, d = summary, summary["dataset_rewrites"]
    lines = [
        "# Ambiguity likelihood before and after disambiguation",
        "",
        (f"{s['pairs']} (ambiguous sentence, answer) pairs from {s['groups']} paraphrase groups; grouped "
        f"{s['settings']['folds']}-fold cross-validation (the detector scoring a sentence never saw it or its "
        f"paraphrases); embedder {s['settings']['embedder']}, seed {s['settings']['seed']}. 'Session' rewrites "
        "are produced by `DialogSession` from the recorded answer; 'dataset' rewrites are the records' own."),
        "",
        ("| | mean likelihood before | mean after | mean relative reduction | reduction of the means | "
        "rewrites classified clear | sessions settled |"),
        "|---|---:|---:|---:|---:|---:|---:|",
        (f"| session rewrites | {s['mean_before']:.3f} | {s['mean_after']:.3f} | "
        f"{100 * s['mean_relative_reduction']:.1f} % | {100 * s['reduction_of_means']:.1f} % | "
        f"{100 * s['rewrites_clear']:.1f} % | {100 * s['sessions_settled']:.1f} % |"),
        (f"| dataset rewrites | {s['mean_before']:.3f} | {d['mean_after']:.3f} | "
        f"{100 * d['mean_relative_reduction']:.1f} % | — | {100 * d['rewrites_clear']:.1f} % | — |"),
        "| paper (GPT-4 rewrites) | | | 36.8 % | | | |",
        "",
        "| world | pairs | before | after (session) | after (dataset) |",
        "|---|---:|---:|---:|---:|",
    ]
    for world, row in s["by_world"].items():
        lines.append(f"| {world} | {row['pairs']} | {row['before']:.3f} | {row['after']:.3f} | "
                     f"{row['dataset_after']:.3f} |")
    return "\n".join(lines)


def bar_chart(pairs: list[Pair], summary: dict[str, Any], path: Path, sample: int = 20, seed: int = 0) -> None:
    """Like the paper's figure: before/after bars for a sample of sentences (one per group), and per world."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    one_per_group = list({p.group: p for p in pairs}.values())
    shown = random.Random(seed).sample(one_per_group, min(sample, len(one_per_group)))
    figure, (left, right) = plt.subplots(1, 2, figsize=(14, 4.8), gridspec_kw={"width_ratios": [3, 1.2]})
    x = np.arange(len(shown))
    left.bar(x - 0.2, [p.before for p in shown], 0.4, label="before", color="#d62728")
    left.bar(x + 0.2, [p.after for p in shown], 0.4, label="after (session rewrite)", color="#2ca02c")
    left.set_xticks(x, [str(i + 1) for i in x])
    left.set_xlabel("sentence (random sample, one per paraphrase group)")
    left.set_ylabel("ambiguity likelihood")
    left.set_ylim(0, 1)
    left.axhline(0.5, color="grey", linewidth=0.8, linestyle="--")
    left.legend(loc="upper right")
    left.set_title(f"Before and after disambiguation (mean relative reduction "
                   f"{100 * summary['mean_relative_reduction']:.1f} %)")
    worlds = list(summary["by_world"])
    w = np.arange(len(worlds))
    right.bar(w - 0.2, [summary["by_world"][k]["before"] for k in worlds], 0.4, color="#d62728")
    right.bar(w + 0.2, [summary["by_world"][k]["after"] for k in worlds], 0.4, color="#2ca02c")
    right.set_xticks(w, worlds, rotation=30)
    right.set_ylim(0, 1)
    right.set_title("mean per world")
    figure.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    figure.savefig(path, dpi=120)
    plt.close(figure)
