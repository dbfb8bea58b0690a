"""A learned reader of mission patterns: lifted sentence -> pattern, mission order of its places, count.

Why learned: the cue rules of `recognise.py` were written from their authors' own wordings, and read fewer than
half of the commands another writer produced for the same patterns (benchmarks/heldout). This model learns
the catalogue's patterns from wordings by several writers in different styles (data/pattern_wordings.jsonl),
so what one writer says differently another has usually said too. It is a multinomial logistic regression
(scikit-learn) over TF-IDF word 1-3-grams and character 2-5-grams of the normalised sentence, with the places
written as role tokens (`pha` the first named, `phz` the last, `phm` between): the words around a role token
tell which place triggers and which responds. When the MiniLM model is installed, the sentence's embedding
(places as x, y, z) joins the features: in leave-one-writer-out cross-validation it added 2-4 points, as it
knows that "swing by" and "stop at" mean much the same. Its probability decides whether it answers at all; the
threshold is calibrated on held-out writers (docs/translation.md, "No confident guesses").

The label is the pattern and whether the mission order is the order of mention ("visit ph0, then ph1") or
its reverse ("visit ph1, but only after ph0"); the count of restricted avoidance is not learned but read
from the number the sentence says (`read_count`), with "more than" / "fewer than" moving it by one.
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from clarinav.language.text import CORRELATIVE_NEGATORS, NEGATION_WORDS, alternation
from clarinav.language.text import normalise_text as normalise
from clarinav.ltl import patterns
from clarinav.language.translate.recognise import (
    says_a_bound,
    says_at_once,
    says_every_place,
    says_order,
    says_when,
    stated_trigger,
)
from clarinav.ltl import Atom, Formula

PLACEHOLDER = re.compile(r"\bph(\d+)\b")
REVERSED = ":reversed"
OTHER = "other"  # a sentence that states no single pattern (several constraints at once)
_NUMBERS = {"one": 1, "two": 2, "three": 3, "four": 4, "five": 5, "six": 6, "seven": 7, "eight": 8, "nine": 9,
            "ten": 10, "once": 1, "twice": 2, "thrice": 3, "single": 1}
_COUNT = re.compile(r"\b(?:(\d+)|(one|two|three|four|five|six|seven|eight|nine|ten)|(once|twice|thrice)"
                    r"|(?:a|one) (single) (?:time|visit|occasion|trip))\b")
_AGAIN = re.compile(r"^\s*(?:more|again)\b")
_TIMES_AFTER = re.compile(r"^\s*(?!per\b)(?:\w+ ){0,3}?(?:times?|visits?|occasions?|trips?|rounds?|stops?|x)\b")
_NOT = r"(?<!\bno )(?<!\bnot )(?<!\bnever )(?<!\bat or )"  # "no more than 3", "at or below 3" are "at most 3"
_MORE_THAN = re.compile(rf"\b{_NOT}(?:more than|over|above|exceed\w*|greater than)\s*$")
_FEWER_THAN = re.compile(rf"\b{_NOT}(?:fewer than|less than|under|below)\s*$")


@dataclass(frozen=True)
class MissionReading:
    """A pattern over lifted atoms ("p0", ...) in mission order, with the model's probability."""

    pattern: str
    places: tuple[str, ...]
    count: int | None
    probability: float

    @property
    def formula(self) -> Formula:
        return patterns.build(self.pattern, [Atom(p) for p in self.places], self.count)


def role_text(lifted: str) -> str:
    """The normalised sentence with each place as its role token: pha (named first), phz (last), phm."""
    text = normalise(lifted)
    order = list(dict.fromkeys(PLACEHOLDER.findall(text)))
    if not order:
        return text

    def role(match: re.Match[str]) -> str:
        index = order.index(match.group(1))
        return "pha" if index == 0 else "phz" if index == len(order) - 1 else "phm"

    return PLACEHOLDER.sub(role, text)


