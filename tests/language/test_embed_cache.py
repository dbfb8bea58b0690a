"""The persistent embedding cache: hits, misses, isolation by embedder name, concurrent writers."""

from __future__ import annotations

import multiprocessing
from pathlib import Path

import numpy as np
import pytest

from clarinav.language.embedders import CachedEmbedder, EmbeddingCache, get_embedder, l2_normalise
from clarinav.language.embedders.cache import CACHE_ENV, cache_dir


class CountingEmbedder:
    """Deterministic vectors from a text's bytes; records every text it is asked to embed."""

    def __init__(self, name: str = "counting", dim: int = 8) -> None:
        self.name = name
        self.dim = dim
        self.seen: list[str] = []

    def embed(self, texts):
        self.seen.extend(texts)
        rows = [np.random.default_rng(list(t.encode()) or [0]).normal(size=self.dim) for t in texts]
        return l2_normalise(np.array(rows).reshape(len(texts), self.dim))


def test_second_call_is_served_from_disk(tmp_path):
    inner = CountingEmbedder()
    first = CachedEmbedder(inner, EmbeddingCache(tmp_path / "e.sqlite3")).embed(["a", "b", "a"])
    again = CachedEmbedder(inner, EmbeddingCache(tmp_path / "e.sqlite3")).embed(["b", "a", "c"])
    assert inner.seen == ["a", "b", "c"]
    np.testing.assert_array_equal(first[1], again[0])
    np.testing.assert_array_equal(first[0], first[2])


def test_entries_are_separated_by_embedder_name(tmp_path):
    cache = EmbeddingCache(tmp_path / "e.sqlite3")
    one, two = CountingEmbedder("one"), CountingEmbedder("two", dim=4)
    CachedEmbedder(one, cache).embed(["same text"])
    assert CachedEmbedder(two, cache).embed(["same text"]).shape == (1, 4)
    assert two.seen == ["same text"]


def _write_many(path: str, offset: int) -> None:
    embedder = CachedEmbedder(CountingEmbedder(), EmbeddingCache(Path(path)))
    for i in range(20):
        embedder.embed([f"text {offset + i}", "shared"])


def test_concurrent_processes_share_one_cache(tmp_path):
    path = str(tmp_path / "e.sqlite3")
    context = multiprocessing.get_context("spawn")
    workers = [context.Process(target=_write_many, args=(path, k * 100)) for k in range(2)]
    for worker in workers:
        worker.start()
    for worker in workers:
        worker.join(60)
    assert [w.exitcode for w in workers] == [0, 0]
    inner = CountingEmbedder()
    CachedEmbedder(inner, EmbeddingCache(Path(path))).embed(["text 0", "text 119", "shared"])
    assert inner.seen == []


def test_cache_dir_honours_environment(tmp_path, monkeypatch):
    monkeypatch.setenv(CACHE_ENV, str(tmp_path / "c"))
    assert cache_dir() == tmp_path / "c"
    assert (tmp_path / "c").is_dir()


def test_unknown_embedder_is_an_input_error():
    from clarinav.errors import InputError

    with pytest.raises(InputError, match="unknown embedder"):
        get_embedder("word2vec")
