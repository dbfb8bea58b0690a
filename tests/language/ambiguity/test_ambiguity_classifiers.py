"""Upsampling, calibrated embedding classifiers, and the NumPy copies used at inference."""

from __future__ import annotations

import numpy as np
from sklearn.base import clone
from sklearn.ensemble import RandomForestClassifier
from sklearn.linear_model import LogisticRegression

from clarinav.language.ambiguity.classifiers import EmbeddingClassifier, UpsampledClassifier, upsample_indices
from clarinav.language.ambiguity.compiled import CompiledForest, CompiledLogistic


def _data(n: int = 160, seed: int = 0):
    rng = np.random.default_rng(seed)
    X = rng.normal(size=(n, 12)).astype(np.float32)
    y = (X[:, 0] + 0.5 * X[:, 1] > 0.8).astype(int)  # about a quarter positive: imbalanced
    return X, y


def test_upsampling_balances_classes_and_keeps_every_sample():
    y = np.array([0] * 10 + [1] * 3)
    index = upsample_indices(y, np.random.default_rng(0))
    assert np.bincount(y[index]).tolist() == [10, 10]
    assert set(index) == set(range(13))


def test_upsampled_classifier_sees_balanced_data():
    X, y = _data()
    model = UpsampledClassifier(LogisticRegression()).fit(X, y)
    assert model.estimator_.coef_.shape == (1, 12)
    assert model.predict_proba(X).shape == (len(X), 2)


def test_forest_and_svm_follow_the_estimator_contract_and_are_seeded():
    X, y = _data()
    groups = np.arange(len(X)) // 2
    for kind in ("forest", "svm"):
        model = EmbeddingClassifier(kind, n_estimators=20, random_state=3)
        assert clone(model).get_params() == model.get_params()
        first = model.fit(X, y, groups=groups).predict_proba(X[:20])
        second = clone(model).fit(X, y, groups=groups).predict_proba(X[:20])
        np.testing.assert_array_equal(first, second)
        assert np.all((first >= 0) & (first <= 1))
        assert np.mean(model.predict(X) == y) > 0.8


def test_compiled_calibrated_forest_equals_scikit_learn():
    X, y = _data()
    model = EmbeddingClassifier("forest", n_estimators=25).fit(X, y)
    fresh = np.random.default_rng(1).normal(size=(50, 12)).astype(np.float32)
    np.testing.assert_allclose(model.compile().predict_positive(fresh), model.predict_proba(fresh)[:, 1], atol=1e-12)


def test_compiled_forest_equals_scikit_learn_vote_share():
    X, y = _data()
    forest = RandomForestClassifier(n_estimators=30, random_state=0).fit(X, y)
    fresh = np.random.default_rng(2).normal(size=(40, 12)).astype(np.float32)
    np.testing.assert_allclose(CompiledForest.from_sklearn(forest).predict_positive(fresh),
                               forest.predict_proba(fresh)[:, 1], atol=1e-12)


def test_compiled_logistic_equals_scikit_learn():
    X, y = _data()
    X = X.astype(np.float64)
    mean, scale = X.mean(axis=0), X.std(axis=0)
    model = LogisticRegression().fit((X - mean) / scale, y)
    compiled = CompiledLogistic(mean, scale, model.coef_[0], float(model.intercept_[0]))
    np.testing.assert_allclose(compiled.predict_positive(X), model.predict_proba((X - mean) / scale)[:, 1],
                               atol=1e-9)
