"""One pattern or several: a calibrated decision, made before any reader answers, of whether a lifted command
states one mission pattern or a combination of them.

Why: the mission model has only ever seen single patterns, and reads "keep visiting ph0; whenever you reach
ph1, go to ph2" as one pattern over all three places, confidently and wrongly (on the combination wordings of
three blind writers, 131 of its 137 answers were wrong). A reading of one pattern is only right when the
command says one thing; whether it does is a question of the command's structure, which this classifier
answers from features no reader's confidence enters:

- how `combinations.split` cuts the command: the number of parts, how they are joined (sentence ends and
  ";", "then", a comma or "and"/"but"/"while"), whether the parts share places (a single pattern said in two
  clauses, "visit ph0, and until you do, avoid ph1", names the same places again; parts of a combination
  usually name their own);
- the cue families of each part (patrol, negation, condition, count, waiting, order, strictness, fairness,
  after recognise.py's cue phrases) and the pattern the cue rules read in each part: how many parts carry a
  family of their own, how many different families and rule patterns the parts hold;
- whether a later part only refers back to an earlier one ("again", "each", "until then", "in a round").

It is a logistic regression (scikit-learn) over those features, learned from the single-pattern wordings
(data/pattern_wordings.jsonl, label 0) and the combination wordings (data/combination_wordings.jsonl, label
1) with balanced class weights; its probability is what embedded.py compares with `COMBINATION_FROM` (the
threshold chosen by leave-one-writer-out, docs/translation.md, "Combinations of patterns"). Hand-written
features rather than n-grams: the combination writers are three, and their words would be learned as style.
"""

from __future__ import annotations

import re
from collections.abc import Iterable, Sequence
from functools import lru_cache
from pathlib import Path

import numpy as np
from sklearn.base import BaseEstimator, ClassifierMixin

from clarinav.language.translate.combinations import PLACE, Part, split

COMBINATION = 1
SINGLE = 0

# Families of recognise.py's cue names: what kind of pattern a clause asks for.
FAMILIES: dict[str, tuple[str, ...]] = {
    "patrol": ("cue:patrol",),
    "negation": ("cue:negation", "cue:after_negation"),
    "condition": ("cue:condition", "cue:condition_weak", "cue:prompt", "cue:bound", "cue:same_time"),
    "count": ("cue:count", "cue:exact", "cue:upper", "cue:lower", "cue:cap"),
    "wait": ("cue:stay", "cue:until"),
    "order": ("cue:sequence", "cue:in_order", "cue:ordered"),
    "strict": ("cue:strict",),
    "fair": ("cue:fair",),
    "permission": ("cue:permission",),
}
_RULE_FAMILY = {
    "visit": "visit", "sequenced_visit": "order", "ordered_visit": "order", "strictly_ordered_visit": "order",
    "fair_visit": "fair", "patrolling": "patrol", "sequenced_patrolling": "patrol", "ordered_patrolling": "patrol",
    "strictly_ordered_patrolling": "patrol", "fair_patrolling": "patrol", "past_avoidance": "wait",
    "global_avoidance": "negation", "future_avoidance": "condition", "lower_restricted_avoidance": "count",
    "upper_restricted_avoidance": "count", "exact_restricted_avoidance": "count",
    "instantaneous_reaction": "condition", "delayed_reaction": "condition", "prompt_reaction": "condition",
    "bound_reaction": "condition", "bound_delay": "condition", "wait": "wait",
}
# Words of a later clause that only say more about an earlier one.
_BACK = re.compile(r"\b(?:again|anew|start(?:ing)? over|repeat\w*|round|rounds|lap|cycle|each|every one|both|all three"
                   r"|until then|till then|until you do|until that|before that|beforehand|in between|meanwhile"
                   r"|it|that|this|there|those|these|them|they|otherwise|likewise|same|previous|first)\b",
                   re.IGNORECASE)
