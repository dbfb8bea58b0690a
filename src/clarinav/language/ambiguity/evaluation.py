"""Table I on clarinav's data: the paper's 20 + 20 hold-out and 5-fold cross-validation grouped by paraphrase.

Every method is trained on the training part of a split only and scored on the rest, on the same splits,
so "map-aware vs. text-only" compares the detector and the paper's classifier on identical folds. Latency is the median wall time of
answering one instruction at a time with an uncached embedder, i.e. what a new instruction costs.
"""

from __future__ import annotations

import sys
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from clarinav.language.ambiguity.data import Example, world_named

PAPER_TABLE_I = {"ADA + Random Forest": 0.85, "Few-shot GPT-4": 0.79, "BERT": 0.71, "Zero-shot GPT-4": 0.69,
                 "Few-shot GPT-3": 0.61, "CLARA": 0.53, "ADA + SVM": 0.51, "Zero-shot GPT-3": 0.48}
FOREST_JOBS = 2  # the forests dominate the evaluation's run time
EMBEDDER_LABELS = {"minilm": "MiniLM", "tfidf": "TF-IDF", "openai": "OpenAI"}


def binary_scores(truth: Sequence[bool], predicted: Sequence[bool]) -> dict[str, float]:
    """Accuracy, precision, recall and F1 with "ambiguous" as the positive class."""
    truth, predicted = np.asarray(truth, dtype=bool), np.asarray(predicted, dtype=bool)
    true_positive = int(np.sum(truth & predicted))
    precision = true_positive / max(int(predicted.sum()), 1)
    recall = true_positive / max(int(truth.sum()), 1)
    f1 = 2 * precision * recall / (precision + recall) if precision + recall else 0.0
    return {"accuracy": float(np.mean(truth == predicted)) if len(truth) else float("nan"),
            "precision": precision, "recall": recall, "f1": f1, "n": len(truth)}


def holdout_split(examples: Sequence[Example], per_class: int = 20, seed: int = 0) -> tuple[np.ndarray, np.ndarray]:
    """The paper's protocol: `per_class` ambiguous and `per_class` other instructions held out (seeded).

    Whole paraphrase groups are held out, so no paraphrase of a test sentence is trained on.
    """
    rng = np.random.default_rng(seed)
    groups = sorted({e.group for e in examples})
    rng.shuffle(groups)
    members: dict[str, list[int]] = {}
    for i, example in enumerate(examples):
        members.setdefault(example.group, []).append(i)
    held_groups, positives, negatives = set(), [], []
    for group in groups:
        if len(positives) >= per_class and len(negatives) >= per_class:
            break
        held_groups.add(group)
        for i in members[group]:
            (positives if examples[i].ambiguous else negatives).append(i)
    if len(positives) < per_class or len(negatives) < per_class:
        raise ValueError(f"the data has fewer than {per_class} ambiguous or {per_class} other instructions")
    test = np.sort(np.concatenate([rng.choice(positives, per_class, replace=False),
                                   rng.choice(negatives, per_class, replace=False)]))
    train = np.array([i for i, e in enumerate(examples) if e.group not in held_groups])
    return train, test


def grouped_folds(examples: Sequence[Example], folds: int = 5, seed: int = 0) -> list[tuple[np.ndarray, np.ndarray]]:
    """Stratified folds in which all paraphrases of one instruction (one `group`) share a fold."""
    from sklearn.model_selection import StratifiedGroupKFold

    labels = [e.label for e in examples]
    groups = [e.group for e in examples]
    splitter = StratifiedGroupKFold(folds, shuffle=True, random_state=seed)
    return [(train, test) for train, test in splitter.split(np.zeros(len(examples)), labels, groups)]


@dataclass
class Predictions:
    """One method's verdicts under one protocol, pooled over splits, plus per-split accuracies."""

    truth: list[bool] = field(default_factory=list)
    predicted: list[bool] = field(default_factory=list)
    split_accuracy: list[float] = field(default_factory=list)
    latency_ms: float | None = None

    def add(self, truth: Sequence[bool], predicted: Sequence[bool]) -> None:
        self.truth.extend(bool(t) for t in truth)
        self.predicted.extend(bool(p) for p in predicted)
        self.split_accuracy.append(float(np.mean(np.asarray(truth) == np.asarray(predicted))))

    def summary(self) -> dict[str, Any]:
        result: dict[str, Any] = binary_scores(self.truth, self.predicted)
        result["accuracy_std"] = float(np.std(self.split_accuracy)) if len(self.split_accuracy) > 1 else 0.0
        result["latency_ms"] = self.latency_ms
        return result


