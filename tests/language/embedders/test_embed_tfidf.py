from __future__ import annotations

import numpy as np
import pytest

from clarinav.language.embedders.tfidf import TfidfEmbedder

TEXTS = ["go to the red room", "visit the blue room then the green room", "avoid the kitchen",
         "go to the room", "head to the meeting room", "go to the red room and avoid the hall"]


def test_fitted_vectors_are_unit_length_and_similar_texts_are_close():
    embedder = TfidfEmbedder().fit(TEXTS)
    vectors = embedder.embed(["go to the red room", "go to red room", "avoid the kitchen"])
    assert vectors.shape == (3, embedder.dim)
    np.testing.assert_allclose(np.linalg.norm(vectors, axis=1), 1.0, atol=1e-5)
    assert vectors[0] @ vectors[1] > vectors[0] @ vectors[2]


def test_name_depends_on_the_fit_and_unfitted_use_fails():
    assert TfidfEmbedder().fit(TEXTS).name == TfidfEmbedder().fit(TEXTS).name
    assert TfidfEmbedder().fit(TEXTS).name != TfidfEmbedder().fit(TEXTS[:3]).name
    with pytest.raises(RuntimeError):
        TfidfEmbedder().embed(["x"])


def test_text_with_no_known_ngram_gives_a_zero_row_not_nan():
    vectors = TfidfEmbedder().fit(TEXTS).embed(["", "zzzz qqqq"])
    assert np.all(np.isfinite(vectors))