_SENTENCE_BREAK = re.compile(r"[.!?;]\s+\S|\n|(?:^|\s)\(?\d[).:]\s")


def _families(text: str) -> frozenset[str]:
    from clarinav.language.translate.recognise import cue_names

    names = cue_names(text)
    return frozenset(family for family, cues in FAMILIES.items() if any(c in names for c in cues))


def _rule(text: str) -> str:
    from clarinav.language.translate.recognise import recognise

    reading = recognise(text)
    return "none" if reading is None or not reading.places else reading.pattern


def features(lifted: str) -> dict[str, float]:
    """The structural features of one lifted sentence (see the module doc)."""
    return dict(_features_of(lifted))


@lru_cache(maxsize=16384)
def _features_of(lifted: str) -> tuple[tuple[str, float], ...]:
    return tuple(_features(lifted).items())


def _features(lifted: str) -> dict[str, float]:
    parts: Sequence[Part] = split(lifted)
    n = len(parts)
    out: dict[str, float] = {f"parts={min(n, 4)}": 1.0, "parts": float(min(n, 6))}
    places = [part.places for part in parts]
    everywhere = set().union(*places) if places else set()
    out["places"] = float(min(len(set(PLACE.findall(lifted))), 5))
    out[f"whole:{min(len(everywhere), 4)}"] = 1.0
    whole = _families(lifted)
    for family in whole:
        out[f"whole:{family}"] = 1.0
    out["whole_families"] = float(len(whole))
    out[f"whole_rule:{_rule(lifted)}"] = 1.0
    if n < 2:
        out["one_part"] = 1.0
        return out
    shared = sum(1 for place in everywhere if sum(place in p for p in places) > 1)
    out["shared_places"] = float(shared)
    out["shared_any"] = float(shared > 0)
    out["disjoint"] = float(shared == 0)
    out["empty_part"] = float(any(not p for p in places))
    families = [_families(part.lifted) for part in parts]
    rules = [_rule(part.lifted) for part in parts]
    out["parts_with_family"] = float(sum(1 for f in families if f))
    out["all_parts_with_family"] = float(all(families))
    distinct = set().union(*families)
    out["part_families"] = float(len(distinct))
    out["rules_read"] = float(sum(r != "none" for r in rules))
    out["distinct_rules"] = float(len({r for r in rules if r != "none"}))
    rule_families = {_RULE_FAMILY.get(r, r) for r in rules if r != "none"}
    out["distinct_rule_families"] = float(len(rule_families))
    for family in distinct:
        out[f"parts:{family}"] = float(sum(family in f for f in families))
    for rule in rules:
        out[f"part_rule:{rule}"] = out.get(f"part_rule:{rule}", 0.0) + 1.0
    pairs = {tuple(sorted((a, b))) for i, a in enumerate(rule_families) for b in list(rule_families)[i + 1:]}
    for a, b in pairs:
        out[f"pair:{a}+{b}"] = 1.0
    out["then_joins"] = float(sum(part.then for part in parts[1:]))
    out["sentence_breaks"] = float(min(len(_SENTENCE_BREAK.findall(lifted)), 4))
    later = parts[1:]
    out["later_refers_back"] = float(sum(bool(_BACK.search(part.lifted)) for part in later)) / len(later)
    out["later_without_family"] = float(sum(not f for f in families[1:]))
    out["first_without_family"] = float(not families[0])
    out["part_words_min"] = float(min(len(part.lifted.split()) for part in parts))
    return out


# Families that make a pattern of their own, and the places a clause needs for it: a condition relates two places
# ("whenever ph0, go to ph1"), so a condition clause naming one place is only half of a rule.
_OWN_PATTERN = {"patrol": 1, "condition": 2, "wait": 2, "fair": 2}


