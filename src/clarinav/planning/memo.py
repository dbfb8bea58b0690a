"""Results of pure functions of a world, remembered per world and bounded: the least recently used go first.

A `World` is immutable, so anything computed from it and a hashable key (the entry graph for a start,
the convex restriction of a route) can be reused by every later plan on that world; a server answers
many users on the same few maps. Entries live as long as their world (weak keys), the bound is read
at each call (a module constant callers and tests may change), and computing happens outside the lock,
so a slow computation never blocks a plan on another world (two threads may compute the same entry
once each; both get an equal value).
"""

from __future__ import annotations

import threading
import weakref
from collections import OrderedDict
from collections.abc import Callable, Hashable
from typing import Generic, TypeVar

from clarinav.world import World

Value = TypeVar("Value")


class WorldMemo(Generic[Value]):
    """Per world, the `size()` most recently used results, by key."""

    def __init__(self, size: Callable[[], int]) -> None:
        self._size = size
        self._entries: weakref.WeakKeyDictionary[World, OrderedDict[Hashable, Value]] = weakref.WeakKeyDictionary()
        self._lock = threading.Lock()

    def get(self, world: World, key: Hashable, compute: Callable[[], Value]) -> Value:
        """The remembered result for (`world`, `key`), else `compute()`'s, remembered."""
        with self._lock:
            remembered = self._entries.setdefault(world, OrderedDict())
            if key in remembered:
                remembered.move_to_end(key)
                return remembered[key]
        value = compute()
        with self._lock:
            remembered[key] = value
            while len(remembered) > max(self._size(), 0):
                remembered.popitem(last=False)
        return value

    def keys(self, world: World) -> list[Hashable]:
        """The keys remembered for `world`, least recently used first."""
        with self._lock:
            return list(self._entries.get(world, ()))

    def clear(self) -> None:
        with self._lock:
            self._entries.clear()
