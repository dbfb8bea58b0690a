"""Validated worlds kept on disk by content hash, so a large world is parsed and checked once per machine.

Parsing and validating a 5,000-region world takes seconds; every CLI run and every server process would
pay that again. The cache key is the SHA-256 of the text, its source name and the code of this package
(a change to the loader or the model makes old entries unreachable), so an entry is only ever the world
this code would build from that exact text. Entries are pickles that clarinav writes itself into its own
cache directory (the same trust as the trained models there; never data received from anyone), written
atomically (temporary file + rename, safe with concurrent processes) and pruned to the newest
`MAX_ENTRIES`. Small worlds are not cached: they load faster than a cache lookup pays for.
"""

from __future__ import annotations

import functools
import hashlib
import os
import pickle
from collections.abc import Callable
from pathlib import Path

from clarinav.files import write_pickle
from clarinav.world.model import World

CACHE_ENV = "CLARINAV_CACHE_DIR"
"""The same override as the other caches of clarinav (tests and CI point it at a temporary directory)."""
MIN_CHARS = 32_768
MAX_ENTRIES = 256
FORMAT = 1


def cache_directory() -> Path:
    """Where cached worlds live: $CLARINAV_CACHE_DIR/worlds, else the user cache directory's."""
    override = os.environ.get(CACHE_ENV)
    if override:
        return Path(override) / "worlds"
    import platformdirs

    return Path(platformdirs.user_cache_dir("clarinav", appauthor=False)) / "worlds"


@functools.cache
def code_fingerprint() -> str:
    """A hash of this package's source: entries written by other code are never read."""
    digest = hashlib.sha256(f"format {FORMAT}".encode())
    for path in sorted(Path(__file__).parent.glob("*.py")):
        digest.update(path.name.encode() + b"\0" + path.read_bytes())
    return digest.hexdigest()


def cached_world(text: str, source: str | None, default_name: str, build: Callable[[], World]) -> World:
    """The world `build()` makes from `text`, from the cache when this text was built before."""
    if len(text) < MIN_CHARS:
        return build()
    key = hashlib.sha256("\0".join((code_fingerprint(), source or "", default_name, text)).encode(
        "utf-8", errors="surrogatepass")).hexdigest()
    directory = cache_directory()
    path = directory / f"{key}.pickle"
    try:
        with path.open("rb") as stream:
            world = pickle.load(stream)
        if isinstance(world, World):
            os.utime(path)
            return world
    except (OSError, EOFError, pickle.UnpicklingError, AttributeError, ImportError, TypeError, ValueError):
        pass  # no entry, or an unreadable one: built again below
    world = build()
    _store(directory, path, world)
    return world


def _store(directory: Path, path: Path, world: World) -> None:
    """Write one entry atomically and prune the oldest; a cache that cannot be written is skipped."""
    try:
        directory.mkdir(mode=0o700, parents=True, exist_ok=True)
        write_pickle(path, world)
        entries = sorted(directory.glob("*.pickle"), key=lambda entry: entry.stat().st_mtime)
        for old in entries[:-MAX_ENTRIES]:
            old.unlink(missing_ok=True)
    except OSError:
        return