def read_count(lifted: str, pattern: str = "exact_restricted_avoidance") -> int | None:
    """The number of visits the sentence states for a counting `pattern` ("at least 3 times", "twice", "a
    maximum of 3", "visits to ph0: 2 minimum"); a comparison in the pattern's own direction moves it by one
    ("visit more than twice" is at least 3, "fewer than 3 times" at most 2; "do not enter more than twice" is
    at most 2). A number said with "times" or "visits" comes first, then "once" / "twice", then any other
    number. None when the sentence states no number or several different ones."""
    text = PLACEHOLDER.sub("place", normalise(lifted))
    tiers: tuple[set[int], set[int], set[int]] = (set(), set(), set())
    for match in _COUNT.finditer(text):
        digits, word, adverb, single = match.groups()
        if adverb == "once" and _AGAIN.match(text[match.end():]):
            continue  # "and not once more"
        n = int(digits) if digits else _NUMBERS[word or adverb or single]
        before = text[:match.start()]
        if pattern == "lower_restricted_avoidance" and _MORE_THAN.search(before):
            n += 1
        elif pattern == "upper_restricted_avoidance" and _FEWER_THAN.search(before):
            n -= 1
        said_with_times = (digits or word) and _TIMES_AFTER.match(text[match.end():])
        tiers[0 if said_with_times else 1 if adverb or single else 2].add(n)
    found = next((tier for tier in tiers if tier), set())
    if len(found) != 1:
        return None
    (n,) = found
    return n if 1 <= n <= patterns.MAX_COUNT else None


# Rules of one place against another in time: "keep out of ph0 until ph1", "wait in ph0 until ph1"; English
# never says them without a word of time ("avoid ph0 , just get to ph1" is no past avoidance).
SAID_IN_TIME = frozenset({"past_avoidance", "wait"})
ASKS_FOR_ONE = frozenset({"past_avoidance", "future_avoidance"})  # of their two places, they require one at most
ORDER_FREE = frozenset({"visit", "patrolling", "global_avoidance", "bound_reaction"})
TRIGGERED = frozenset({"instantaneous_reaction", "delayed_reaction", "prompt_reaction", "future_avoidance"})
ORDERS_BY_BEFORE = frozenset({"sequenced_visit", "ordered_visit", "strictly_ordered_visit"})
_BEFORE = re.compile(r"^(?:please )?(?:\w+ ){0,3}?(?:visit|go to|reach|see|stop by|head to|get to|check) (ph\d+) "
                     r"(?:\w+ )?before (?:(?:you )?(?:\w+ ){0,2}?)?(ph\d+)\b")
_NEGATION = re.compile(rf"\b(?:{alternation(NEGATION_WORDS, but=CORRELATIVE_NEGATORS)}|avoid\w*)\b")


def stated_order(lifted: str) -> tuple[str, str] | None:
    """The order a plain "visit ph0 before ph1" states (ph0 first), for a two-place sequence: English fixes
    it, while the model, which has seen "never reach ph1 before ph0" too, can swap it. None otherwise."""
    text = normalise(lifted)
    match = _BEFORE.match(text)
    if match is None or _NEGATION.search(text) or len(set(PLACEHOLDER.findall(text))) != 2:
        return None
    return match.group(1), match.group(2)


def label(pattern: str, order: Sequence[str]) -> str | None:
    """The class of a pattern whose places, in mission order, are `order` (placeholders "ph<i>" numbered by
    first mention); None when the order is neither the order of mention nor its reverse. A pattern whose
    formula does not depend on the order (visit, patrolling, global avoidance, bound reaction) has one class."""
    if pattern in ORDER_FREE:
        return pattern
    mentioned = sorted(order, key=lambda p: int(p[2:]))
    if list(order) == mentioned:
        return pattern
    if list(order) == mentioned[::-1]:
        return pattern + REVERSED
    return None


@lru_cache(maxsize=2)
def _embedder(cached: bool):  # type: ignore[no-untyped-def]
    """MiniLM, loaded once; training goes through the disk cache of embeddings, one sentence does not."""
    from clarinav.language.embedders import get_embedder

    return get_embedder("minilm", cached=cached)


def _sentence_embedding(weight: float = 1.0):  # type: ignore[no-untyped-def]
    """A scikit-learn transformer: the MiniLM embedding of each role text, times `weight` (sparse, so it
    joins the n-gram features). The embedder is looked up at use, so a pickled model holds no weights."""
    from sklearn.preprocessing import FunctionTransformer

    return FunctionTransformer(_embed, kw_args={"weight": weight}, accept_sparse=True)


