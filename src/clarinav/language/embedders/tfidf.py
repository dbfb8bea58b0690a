"""TF-IDF sentence vectors (word 1-2 grams + character 2-5 grams): the fallback when no model is available.

It has to be fitted on the training texts, so it is the one embedder with a `fit` step; its `name`
carries a hash of the fitted vocabulary so that caches never mix two different fits.
"""

from __future__ import annotations

import hashlib
from collections.abc import Sequence
from typing import Any

import numpy as np

from clarinav.language.embedders.base import l2_normalise


class TfidfEmbedder:
    """Word and character n-gram TF-IDF, concatenated and L2-normalised; dense so it fits the Embedder API."""

    def __init__(self, max_word_features: int = 3000, max_char_features: int = 5000) -> None:
        self.max_word_features = max_word_features
        self.max_char_features = max_char_features
        self.name = "tfidf (not fitted)"
        self.dim = 0
        self.union_ = None

    def fit(self, texts: Sequence[str]) -> TfidfEmbedder:
        from sklearn.feature_extraction.text import TfidfVectorizer
        from sklearn.pipeline import FeatureUnion

        union = FeatureUnion([
            ("words", TfidfVectorizer(analyzer="word", ngram_range=(1, 2), sublinear_tf=True, min_df=1,
                                      max_features=self.max_word_features, token_pattern=r"(?u)\b\w+\b")),
            ("chars", TfidfVectorizer(analyzer="char_wb", ngram_range=(2, 5), sublinear_tf=True, min_df=2,
                                      max_features=self.max_char_features)),
        ])
        union.fit(list(texts))
        vocabulary = [sorted(v.vocabulary_) for _, v in union.transformer_list]
        digest = hashlib.sha256(repr(vocabulary).encode()).hexdigest()[:12]
        self.union_ = union
        self.dim = sum(len(v) for v in vocabulary)
        self.name = f"tfidf-{digest}"
        return self

    def embed(self, texts: Sequence[str]) -> np.ndarray:
        texts = list(texts)
        if not texts:
            return np.zeros((0, self.dim), dtype=np.float32)
        return l2_normalise(self.embed_sparse(texts).toarray())

    def embed_sparse(self, texts: Sequence[str]) -> Any:
        """The same vectors as a SciPy CSR matrix: much faster for forests on thousands of n-grams."""
        from sklearn.preprocessing import normalize

        if self.union_ is None:
            raise RuntimeError("TfidfEmbedder.embed called before fit")
        return normalize(self.union_.transform(list(texts)).astype(np.float32))