def _own_families(part: Part) -> frozenset[str]:
    from clarinav.language.translate.recognise import counts_a_place, sentence_words

    names = {family for family in _families(part.lifted) & _OWN_PATTERN.keys()
             if len(part.places) >= _OWN_PATTERN[family]}
    if counts_a_place(sentence_words(part.lifted).text):
        names.add("count")
    return frozenset(names)


def _rules_whole(parts: Sequence[Part]) -> list[Part]:
    """The parts that name places, a condition of one place joined to the clause after it ("each time you reach
    ph0" + "be at ph1 at the next step"): the rule is one clause."""
    whole: list[Part] = []
    pending: Part | None = None
    for part in parts:
        if pending is not None:
            part = Part(f"{pending.lifted}, {part.lifted}", pending.then)
            pending = None
        if len(part.places) == 1 and "condition" in _families(part.lifted):
            pending = part
        elif part.places:
            whole.append(part)
    if pending is not None:
        whole.append(pending)
    return whole


@lru_cache(maxsize=4096)
def separate_patterns(lifted: str) -> bool:
    """Whether two clauses of the sentence (`split`) each state a pattern of a different family over places of
    their own ("each time you reach ph0, be at ph1 next. Task: do rounds of ph2 followed by ph3"; "keep patrolling
    ph0 and ph1; ph2 at least twice"): no single pattern relates places that two clauses of different kinds name
    apart, so the command states several. A family counts for a clause only when the clause holds what it needs
    (a condition or a wait two places, a count a number said next to a place: `recognise.counts_a_place`). On
    the single-pattern wordings of data/pattern_wordings.jsonl, rendered three times, it fires on 3 of 19,059;
    on the combination wordings on 108 of 499 (docs/translation.md)."""
    parts = _rules_whole(split(lifted))
    if len(parts) < 2:
        return False
    families = [_own_families(part) for part in parts]
    return any(families[i] and families[j] and families[i] != families[j] and not parts[i].places & parts[j].places
               for i in range(len(parts)) for j in range(i + 1, len(parts)))


_RULES_WITHOUT_A_VISIT = frozenset({"instantaneous_reaction", "delayed_reaction", "prompt_reaction", "bound_reaction",
                                    "bound_delay", "future_avoidance"})


_NOT_AN_ERRAND = re.compile(r"\b(?:each|every|any|applies|earlier|early|optional|fine|ok|okay|allowed|no problem)\b")
_PRECEDENCE = re.compile(r"\b(?:yet|prior|before|until|till|unless|earlier|beforehand)\b"
                         r"|\b(?:if|when|while|as long as)(?: \w+){0,4}? (?:not|havent|hasnt|t|never)\b")


@lru_cache(maxsize=4096)
def visit_beside_rule(lifted: str) -> bool:
    """Whether one clause only asks for a visit ("reach ph0", "go to ph0 and ph1") and another states a rule that
    asks for no visit at all (a reaction, a future avoidance: "and whenever you reach ph0, be at ph1 next"): the
    visit is a pattern of its own even when the two share a place, and a reading of the rule alone would drop it."""
    parts = _rules_whole(split(lifted))
    if len(parts) < 2:
        return False
    from clarinav.language.translate.recognise import PERMISSION, loosened, sentence_words, stated_goals

    def asks_a_visit(part: Part) -> bool:
        text = sentence_words(part.lifted).text
        return (not _families(part.lifted) and _rule(part.lifted) in ("visit", "sequenced_visit")
                and bool(stated_goals(part.lifted)) and not any(loosened(text)) and not PERMISSION.search(text)
                and not _NOT_AN_ERRAND.search(text))

    def rule(part: Part) -> bool:  # not a precedence said as a condition ("if you haven't been to ph0 yet")
        return _rule(part.lifted) in _RULES_WITHOUT_A_VISIT and not _PRECEDENCE.search(sentence_words(part.lifted).text)

    return any(asks_a_visit(part) for part in parts) and any(rule(part) for part in parts)