def _embed(texts: Sequence[str], weight: float):  # type: ignore[no-untyped-def]
    import scipy.sparse

    plain = [re.sub(r"\bph([amz])\b", lambda m: {"a": "x", "m": "y", "z": "z"}[m.group(1)], role_text(t))
             for t in texts]
    return scipy.sparse.csr_matrix(_embedder(cached=len(plain) > 1).embed(plain) * weight)


def _cue_features(lifted: Sequence[str], weight: float):  # type: ignore[no-untyped-def]
    """The cue rules as features: which of recognise.py's cue phrases each sentence holds, and the pattern
    and order the rules read. The model learns from the writers how far each cue is to be trusted."""
    import scipy.sparse

    from clarinav.language.translate.recognise import cue_names

    rows = [cue_names(text) for text in lifted]
    vocabulary = _cue_vocabulary()
    matrix = scipy.sparse.lil_matrix((len(rows), len(vocabulary)))
    for i, names in enumerate(rows):
        for name in names:
            if name in vocabulary:
                matrix[i, vocabulary[name]] = weight
    return matrix.tocsr()


@lru_cache(maxsize=1)
def _cue_vocabulary() -> dict[str, int]:
    from clarinav.language.translate.recognise import CUE_NAMES

    names = [*CUE_NAMES, *(f"rule:{p}" for p in patterns.PATTERNS), *(f"rule:{p}{REVERSED}" for p in patterns.PATTERNS),
             "rule:none", "places:1", "places:2", "places:3+"]
    return {name: i for i, name in enumerate(names)}


def _relation_features(lifted: Sequence[str], weight: float):  # type: ignore[no-untyped-def]
    """Where each place stands relative to the cues (relations.py): which clause a cue is in, which place it
    governs, which place is negated."""
    import scipy.sparse

    from clarinav.language.translate.relations import FEATURE_NAMES, relation_names

    vocabulary = {name: i for i, name in enumerate(FEATURE_NAMES)}
    rows, columns = [], []
    for i, text in enumerate(lifted):
        for name in relation_names(text):
            rows.append(i)
            columns.append(vocabulary[name])
    return scipy.sparse.csr_matrix(([weight] * len(rows), (rows, columns)), shape=(len(lifted), len(vocabulary)))


# Patterns whose first role happens after the second: past avoidance keeps out of its first place until the
# second is reached ("do not enter ph0 until ph1"). For every other pattern the first role comes first in time
# (the earlier of a sequence, the trigger of a reaction, the place held in a wait).
LATER_FIRST = frozenset({"past_avoidance"})


