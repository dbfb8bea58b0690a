"""The persistent embedding cache: hits, misses, isolation by embedder name, concurrent processes and threads."""

from __future__ import annotations

import multiprocessing
import threading
from concurrent.futures import ThreadPoolExecutor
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


def test_threads_share_one_cache_object(tmp_path):
    """Server dialog turns run on a thread pool with one shared embedder: every thread reads and writes."""
    cache = EmbeddingCache(tmp_path / "e.sqlite3")
    embedder = CachedEmbedder(CountingEmbedder(), cache)
    threads = 6
    start = threading.Barrier(threads)

    def work(k: int) -> list[np.ndarray]:
        start.wait(10)
        return [embedder.embed([f"text {k} {i}", "shared", f"text {(k + 1) % threads} {i}"]) for i in range(15)]

    with ThreadPoolExecutor(threads) as pool:
        results = list(pool.map(work, range(threads)))
    reference = CachedEmbedder(CountingEmbedder(), EmbeddingCache(tmp_path / "other.sqlite3"))
    for k, batches in enumerate(results):
        for i, vectors in enumerate(batches):
            np.testing.assert_array_equal(vectors, reference.embed([f"text {k} {i}", "shared",
                                                                    f"text {(k + 1) % threads} {i}"]))
    cache.close()
    fresh = CountingEmbedder()
    CachedEmbedder(fresh, EmbeddingCache(tmp_path / "e.sqlite3")).embed(["shared", "text 0 14", "text 5 0"])
    assert fresh.seen == []


def test_close_closes_every_threads_connection_and_cache_reopens(tmp_path):
    cache = EmbeddingCache(tmp_path / "e.sqlite3")
    embedder = CachedEmbedder(CountingEmbedder(), cache)
    with ThreadPoolExecutor(2) as pool:
        list(pool.map(lambda t: embedder.embed([t]), ["a", "b"]))
    cache.close()
    inner = CountingEmbedder()
    assert CachedEmbedder(inner, cache).embed(["a", "b"]).shape == (2, 8)
    assert inner.seen == []


def test_cache_dir_honours_environment(tmp_path, monkeypatch):
    monkeypatch.setenv(CACHE_ENV, str(tmp_path / "c"))
    assert cache_dir() == tmp_path / "c"
    assert (tmp_path / "c").is_dir()


def test_unknown_embedder_is_an_input_error():
    from clarinav.errors import InputError

    with pytest.raises(InputError, match="unknown embedder"):
        get_embedder("word2vec")
