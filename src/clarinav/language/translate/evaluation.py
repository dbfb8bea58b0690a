"""Semantic accuracy of translators on the public sets: 5-fold CV and train-on-one, test-on-the-other.

A prediction is correct when it is LTL-equivalent to the gold label over the dataset world's region
alphabet (one region at a time), scored against the gold labels as published, noise included, and also
without the sentences whose label is known noise and against the labels with that noise corrected. In
grouped folds the augmented Drone set's copies of one command (other places substituted: same lifted
wording and lifted formula) never straddle folds.

Cross-dataset models learn from the training set's labels with the documented noise corrected (as the
shipped model does): a model meant to generalise should learn what the sentences mean, not one set's
annotation slips. Cross-validation trains on the labels as given, since it is scored on the same noise.

The translator scored is `DatasetTranslator`: the embedded translator with what only a dataset evaluation
wants (each set's labelling conventions learned from its training folds, words naming no region kept as
scenery, a reading allowed to leave a place out as the set's labels do), so the shipped
`EmbeddedTranslator` has one behaviour.
"""

from __future__ import annotations

import dataclasses
import re
import statistics
import time
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING

from clarinav.errors import ClarinavError
from clarinav.language.translate.corpus import Example, LiftedExample, corrected_template, lift_example, world_named
from clarinav.language.translate.embedded import EmbeddedTranslator, LiftedAnswer
from clarinav.language.translate.lifting import LiftedInstruction, fits, lift_instruction
from clarinav.language.translate.parser import avoided_places, construction, parse_lifted
from clarinav.language.translate.recognise import recognise
from clarinav.language.translate.roles import canonical, roles
from clarinav.language.translate.training import lifted_examples, train
from clarinav.language.translate.types import Translation, Translator
from clarinav.language.translate.validation import problem
from clarinav.ltl import And, Atom, Eventually, Formula, Not, equivalent

if TYPE_CHECKING:
    from clarinav.language.grounding import Grounding
    from clarinav.language.translate.model import TemplateModel
    from clarinav.world import World

FOLDS = 5
DATASET_OVERRIDE_MARGIN = 1.0
SEEN_MAP_CONVENTION_SHARE = 0.9


class DatasetTranslator(EmbeddedTranslator):
    """The embedded translator as the dataset evaluations run it, learning each set's conventions.

    Candidates, in order: a mission pattern stated with its cues; a confident grammar reading, which may be
    replaced by the training set's convention for that grammar construction (`conventions.py`), or, on a map
    seen in training, by the model when it is that sure (SVM margin at least `override_margin`) of a
    different reading or gives the labels' usual answer for the reading; the model at any margin; last, a
    reading of the recogniser. A replacement always keeps every place's role (`roles`): a learned template
    can change how a constraint is phrased in LTL, never which place is the goal and which is avoided. The
    mission model is not used: each set's conventions are learned from its own folds. Words that name no
    region of the map are kept as scenery (the sets' labels name only their map's atoms: "move through the
    hallway to the blue room" is labelled with the blue room alone), and a reading may leave a place out
    ("go from a to b" is `F b` in CleanUp); negations are still checked."""

    def __init__(self, model: TemplateModel, override_margin: float = DATASET_OVERRIDE_MARGIN) -> None:
        super().__init__(model=model)
        self.override_margin = override_margin

    def candidates(self, lifted: LiftedInstruction, world: str = "") -> Iterator[LiftedAnswer]:
        reading = recognise(lifted.lifted)
        pattern = LiftedAnswer(reading.formula, f"pattern:{reading.pattern}") if reading else None
        if reading is not None and not reading.generic and not reading.weak:
            yield pattern
        parsed = parse_lifted(lifted.lifted)
        if parsed.confident:
            yield self._reconsider(lifted, parsed.formula, world)
        prediction = self.model.predict(lifted.lifted, len(lifted.slots), avoided_places(lifted.lifted))
        if prediction is not None:
            yield LiftedAnswer(prediction.template, "model")
        if reading is not None and (reading.weak or reading.explained):
            yield pattern

    def _reconsider(self, lifted: LiftedInstruction, reading: Formula, world: str) -> LiftedAnswer:
        """A confident grammar reading, replaced by the training set's convention when one is known: the
        label sentences of this grammar construction were given (by a majority on a new map, by nearly all
        of them on a map seen in training, where the model's reading of the wording itself decides
        otherwise, when sure or when it is the labels' usual answer for this reading; wording learned on
        another set does not carry over: model overrides lost 3 points across sets). A convention may leave
        a place out ("go from a to b" is F b in CleanUp) but never flip its role."""
        conventions = self.model.conventions_
        share = SEEN_MAP_CONVENTION_SHARE if conventions.knows(world) else 0.5
        usual = conventions.usual(world, construction(lifted.lifted), reading, share)
        if usual is not None and fits(usual, len(lifted.slots)) and roles(usual) <= roles(reading):
            return LiftedAnswer(usual, "convention")
        prediction = self.model.predict(lifted.lifted, len(lifted.slots))
        if (prediction is not None and canonical(prediction.template) != canonical(reading)
                and roles(prediction.template) == roles(reading)
                and ((conventions.knows(world) and prediction.margin >= self.override_margin)
                     or conventions.prefers(world, reading, prediction.template))):
            return LiftedAnswer(prediction.template, "model")
        return LiftedAnswer(reading, "grammar")

    def _lift(self, text: str, world: World, grounding: Grounding | None) -> LiftedInstruction:
        return lift_instruction(text, world, skip_unknown=True, grounding=grounding)

    def _readings(self, lifted: LiftedInstruction) -> list[LiftedInstruction]:
        return [lifted]

    def _problem(self, formula: Formula, lifted: LiftedInstruction, world: World) -> str | None:
        return problem(formula, lifted, world, keep_every_place=False)

    def _best_guess(self, lifted: LiftedInstruction, world: World) -> Translation | None:
        return None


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
        fixed = corrected_template(example.gold)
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
    make = make or DatasetTranslator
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
    translator = DatasetTranslator(train(lifted_examples(train_on), corrected=corrected, seed=seed))
    found = score(translator, test_on, setting)
    return dataclasses.replace(found, protocol="cross-dataset (train on all of one set, test on the other)")
