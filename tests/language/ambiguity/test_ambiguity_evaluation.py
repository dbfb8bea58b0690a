"""Splits that never leak paraphrases, the metrics, the report, and LLM classification through the stub."""

from __future__ import annotations

import json

import numpy as np
import pytest

from clarinav.language.ambiguity.data import Example, examples_from_records, worlds_dir
from clarinav.language.ambiguity.evaluation import binary_scores, grouped_folds, holdout_split
from clarinav.language.ambiguity.llm_classifier import LLMAmbiguityClassifier
from clarinav.language.ambiguity.report import bar_chart, markdown_report
from clarinav.llm.stub import StubLLMServer
from clarinav.world import load_world


def _examples(groups: int = 30) -> list[Example]:
    labels = ("ambiguous", "clear", "preference")
    return [Example(f"instruction {g} variant {v}", "paper", labels[g % 3], f"group-{g}")
            for g in range(groups) for v in range(3)]


def test_holdout_takes_whole_groups_and_balances_classes():
    examples = _examples()
    train, test = holdout_split(examples, per_class=5, seed=1)
    assert sum(examples[i].ambiguous for i in test) == 5 and len(test) == 10
    assert not {examples[i].group for i in train} & {examples[i].group for i in test}
    again = holdout_split(examples, per_class=5, seed=1)
    assert np.array_equal(again[1], test)


def test_holdout_needs_enough_examples():
    with pytest.raises(ValueError, match="fewer than"):
        holdout_split(_examples(3), per_class=20)


def test_grouped_folds_never_split_a_group():
    examples = _examples()
    folds = grouped_folds(examples, folds=5, seed=0)
    assert sorted(np.concatenate([test for _, test in folds]).tolist()) == list(range(len(examples)))
    for train, test in folds:
        assert not {examples[i].group for i in train} & {examples[i].group for i in test}


def test_binary_scores():
    scores = binary_scores([True, True, False, False], [True, False, True, False])
    assert scores == {"accuracy": 0.5, "precision": 0.5, "recall": 0.5, "f1": 0.5, "n": 4}


def test_examples_from_records_rejects_unknown_labels():
    from clarinav.errors import InputError

    record = {"text": "go", "world": "paper", "label": "ambiguous", "group": "g"}
    assert examples_from_records([record])[0].ambiguous
    with pytest.raises(InputError, match="unknown label"):
        examples_from_records([{**record, "label": "maybe"}])


def test_report_has_every_method_and_the_paper_table(tmp_path):
    row = {"accuracy": 0.9, "accuracy_std": 0.01, "precision": 0.8, "recall": 0.7, "f1": 0.75, "n": 40,
           "latency_ms": 3.0}
    summary = {"protocols": {"cv": {"A": row, "B": {**row, "accuracy": 0.6}}, "holdout": {"A": row, "B": row}},
               "preference_cv": {"A": row}, "llm_failures": {},
               "data": {"instructions": 10, "ambiguous": 4, "preference": 2, "groups": 5,
                        "public_clear_added_to_training": 0},
               "settings": {"embedder": "tfidf", "folds": 5, "holdout_per_class": 20, "seed": 0}}
    text = markdown_report(summary)
    assert "| A | 0.900 ± 0.010 |" in text and "ADA + Random Forest | 0.85" in text
    assert text.index("| A |") < text.index("| B |")
    bar_chart(summary, tmp_path / "chart.png")
    assert (tmp_path / "chart.png").stat().st_size > 1000


def test_llm_classifier_validates_answers_and_counts_failures():
    world = load_world(worlds_dir() / "paper.yaml")
    with StubLLMServer(['{"ambiguous": true}'], responder=lambda messages: "yes, it is ambiguous") as stub:
        classifier = LLMAmbiguityClassifier(stub.chat_model(), shots=[("Go to the room.", world, True)])
        assert classifier.classify("Go to the room", world) is True
        assert classifier.classify("Go to the room", world) is False
        assert classifier.failures == 1
        sent = stub.chat_requests[0]["messages"]
        assert sent[0]["role"] == "system" and "red_room" in sent[-1]["content"]
        assert json.loads(sent[2]["content"]) == {"ambiguous": True}