class MissionModel:
    """`C`: the logistic regression's inverse regularisation; `min_probability`: below it `predict` gives
    None; `embeddings`: add the MiniLM sentence embedding to the n-gram features (needs the model package);
    `cues`: add the cue rules' phrases and reading as features; `relations`: the weight of the features that
    say where each place stands relative to the cues (relations.py; 0 leaves them out); `factored`: read the
    pattern and the mission order with two models (below) instead of one class per pattern and order.

    Factored, one classifier reads the pattern whatever the order of mention, and a second, binary one reads
    whether the place named first happens first in time ("visit ph0, then ph1", "whenever ph0, go to ph1")
    or last ("go to ph0 whenever you have been to ph1", "visit ph0 only after ph1"). The second learns from
    every ordered pattern at once, since English says "after", "whenever", "once" the same way for a sequence
    and for a rule; it reads the same features, and each pattern adds a weight of its own, as "until"
    reverses time in "do not enter ph0 until ph1" and not in "stay in ph0 until ph1"."""

    def __init__(self, C: float = 10.0, min_probability: float = 0.5, embeddings: bool = False,
                 cues: bool = True, factored: bool = True, relations: float = 0.5, seed: int = 0) -> None:
        self.C = C
        self.min_probability = min_probability
        self.embeddings = embeddings
        self.cues = cues
        self.factored = factored
        self.relations = relations
        self.seed = seed

    def _features(self, embeddings: bool, cues):  # type: ignore[no-untyped-def]
        """The sentence's features: word and character n-grams, the cue rules, the MiniLM embedding."""
        from sklearn.feature_extraction.text import TfidfVectorizer
        from sklearn.pipeline import FeatureUnion
        from sklearn.preprocessing import FunctionTransformer

        parts = [
            ("words", TfidfVectorizer(ngram_range=(1, 3), token_pattern=r"[a-z0-9]+|[,.]", sublinear_tf=True,
                                      preprocessor=role_text)),
            ("chars", TfidfVectorizer(analyzer="char_wb", ngram_range=(2, 5), sublinear_tf=True, min_df=2,
                                      preprocessor=role_text)),
        ]
        if self.cues:
            parts.append(("cues", FunctionTransformer(cues, kw_args={"weight": 0.5}, accept_sparse=True)))
        if self.relations:
            parts.append(("relations", FunctionTransformer(_relation_features, kw_args={"weight": self.relations},
                                                           accept_sparse=True)))
        if embeddings:
            parts.append(("meaning", _sentence_embedding()))
        return FeatureUnion(parts)

    def _classifier(self):  # type: ignore[no-untyped-def]
        from sklearn.linear_model import LogisticRegression

        return LogisticRegression(C=self.C, max_iter=3000, random_state=self.seed)

    def fit(self, lifted: Sequence[str], labels: Sequence[str]) -> MissionModel:
        import scipy.sparse

        lifted, labels = list(lifted), list(labels)
        targets = [label.removesuffix(REVERSED) for label in labels] if self.factored else labels
        self.features_ = self._features(self.embeddings, _cue_features)
        features = self.features_.fit_transform(lifted)
        self.classifier_ = self._classifier().fit(features, targets)
        self.classes_ = tuple(str(c) for c in self.classifier_.classes_)
        if self.factored:
            self.ordered_ = tuple(sorted({t for t in targets if _order_matters(t)}))
            rows = [i for i, (text, target) in enumerate(zip(lifted, targets))
                    if _order_matters(target) and len(set(PLACEHOLDER.findall(text))) >= 2]
            which = scipy.sparse.csr_matrix(
                ([1.0] * len(rows), (range(len(rows)), [self.ordered_.index(targets[i]) for i in rows])),
                shape=(len(rows), len(self.ordered_)))
            late = [labels[i].endswith(REVERSED) != (targets[i] in LATER_FIRST) for i in rows]
            self.order_ = self._classifier().fit(scipy.sparse.hstack([features[rows], which]).tocsr(), late)
        return self

    def _late(self, features, ordered: Sequence[str]) -> list[float]:  # type: ignore[no-untyped-def]
        """For each pattern of `ordered`, the order reader's probability that the place named first happens
        last: its linear score is the sentence's, plus the pattern's own weight."""
        width = features.shape[1]
        weights = self.order_.coef_[0]
        base = float((features @ weights[:width])[0]) + float(self.order_.intercept_[0])
        sign = 1.0 if self.order_.classes_[1] else -1.0
        return [float(1.0 / (1.0 + np.exp(-sign * (base + weights[width + self.ordered_.index(p)])))) for p in ordered]

    def probabilities(self, lifted: str) -> dict[str, float]:
        """Each reading's probability (pattern, and ":reversed" when the mission order is the reverse of the
        order of mention), over the readings that fit the sentence's places and count."""
        places = list(dict.fromkeys(PLACEHOLDER.findall(lifted)))
        features = self.features_.transform([lifted])
        readings = {c: float(p) for c, p in zip(self.classes_, self.classifier_.predict_proba(features)[0])}
        stated = stated_order(lifted)
        if stated is not None:  # "visit ph0 before ph1" asks for both places, in this order
            readings = {c: p for c, p in readings.items() if c not in ASKS_FOR_ONE}
        if self.factored and len(places) >= 2:
            ordered = [c for c in self.ordered_ if readings.get(c, 0.0) > 1e-4]
            lateness = (self._late(features, ordered) if stated is None
                        else [float(stated[0] != f"ph{places[0]}")] * len(ordered))
            trigger = stated_trigger(lifted)
            if trigger is not None:  # "go to ph0 whenever you have been to ph1": the condition's place triggers
                lateness = [float(trigger != f"p{places[0]}") if p in TRIGGERED else late
                            for p, late in zip(ordered, lateness)]
            for pattern, p_late in zip(ordered, lateness):
                p_reversed = p_late if pattern not in LATER_FIRST else 1.0 - p_late
                readings[pattern + REVERSED] = readings[pattern] * p_reversed
                readings[pattern] *= 1.0 - p_reversed
        fitting = {c: p for c, p in readings.items() if _fits(c, len(places), lifted)}
        total = sum(fitting.values())
        return {c: p / total for c, p in fitting.items()} if total > 0 else {}

    def read(self, lifted: str, probabilities: dict[str, float] | None = None) -> MissionReading | None:
        """The most probable reading that fits the sentence, whatever its probability; None when that is
        "other" (no single pattern) or nothing fits. `probabilities`: the sentence's, when already known."""
        probabilities = self.probabilities(lifted) if probabilities is None else probabilities
        ranked = sorted(probabilities.items(), key=lambda item: -item[1])
        if not ranked:
            return None
        best, probability = ranked[0]
        if best == OTHER:
            return None
        pattern = best.removesuffix(REVERSED)
        places = [f"p{i}" for i in dict.fromkeys(PLACEHOLDER.findall(lifted))]
        stated = stated_order(lifted) if pattern in ORDERS_BY_BEFORE else None
        if stated is not None:
            places = [f"p{i[2:]}" for i in stated]
        elif best.endswith(REVERSED):
            places.reverse()
        count = read_count(lifted, pattern) if patterns.PATTERNS[pattern].kind == "count" else None
        return MissionReading(pattern, tuple(places), count, probability)

    def predict(self, lifted: str) -> MissionReading | None:
        """The best reading when its probability reaches `min_probability`, else None."""
        reading = self.read(lifted)
        return reading if reading is not None and reading.probability >= self.min_probability else None