class CombinationClassifier(BaseEstimator, ClassifierMixin):
    """Whether lifted sentences state several patterns: `fit(lifted, labels)` (1 combination, 0 single),
    `predict_proba`, `predict` at `threshold`. `C`: the logistic regression's inverse regularisation."""

    def __init__(self, C: float = 1.0, threshold: float = 0.5, seed: int = 0) -> None:
        self.C = C
        self.threshold = threshold
        self.seed = seed

    def fit(self, lifted: Sequence[str], labels: Sequence[int]) -> CombinationClassifier:
        from sklearn.feature_extraction import DictVectorizer
        from sklearn.linear_model import LogisticRegression

        self.vectorizer_ = DictVectorizer()
        rows = self.vectorizer_.fit_transform([features(text) for text in lifted])
        self.classifier_ = LogisticRegression(C=self.C, class_weight="balanced", max_iter=2000,
                                              random_state=self.seed).fit(rows, list(labels))
        self.classes_ = self.classifier_.classes_
        return self

    def predict_proba(self, lifted: Sequence[str]) -> np.ndarray:
        rows = self.vectorizer_.transform([features(text) for text in lifted])
        return self.classifier_.predict_proba(rows)

    def probability(self, lifted: str) -> float:
        """The probability that one lifted sentence states several patterns."""
        column = list(self.classes_).index(COMBINATION)
        return float(self.predict_proba([lifted])[0, column])

    def predict(self, lifted: Sequence[str]) -> np.ndarray:
        column = list(self.classes_).index(COMBINATION)
        return (self.predict_proba(lifted)[:, column] >= self.threshold).astype(int)


# --- training -----------------------------------------------------------------------------------------------
MODEL_VERSION = "combination-decision-1"
SINGLES_PER_WORDING = 1


def training_sentences(exclude_writers: Iterable[str] = ()) -> tuple[list[str], list[int]]:
    """Lifted sentences and labels: one rendering of every single-pattern wording not in the "test" split, and
    every combination wording, leaving out the writers `exclude_writers` (for leave-one-writer-out)."""
    from clarinav.language.translate.combination_wordings import lifted, load_combination_wordings
    from clarinav.language.translate.wordings import load_wordings, rendered_examples

    excluded = set(exclude_writers)
    singles = [w for w in load_wordings() if w.split != "test" and w.writer not in excluded]
    texts = [r.lifted for r in rendered_examples(singles, SINGLES_PER_WORDING, 0)]
    labels = [SINGLE] * len(texts)
    combined = [lifted(w) for w in load_combination_wordings() if w.writer not in excluded]
    return texts + combined, labels + [COMBINATION] * len(combined)


def train_classifier(exclude_writers: Iterable[str] = (), **options: float) -> CombinationClassifier:
    texts, labels = training_sentences(exclude_writers)
    return CombinationClassifier(**options).fit(texts, labels)  # type: ignore[arg-type]


def default_classifier_path() -> Path:
    from clarinav.language.embedders import cache_dir
    from clarinav.language.translate.mission_training import CODE_PACKAGES  # made from the same wordings
    from clarinav.resources import data_file, source_digest

    digest = source_digest(CODE_PACKAGES)
    digest.update(MODEL_VERSION.encode())
    from clarinav.language.translate.combination_wordings import COMBINATIONS_FILE
    from clarinav.language.translate.wordings import WORDINGS_FILE

    digest.update(data_file(WORDINGS_FILE).read_bytes())
    digest.update(data_file(COMBINATIONS_FILE).read_bytes())
    return cache_dir() / "models" / f"combination-decision-{digest.hexdigest()[:16]}.pkl"


@lru_cache(maxsize=1)
def default_classifier(progress: bool = True) -> CombinationClassifier:
    """The classifier trained on every shipped wording, loaded from the user cache when it is there."""
    from clarinav.language.model_cache import load_or_train

    return load_or_train(default_classifier_path(), train_classifier, name="combination decision",
                         duration="a few seconds", progress=progress)