def _median_ms(function: Callable[[Example], Any], examples: Sequence[Example], limit: int = 20) -> float:
    times = []
    for example in list(examples)[:limit]:
        start = time.perf_counter()
        function(example)
        times.append((time.perf_counter() - start) * 1000)
    return float(np.median(times))


class Evaluation:
    """Runs every method on every split of both protocols and collects `Predictions` by (protocol, method)."""

    def __init__(self, examples: Sequence[Example], extra_clear: Sequence[str], embedder: str = "minilm",
                 folds: int = 5, per_class: int = 20, seed: int = 0, chat_model: Any = None,
                 few_shots: int = 8, progress: bool = True) -> None:
        self.examples = list(examples)
        self.extra = list(extra_clear)
        self.embedder = embedder
        self.folds = folds
        self.per_class = per_class
        self.seed = seed
        self.chat_model = chat_model
        self.few_shots = few_shots
        self.progress = progress
        self.results: dict[str, dict[str, Predictions]] = {}
        self.preference: dict[str, Predictions] = {}
        self.llm_failures: dict[str, int] = {}

    @property
    def method_names(self) -> list[str]:
        label = EMBEDDER_LABELS.get(self.embedder.partition(":")[0], self.embedder)
        names = [f"Map-aware detector ({label} + LR, stacked with map)", "Grounding only (map rules)",
                 f"{label} + Random Forest (text only)", f"{label} + SVM (text only)"]
        if self.embedder != "tfidf":
            names.append("TF-IDF + Random Forest (text only)")
        if self.chat_model is not None:
            names += [f"Zero-shot {self.chat_model.name}", f"Few-shot {self.chat_model.name}"]
        return names

    def run(self) -> Evaluation:
        from tqdm import tqdm

        protocols = {"holdout": [holdout_split(self.examples, self.per_class, self.seed)],
                     "cv": grouped_folds(self.examples, self.folds, self.seed)}
        # One bar step per method and split (and the latency run), so that its time estimate appears after the
        # first few seconds rather than after the first whole split.
        steps = len(self.method_names) - (2 if self.chat_model is not None else 0)
        total = sum(len(splits) for splits in protocols.values()) * steps + 2 * (self.chat_model is not None) + 1
        with tqdm(total=total, desc="ambiguity evaluation", unit="step", file=sys.stderr,
                  disable=not self.progress) as bar:
            for protocol, splits in protocols.items():
                self.results[protocol] = {name: Predictions() for name in self.method_names}
                for number, (train, test) in enumerate(splits, 1):
                    where = "hold-out" if protocol == "holdout" else f"fold {number}/{len(splits)}"

                    def step(what: str, where: str = where) -> None:
                        bar.set_postfix_str(f"{where}: {what}", refresh=False)
                        bar.update()

                    self._run_split(protocol, train, test, measure_latency=protocol == "holdout", step=step)
        return self

    def _run_split(self, protocol: str, train: np.ndarray, test: np.ndarray, measure_latency: bool,
                   step: Callable[[str], None] = lambda what: None) -> None:
        from clarinav.language import ground
        from clarinav.language.ambiguity.classifiers import EmbeddingClassifier
        from clarinav.language.ambiguity.detector import AmbiguityDetector
        from clarinav.language.embedders import get_embedder

        names = self.method_names
        table = self.results[protocol]
        train_ex = [self.examples[i] for i in train]
        test_ex = [self.examples[i] for i in test]
        truth = [e.ambiguous for e in test_ex]
        test_texts, test_worlds = [e.text for e in test_ex], [world_named(e.world) for e in test_ex]

        detector = AmbiguityDetector(self.embedder if self.embedder != "tfidf" else get_embedder("tfidf"),
                                     random_state=self.seed)
        detector.fit([e.text for e in train_ex], [world_named(e.world) for e in train_ex],
                     [e.label for e in train_ex], [e.group for e in train_ex], self.extra)
        analyses = detector.analyze_many(test_texts, test_worlds)
        table[names[0]].add(truth, [a.ambiguous for a in analyses])
        groundings = [ground(t, w) for t, w in zip(test_texts, test_worlds)]
        table[names[1]].add(truth, [g.is_ambiguous for g in groundings])
        step("map-aware detector")
        step("map rules")
        if protocol == "cv":
            self._add_preference(test_ex, analyses, groundings)

        y_train = np.array([e.ambiguous for e in train_ex] + [False] * len(self.extra), dtype=int)
        groups = np.array([e.group for e in train_ex] + [f"extra-{i}" for i in range(len(self.extra))], dtype=object)
        train_texts = [e.text for e in train_ex] + self.extra
        train_embeddings, embeddings = detector.embedder.embed(train_texts), detector.embedder.embed(test_texts)
        forest = EmbeddingClassifier("forest", random_state=self.seed, n_jobs=FOREST_JOBS).fit(
            train_embeddings, y_train, groups=groups)
        table[names[2]].add(truth, forest.predict_proba(embeddings)[:, 1] >= 0.5)
        step("random forest")
        svm = EmbeddingClassifier("svm", random_state=self.seed).fit(train_embeddings, y_train, groups=groups)
        table[names[3]].add(truth, svm.predict_proba(embeddings)[:, 1] >= 0.5)
        step("SVM")
        tfidf_model = None
        if self.embedder != "tfidf":
            tfidf = get_embedder("tfidf").fit(train_texts)
            tfidf_forest = EmbeddingClassifier("forest", random_state=self.seed, n_jobs=FOREST_JOBS).fit(
                tfidf.embed_sparse(train_texts), y_train, groups=groups)
            table["TF-IDF + Random Forest (text only)"].add(
                truth, tfidf_forest.predict_proba(tfidf.embed_sparse(test_texts))[:, 1] >= 0.5)
            tfidf_model = (tfidf, tfidf_forest)
            step("TF-IDF + random forest")
        llms = self._llm_classifiers(train_ex) if protocol == "holdout" else {}
        for name, classifier in llms.items():
            table[name].add(truth, [classifier.classify(t, w) for t, w in zip(test_texts, test_worlds)])
            self.llm_failures[name] = classifier.failures
            step(name)

        if measure_latency:
            self._measure_latency(table, detector, forest, svm, tfidf_model, test_ex, llms)
            step("latency")

    def _add_preference(self, test_ex: list[Example], analyses: list, groundings: list) -> None:
        truth = [e.preference for e in test_ex]
        for name, predicted in (("Map-aware detector", [a.needs_preference for a in analyses]),
                                ("Grounding only", [g.needs_preference for g in groundings])):
            self.preference.setdefault(name, Predictions()).add(truth, predicted)

    def _llm_classifiers(self, train_ex: list[Example]) -> dict[str, Any]:
        if self.chat_model is None:
            return {}
        from clarinav.language.ambiguity.llm_classifier import LLMAmbiguityClassifier

        rng = np.random.default_rng(self.seed)
        shots = []
        for wanted in (True, False):
            pool = [e for e in train_ex if e.ambiguous == wanted]
            for i in rng.choice(len(pool), min(self.few_shots // 2, len(pool)), replace=False):
                shots.append((pool[i].text, world_named(pool[i].world), wanted))
        rng.shuffle(shots)
        return {f"Zero-shot {self.chat_model.name}": LLMAmbiguityClassifier(self.chat_model),
                f"Few-shot {self.chat_model.name}": LLMAmbiguityClassifier(self.chat_model, shots)}

    def _measure_latency(self, table: dict[str, Predictions], detector: Any, forest: Any, svm: Any, tfidf_model: Any,
                         test_ex: list[Example], llms: dict[str, Any]) -> None:
        from clarinav.language import ground
        from clarinav.language.embedders import get_embedder

        names = self.method_names
        raw = detector.embedder if self.embedder == "tfidf" else get_embedder(self.embedder, cached=False)
        fresh = detector.with_embedder(raw)
        table[names[0]].latency_ms = _median_ms(lambda e: fresh.analyze(e.text, world_named(e.world)), test_ex)
        table[names[1]].latency_ms = _median_ms(lambda e: ground(e.text, world_named(e.world)), test_ex)
        table[names[2]].latency_ms = _median_ms(lambda e: forest.predict_proba(raw.embed([e.text])), test_ex)
        table[names[3]].latency_ms = _median_ms(lambda e: svm.predict_proba(raw.embed([e.text])), test_ex)
        for name, classifier in llms.items():
            table[name].latency_ms = _median_ms(
                lambda e, model=classifier: model.classify(e.text, world_named(e.world)), test_ex, limit=5)
        if tfidf_model is not None:
            tfidf, tfidf_forest = tfidf_model
            table["TF-IDF + Random Forest (text only)"].latency_ms = _median_ms(
                lambda e: tfidf_forest.predict_proba(tfidf.embed_sparse([e.text])), test_ex)

    def summary(self) -> dict[str, Any]:
        return {"protocols": {protocol: {name: p.summary() for name, p in methods.items()}
                              for protocol, methods in self.results.items()},
                "preference_cv": {name: p.summary() for name, p in self.preference.items()},
                "llm_failures": self.llm_failures,
                "data": {"instructions": len(self.examples),
                         "ambiguous": sum(e.ambiguous for e in self.examples),
                         "preference": sum(e.preference for e in self.examples),
                         "groups": len({e.group for e in self.examples}),
                         "public_clear_added_to_training": len(self.extra)},
                "settings": {"embedder": self.embedder, "folds": self.folds, "holdout_per_class": self.per_class,
                             "seed": self.seed}}
