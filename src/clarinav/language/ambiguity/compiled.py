"""NumPy-only inference for the fitted models, so that `clarinav analyze` never imports scikit-learn.

Training uses scikit-learn (RandomForestClassifier, CalibratedClassifierCV, LogisticRegression), but
importing it costs 1.3-1.7 s on this machine, most of the 2 s cold-start budget of `analyze`. A fitted
forest is only arrays (per node: feature, threshold, children, class fractions), a sigmoid calibrator two
numbers and a logistic model a weight vector, so they are copied out once after training and evaluated
here. Tests check these predictions equal scikit-learn's own.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np


def _expit(x: np.ndarray) -> np.ndarray:
    return 1.0 / (1.0 + np.exp(-x))


@dataclass(frozen=True)
class CompiledForest:
    """All trees of a binary random forest flattened into one node table; leaves point at themselves."""

    feature: np.ndarray  # (nodes,) int
    threshold: np.ndarray  # (nodes,) float64
    left: np.ndarray  # (nodes,) int
    right: np.ndarray  # (nodes,) int
    positive: np.ndarray  # (nodes,) float64, fraction of the positive class at the node
    roots: np.ndarray  # (trees,) int
    depth: int

    @classmethod
    def from_sklearn(cls, forest: Any, positive_index: int = 1) -> CompiledForest:
        features, thresholds, lefts, rights, positives, roots = [], [], [], [], [], []
        offset, depth = 0, 0
        for tree in forest.estimators_:
            t = tree.tree_
            n = t.node_count
            is_leaf = t.children_left == -1
            own = np.arange(n) + offset
            lefts.append(np.where(is_leaf, own, t.children_left + offset))
            rights.append(np.where(is_leaf, own, t.children_right + offset))
            features.append(np.where(is_leaf, 0, t.feature))
            thresholds.append(np.where(is_leaf, np.inf, t.threshold))
            values = t.value[:, 0, :]
            positives.append(values[:, positive_index] / np.maximum(values.sum(axis=1), 1e-300))
            roots.append(offset)
            offset += n
            depth = max(depth, int(t.max_depth))
        return cls(np.concatenate(features).astype(np.int64), np.concatenate(thresholds),
                   np.concatenate(lefts).astype(np.int64), np.concatenate(rights).astype(np.int64),
                   np.concatenate(positives), np.asarray(roots, dtype=np.int64), depth)

    def predict_positive(self, X: np.ndarray) -> np.ndarray:
        """Mean over trees of the leaf's positive-class fraction, as RandomForestClassifier.predict_proba."""
        X = np.asarray(X, dtype=np.float32)
        rows = np.arange(len(X))[:, None]
        node = np.broadcast_to(self.roots, (len(X), len(self.roots))).copy()
        for _ in range(self.depth):
            go_left = X[rows, self.feature[node]] <= self.threshold[node]
            node = np.where(go_left, self.left[node], self.right[node])
        return self.positive[node].mean(axis=1)


@dataclass(frozen=True)
class SigmoidCalibratedForest:
    """A forest followed by Platt scaling, as CalibratedClassifierCV(method="sigmoid", ensemble=False)."""

    forest: CompiledForest
    a: float
    b: float

    def predict_positive(self, X: np.ndarray) -> np.ndarray:
        return _expit(-(self.a * self.forest.predict_positive(X) + self.b))


@dataclass(frozen=True)
class CompiledLogistic:
    """Standardise, then a logistic model: the stacker that joins text and map evidence."""

    mean: np.ndarray
    scale: np.ndarray
    coef: np.ndarray
    intercept: float

    def predict_positive(self, X: np.ndarray) -> np.ndarray:
        z = (np.asarray(X, dtype=np.float64) - self.mean) / self.scale
        return _expit(z @ self.coef + self.intercept)
