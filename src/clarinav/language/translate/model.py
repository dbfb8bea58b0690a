"""A learned classifier from lifted sentences to lifted formula templates, for wording the grammar misses.

Public NL-to-LTL sets use few formula shapes once places are lifted (Drone: five), so classifying into
templates with a linear model over word and character n-grams (scikit-learn) is accurate, fast (well under
a millisecond per sentence) and needs no GPU; character n-grams absorb the typos crowd workers make.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from clarinav.language.text import normalise_text
from clarinav.language.translate.conventions import Conventions
from clarinav.language.translate.lifting import placeholders_needed
from clarinav.language.translate.roles import roles
from clarinav.ltl import Formula, to_spot


@dataclass(frozen=True)
class Prediction:
    template: Formula
    margin: float  # decision-score gap to the next template that fits; large means sure


class TemplateModel:
    """Linear SVM over TF-IDF word 1-3-grams and character 2-5-grams of the normalised lifted sentence.

    A scikit-learn style estimator: `C` and `seed` are its parameters; `fit` makes `pipeline_`, `templates_`
    (the formula of each class, in the SVM's order: the SVM labels a class by its Spot text), `needs_` (the
    placeholders each template needs) and `conventions_` (empty: the trainer teaches it each data set's
    conventions after fitting, `training.train_model`)."""

    def __init__(self, C: float = 0.5, seed: int = 0) -> None:
        self.C = C
        self.seed = seed

    def fit(self, lifted: Sequence[str], templates: Sequence[Formula]) -> TemplateModel:
        from sklearn.feature_extraction.text import TfidfVectorizer
        from sklearn.pipeline import FeatureUnion, make_pipeline
        from sklearn.svm import LinearSVC

        if len(set(templates)) < 2:
            raise ValueError("the template model needs examples of at least two formula shapes")
        features = FeatureUnion([
            ("words", TfidfVectorizer(ngram_range=(1, 3), token_pattern=r"[a-z0-9]+|[,.]", sublinear_tf=True)),
            ("chars", TfidfVectorizer(analyzer="char_wb", ngram_range=(2, 5), sublinear_tf=True, min_df=2)),
        ])
        by_label = {to_spot(t): t for t in templates}
        self.pipeline_ = make_pipeline(features, LinearSVC(C=self.C, random_state=self.seed))
        self.pipeline_.fit([normalise_text(t) for t in lifted], [to_spot(t) for t in templates])
        self.templates_ = tuple(by_label[str(c)] for c in self.pipeline_.classes_)
        self.needs_ = np.array([placeholders_needed(t) for t in self.templates_])
        self.conventions_ = Conventions()
        return self

    def predict(self, lifted: str, slot_count: int, avoided: frozenset[str] = frozenset()) -> Prediction | None:
        """The best template whose placeholders all occur in the sentence and that keeps out of every
        lifted atom in `avoided` (a place the sentence names right after an avoid word); None if none does."""
        features, svm = self.pipeline_[0], self.pipeline_[-1]
        scores = np.ravel(features.transform([normalise_text(lifted)]) @ svm.coef_.T + svm.intercept_)
        if len(self.templates_) == 2:
            scores = np.array([-scores[0], scores[0]])
        scores = np.where(self.needs_ <= slot_count, scores, -np.inf)
        if avoided:
            keeps_out = np.array([avoided <= {atom for atom, positive in roles(t) if not positive}
                                  for t in self.templates_])
            scores = np.where(keeps_out, scores, -np.inf)
        order = np.argsort(-scores)[:2]
        best = int(order[0])
        if not np.isfinite(scores[best]):
            return None
        runner_up = scores[order[1]] if len(order) > 1 and np.isfinite(scores[order[1]]) else scores[best] - 1.0
        return Prediction(self.templates_[best], float(scores[best] - runner_up))

