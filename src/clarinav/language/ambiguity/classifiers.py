"""Text classifiers on sentence embeddings, as in the paper: a random forest (100 trees) or an SVM.

Both follow the scikit-learn estimator contract. The paper balanced its data by upsampling the minority
class; here upsampling happens inside each fit (`UpsampledClassifier`), so copies of a training sentence
never leak into the held-out folds that Platt scaling (CalibratedClassifierCV, sigmoid) is fitted on.
When `groups` are given those folds are grouped too, so paraphrases of one sentence never straddle them.
"""

from __future__ import annotations

from typing import Any

import numpy as np
from sklearn.base import BaseEstimator, ClassifierMixin, clone
from sklearn.calibration import CalibratedClassifierCV
from sklearn.ensemble import RandomForestClassifier
from sklearn.model_selection import StratifiedGroupKFold, StratifiedKFold
from sklearn.svm import SVC
from sklearn.utils import check_array
from sklearn.utils.metaestimators import available_if

from clarinav.language.ambiguity.compiled import CompiledForest, SigmoidCalibratedForest


def upsample_indices(y: np.ndarray, rng: np.random.Generator) -> np.ndarray:
    """Indices that repeat every minority-class sample (with replacement) up to the majority count."""
    y = np.asarray(y)
    classes, counts = np.unique(y, return_counts=True)
    target = counts.max()
    parts = []
    for label, count in zip(classes, counts):
        members = np.flatnonzero(y == label)
        extra = rng.choice(members, size=target - count, replace=True) if count < target else members[:0]
        parts.append(np.concatenate([members, extra]))
    return np.sort(np.concatenate(parts))


def _base_has(method: str):
    return lambda self: hasattr(self.estimator_ if hasattr(self, "estimator_") else self.estimator, method)


class UpsampledClassifier(ClassifierMixin, BaseEstimator):
    """Fits a clone of `estimator` on data whose minority classes were upsampled to balance."""

    def __init__(self, estimator: Any, random_state: int = 0) -> None:
        self.estimator = estimator
        self.random_state = random_state

    def fit(self, X: np.ndarray, y: np.ndarray) -> UpsampledClassifier:
        index = upsample_indices(y, np.random.default_rng(self.random_state))
        X = check_array(X, accept_sparse="csr")
        self.estimator_ = clone(self.estimator).fit(X[index], np.asarray(y)[index])
        self.classes_ = self.estimator_.classes_
        return self

    def predict(self, X: np.ndarray) -> np.ndarray:
        return self.estimator_.predict(X)

    @available_if(_base_has("predict_proba"))
    def predict_proba(self, X: np.ndarray) -> np.ndarray:
        return self.estimator_.predict_proba(X)

    @available_if(_base_has("decision_function"))
    def decision_function(self, X: np.ndarray) -> np.ndarray:
        return self.estimator_.decision_function(X)


class EmbeddingClassifier(ClassifierMixin, BaseEstimator):
    """Binary classifier on embedding vectors: `kind` "forest" (paper: 100 trees) or "svm" (RBF kernel).

    Probabilities are Platt-calibrated on held-out folds; everything is seeded by `random_state`.
    """

    def __init__(self, kind: str = "forest", n_estimators: int = 100, C: float = 1.0, calibration_folds: int = 3,
                 random_state: int = 0, n_jobs: int = 1) -> None:
        self.kind = kind
        self.n_estimators = n_estimators
        self.C = C
        self.calibration_folds = calibration_folds
        self.random_state = random_state
        self.n_jobs = n_jobs

    def _base(self) -> Any:
        if self.kind == "forest":
            return RandomForestClassifier(n_estimators=self.n_estimators, random_state=self.random_state,
                                          n_jobs=self.n_jobs)
        if self.kind == "svm":
            return SVC(kernel="rbf", C=self.C, gamma="scale", random_state=self.random_state)
        raise ValueError(f"unknown classifier kind '{self.kind}' (forest or svm)")

    def fit(self, X: np.ndarray, y: np.ndarray, groups: np.ndarray | None = None) -> EmbeddingClassifier:
        X, y = check_array(X, accept_sparse="csr", dtype=np.float32), np.asarray(y)
        folds = min(self.calibration_folds, int(np.bincount(np.unique(y, return_inverse=True)[1]).min()))
        if folds < 2:
            raise ValueError("each class needs at least two examples to calibrate probabilities")
        if groups is None:
            splits = StratifiedKFold(folds, shuffle=True, random_state=self.random_state).split(X, y)
        else:
            splits = StratifiedGroupKFold(folds, shuffle=True, random_state=self.random_state).split(X, y, groups)
        self.model_ = CalibratedClassifierCV(UpsampledClassifier(self._base(), self.random_state),
                                             method="sigmoid", cv=list(splits), ensemble=False).fit(X, y)
        self.classes_ = self.model_.classes_
        return self

    def predict_proba(self, X: np.ndarray) -> np.ndarray:
        return self.model_.predict_proba(check_array(X, accept_sparse="csr", dtype=np.float32))

    def predict(self, X: np.ndarray) -> np.ndarray:
        return self.classes_[np.argmax(self.predict_proba(X), axis=1)]

    def compile(self) -> SigmoidCalibratedForest:
        """The fitted forest and its calibrator as NumPy arrays (no scikit-learn needed to predict)."""
        if self.kind != "forest":
            raise ValueError("only the random forest can be compiled")
        calibrated = self.model_.calibrated_classifiers_[0]
        forest = calibrated.estimator.estimator_
        positive = int(np.flatnonzero(forest.classes_ == self.classes_[1])[0])
        calibrator = calibrated.calibrators[0]
        return SigmoidCalibratedForest(CompiledForest.from_sklearn(forest, positive), float(calibrator.a_),
                                       float(calibrator.b_))