def _order_matters(pattern: str) -> bool:
    return pattern != OTHER and pattern not in ORDER_FREE and patterns.PATTERNS[pattern].kind != "count"


def _fits(label: str, place_count: int, lifted: str) -> bool:
    if label == OTHER:
        return True
    pattern = patterns.PATTERNS[label.removesuffix(REVERSED)]
    if label.endswith(REVERSED) and place_count < 2:
        return False
    if pattern.name in SAID_IN_TIME and not says_when(lifted):
        return False
    if pattern.name in ("visit", "patrolling") and says_order(lifted):
        return False  # "drop by ph0 and then ph1" is no visit in any order
    if pattern.name in ("prompt_reaction", "bound_delay") and not says_at_once(lifted):
        return False  # "stop at ph0, followed by ph1" is a sequence, no prompt reaction
    if pattern.name == "upper_restricted_avoidance" and not says_a_bound(lifted):
        return False  # "stop at ph0 twice" is no "at most twice"
    if pattern.name in ASKS_FOR_ONE and says_every_place(lifted):
        return False  # "do not go to ph0 until ph1, and make sure you go to both" is an ordered visit
    if pattern.kind == "pair":
        return place_count == 2
    if pattern.kind == "count":
        return place_count == 1 and read_count(lifted, pattern.name) is not None
    return place_count >= 1


def accuracy(model: MissionModel, lifted: Sequence[str], labels: Sequence[str]) -> float:
    """Share of sentences whose best fitting reading has the right label."""
    hits = []
    for text, gold in zip(lifted, labels):
        reading = model.read(text)
        hits.append(reading is not None and label_of(reading, text) == gold)
    return float(np.mean(hits)) if hits else 0.0


def reading_label(pattern: str, places: Sequence[str]) -> str | None:
    """The class of a reading over lifted atoms ("p1", "p0") in mission order, as `label` names it."""
    return label(pattern, ["ph" + place[1:] for place in places])


def label_of(reading: MissionReading, lifted: str) -> str:
    first = list(dict.fromkeys(PLACEHOLDER.findall(lifted)))
    reversed_order = len(first) > 1 and reading.places[0] != f"p{first[0]}"
    return reading.pattern + (REVERSED if reversed_order else "")
