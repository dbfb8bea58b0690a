"""A persistent embedding cache shared by every clarinav process on the machine.

Embedding the public datasets with MiniLM takes about a minute on a laptop CPU and costs money with
OpenAI, so vectors are stored once per (embedder name, text hash). SQLite is the store because it already
gives what a hand-rolled file cache would have to reimplement: atomic commits (a crash never leaves half
a vector), and safe concurrent readers and writers across processes (WAL journal plus a busy timeout).
A SQLite connection must not be used by two threads at once, so each thread gets its own connection
(threading.local); WAL lets those readers run side by side, and the busy timeout orders their writes.
"""

from __future__ import annotations

import hashlib
import os
import sqlite3
import threading
import time
from collections.abc import Sequence
from pathlib import Path

import numpy as np

from clarinav.language.embedders.base import Embedder
from clarinav.timing import phase

CACHE_ENV = "CLARINAV_CACHE_DIR"


def cache_dir() -> Path:
    """clarinav's user cache directory (platformdirs), or $CLARINAV_CACHE_DIR when set (tests, CI)."""
    override = os.environ.get(CACHE_ENV)
    if override:
        path = Path(override)
    else:
        import platformdirs

        path = Path(platformdirs.user_cache_dir("clarinav", appauthor=False))
    path.mkdir(parents=True, exist_ok=True)
    return path


def text_key(text: str) -> str:
    return hashlib.sha256(text.encode("utf-8", errors="surrogatepass")).hexdigest()


class EmbeddingCache:
    """Vectors keyed by (embedder name, sha256 of the text) in one SQLite file; usable from any thread."""

    def __init__(self, path: Path | None = None) -> None:
        self.path = path or cache_dir() / "embeddings.sqlite3"
        self._local = threading.local()
        self._opened: list[sqlite3.Connection] = []
        self._opened_lock = threading.Lock()

    def _connect(self) -> sqlite3.Connection:
        """This thread's connection, opened on first use. check_same_thread=False only so that `close`
        (called from whichever thread shuts down) can close them all; each is used by its own thread."""
        connection: sqlite3.Connection | None = getattr(self._local, "connection", None)
        if connection is None:
            # Switching a new file to WAL takes an exclusive lock that SQLite's busy timeout does not wait
            # for, so this process's threads set up one at a time, and another process's set-up is retried.
            with self._opened_lock:
                connection = self._open_with_retries()
                self._opened.append(connection)
            self._local.connection = connection
        return connection

    def _open_with_retries(self, attempts: int = 50) -> sqlite3.Connection:
        for attempt in range(1, attempts):
            try:
                return self._open()
            except sqlite3.OperationalError as error:
                if "locked" not in str(error):
                    raise
                time.sleep(0.02 * attempt)
        return self._open()

    def _open(self) -> sqlite3.Connection:
        connection = sqlite3.connect(self.path, timeout=30.0, check_same_thread=False)
        try:
            connection.execute("PRAGMA journal_mode=WAL")
            # A cache may lose its last writes on power loss, never its consistency: no fsync per commit.
            connection.execute("PRAGMA synchronous=NORMAL")
            connection.execute("CREATE TABLE IF NOT EXISTS vectors (embedder TEXT NOT NULL, key TEXT NOT NULL, "
                               "vector BLOB NOT NULL, PRIMARY KEY (embedder, key))")
            connection.commit()
        except sqlite3.OperationalError:
            connection.close()
            raise
        return connection

    def get_many(self, embedder: str, keys: Sequence[str], dim: int) -> dict[str, np.ndarray]:
        found: dict[str, np.ndarray] = {}
        connection = self._connect()
        unique = list(dict.fromkeys(keys))
        for start in range(0, len(unique), 500):
            chunk = unique[start:start + 500]
            marks = ",".join("?" * len(chunk))
            rows = connection.execute(f"SELECT key, vector FROM vectors WHERE embedder = ? AND key IN ({marks})",
                                      [embedder, *chunk])
            for key, blob in rows:
                vector = np.frombuffer(blob, dtype=np.float32)
                if vector.shape == (dim,):
                    found[key] = vector
        return found

    def put_many(self, embedder: str, items: dict[str, np.ndarray]) -> None:
        if not items:
            return
        connection = self._connect()
        with connection:
            connection.executemany("INSERT OR REPLACE INTO vectors (embedder, key, vector) VALUES (?, ?, ?)",
                                   [(embedder, key, np.asarray(v, dtype=np.float32).tobytes())
                                    for key, v in items.items()])

    def close(self) -> None:
        """Close every thread's connection; a thread that uses the cache afterwards opens a new one."""
        with self._opened_lock:
            opened, self._opened = self._opened, []
        for connection in opened:
            connection.close()
        self._local = threading.local()


class CachedEmbedder:
    """Wraps an embedder: texts seen before (by any process) are read from the cache, the rest embedded once."""

    def __init__(self, inner: Embedder, cache: EmbeddingCache | None = None) -> None:
        self.inner = inner
        self.cache = cache or EmbeddingCache()
        self.name = inner.name

    @property
    def dim(self) -> int:
        return self.inner.dim

    def embed(self, texts: Sequence[str]) -> np.ndarray:
        texts = list(texts)
        keys = [text_key(text) for text in texts]
        with phase("embed.cache"):
            found = self.cache.get_many(self.name, keys, self.dim)
        missing = list(dict.fromkeys(k for k in keys if k not in found))
        if missing:
            text_of = dict(zip(keys, texts))
            vectors = self.inner.embed([text_of[k] for k in missing])
            fresh = dict(zip(missing, vectors))
            with phase("embed.cache"):
                self.cache.put_many(self.name, fresh)
            found.update(fresh)
        if not texts:
            return np.zeros((0, self.dim), dtype=np.float32)
        return np.stack([found[k] for k in keys]).astype(np.float32, copy=False)
