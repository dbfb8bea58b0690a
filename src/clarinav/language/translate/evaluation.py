"""Semantic accuracy of translators on the public sets: 5-fold CV and train-on-one, test-on-the-other.

A prediction is correct when it is LTL-equivalent to the gold label over the dataset world's region
alphabet (one region at a time), scored against the gold labels as published, noise included, and also
without the sentences whose label is known noise and against the labels with that noise corrected. In
grouped folds the augmented Drone set's copies of one command (other places substituted: same lifted
wording and lifted formula) never straddle folds.

Cross-dataset models learn from the training set's labels with the documented noise corrected (as the
shipped model does): a model meant to generalise should learn what the sentences mean, not one set's
annotation slips. Cross-validation trains on the labels as given, since it is scored on the same noise.
"""

from __future__ import annotations

import dataclasses
import re
import statistics
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass

from clarinav.errors import ClarinavError
from clarinav.language.translate.corpus import Example, LiftedExample, corrected_template, lift_example, world_named
from clarinav.language.translate.embedded import DATASET_OVERRIDE_MARGIN, EmbeddedTranslator
from clarinav.language.translate.training import lifted_examples, train
from clarinav.language.translate.types import Translator
from clarinav.ltl import And, Atom, Eventually, Not, equivalent, parse, to_spot

FOLDS = 5


@dataclass(frozen=True)
class Score:
    """`clean_*` count only sentences whose gold label is not known noise (see `known_noise`)."""

    setting: str
    translator: str
    correct: int
    total: int
    median_ms: float
    clean_correct: int = 0
    clean_total: int = 0
    protocol: str = ""
    fixed_correct: int = 0  # against the gold labels with the documented noise corrected

    @property
    def accuracy(self) -> float:
        return self.correct / self.total if self.total else 0.0

    @property
    def clean_accuracy(self) -> float:
        return self.clean_correct / self.clean_total if self.clean_total else 0.0

    @property
    def fixed_accuracy(self) -> float:
        return self.fixed_correct / self.total if self.total else 0.0

    def __add__(self, other: Score) -> Score:
        return dataclasses.replace(self, correct=self.correct + other.correct, total=self.total + other.total,
                                   clean_correct=self.clean_correct + other.clean_correct,
                                   clean_total=self.clean_total + other.clean_total,
                                   fixed_correct=self.fixed_correct + other.fixed_correct)


CORRUPTED_WORDS = re.compile(r"\b(?:onest|one st|twond|threerd)\b")


def known_noise(example: Example) -> bool:
    """The two documented kinds of Drone label noise: "go to a while avoiding b" labelled F(a & !b) (which
    says nothing about b before a), and the augmentation's corrupted floor words ("twond floor"), whose
    labels are spread evenly over the three floors."""
    if CORRUPTED_WORDS.search(example.text.lower()):
        return True
    f = example.gold
    return (isinstance(f, Eventually) and isinstance(f.arg, And) and len(f.arg.args) == 2
            and isinstance(f.arg.args[1], Not) and isinstance(f.arg.args[0], Atom))


class _Equivalence:
    """Memoised equivalence: the sets have few distinct formulas, so most checks repeat."""

    def __init__(self) -> None:
        self.memo: dict[tuple, bool] = {}

    def __call__(self, predicted, gold, alphabet: tuple[str, ...]) -> bool:
        key = (predicted, gold, alphabet)
        if key not in self.memo:
            self.memo[key] = equivalent(predicted, gold, alphabet).equivalent
        return self.memo[key]


def score(translator: Translator, examples: Sequence[Example], setting: str,
          same: _Equivalence | None = None) -> Score:
    same = same or _Equivalence()
    correct, clean_correct, clean_total, fixed_correct, times = 0, 0, 0, 0, []
    for example in examples:
        world = world_named(example.world)
        started = time.perf_counter()
        try:
            predicted = translator.translate(example.text, world).formula
        except ClarinavError:
            predicted = None
        times.append((time.perf_counter() - started) * 1000.0)
        right = predicted is not None and same(predicted, example.gold, world.atoms)
        correct += right
        fixed = parse(corrected_template(to_spot(example.gold)))
        if fixed == example.gold:
            fixed_correct += right
        else:
            fixed_correct += predicted is not None and same(predicted, fixed, world.atoms)
        if not known_noise(example):
            clean_correct, clean_total = clean_correct + right, clean_total + 1
    return Score(setting, translator.name, correct, len(examples), statistics.median(times) if times else 0.0,
                 clean_correct, clean_total, fixed_correct=fixed_correct)


def group_keys(examples: Sequence[Example]) -> list[str]:
    """Lifted wording + lifted formula: copies of one command made by substituting places share it."""
    keys = []
    for example in examples:
        lifted = lift_example(example)
        keys.append(f"{lifted.lifted.lifted.lower()}\t{lifted.template}" if lifted else example.group)
    return keys


def folds(examples: Sequence[Example], grouped: bool, seed: int = 0) -> list[tuple[list[int], list[int]]]:
    from sklearn.model_selection import GroupKFold, KFold

    indices = list(range(len(examples)))
    if not grouped:
        return [(list(a), list(b)) for a, b in KFold(FOLDS, shuffle=True, random_state=seed).split(indices)]
    splitter = GroupKFold(FOLDS, shuffle=True, random_state=seed)
    return [(list(a), list(b)) for a, b in splitter.split(indices, groups=group_keys(examples))]


def cross_validate(examples: Sequence[Example], setting: str, grouped: bool, corrected: bool = False,
                   seed: int = 0, extra_training: Sequence[LiftedExample] = (),
                   make: Callable[[object], Translator] | None = None) -> Score:
    """Train the embedded translator's model on four folds, score on the fifth, sum over the folds."""
    make = make or (lambda model: EmbeddedTranslator(model=model, override_margin=DATASET_OVERRIDE_MARGIN,
                                                     skip_unknown_places=True))
    lifted = {i: lift_example(e) for i, e in enumerate(examples)}
    same = _Equivalence()
    total: Score | None = None
    times: list[float] = []
    for train_rows, test_rows in folds(examples, grouped, seed):
        training = [lifted[i] for i in train_rows if lifted[i] is not None] + list(extra_training)
        translator = make(train(training, corrected=corrected, seed=seed))
        part = score(translator, [examples[i] for i in test_rows], setting, same)
        total = part if total is None else total + part
        times.append(part.median_ms)
    protocol = ("grouped 5-fold CV (a lifted wording never in both train and test)" if grouped
                else "standard shuffled 5-fold CV (as Pan et al. 2023)")
    return dataclasses.replace(total, median_ms=statistics.median(times), protocol=protocol)


def across(train_on: Sequence[Example], test_on: Sequence[Example], setting: str, corrected: bool = True,
           seed: int = 0) -> Score:
    """Train on every sentence of one set (noise corrected unless `corrected` is False), test on another."""
    translator = EmbeddedTranslator(model=train(lifted_examples(train_on), corrected=corrected, seed=seed),
                                    override_margin=DATASET_OVERRIDE_MARGIN, skip_unknown_places=True)
    found = score(translator, test_on, setting)
    return dataclasses.replace(found, protocol="cross-dataset (train on all of one set, test on the other)")
