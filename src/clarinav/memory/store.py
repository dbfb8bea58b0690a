"""`PreferenceStore`: the interface both backends share, with the input checks done once, here.

Backends (SQLite, PostgreSQL) implement five primitives on already validated, normalised arguments; this
class owns the rules: keys are normalised on write and again on read, where a key is also found under the
spelling an earlier version of the rule stored it in (the British "favourite room"), so stored keys keep
matching without a migration; a preference is scoped by (user, world, key) and a lookup never falls back
to another user or another world. Calls are serialised by a lock, so one store may be
shared by the threads of one process; processes share the database, never a store object.
"""

from __future__ import annotations

import builtins
import re
import threading
import unicodedata
from abc import ABC, abstractmethod
from collections.abc import Iterator, Sequence
from contextlib import contextmanager
from dataclasses import replace
from types import TracebackType
from typing import Self

from clarinav.errors import InputError
from clarinav.memory.errors import StoreError
from clarinav.memory.keys import normalise_key, stored_spellings
from clarinav.memory.model import Preference

MAX_NAME_LENGTH = 256
MAX_UTTERANCE_LENGTH = 10_000
REGION_ID = re.compile(r"^[a-z][a-z0-9_]*$")
"""The world model's rule for region ids (`world.model.REGION_ID`), repeated: `memory` sits below `world`."""


class PreferenceStore(ABC):
    """Per-user preferences that outlive the process, scoped by (user, world, key)."""

    backend: str
    """"sqlite" or "postgresql"."""

    def __init__(self, location: str, driver_errors: tuple[type[Exception], ...]) -> None:
        self.location = location
        """Where the data lives (a file path or a URL without its password), for messages."""
        self._driver_errors = driver_errors
        self._lock = threading.Lock()
        self._closed = False

    def get(self, user: str, key: str, world: str) -> Preference | None:
        """The user's preference for `key` in `world`, or None (never another world's or user's)."""
        user, world, key = _check_name(user, "user id"), _check_name(world, "world name"), normalise_key(key)
        with self._session():
            found = [p for spelling in stored_spellings(key) if (p := self._fetch(user, world, spelling))]
        return replace(max(found, key=lambda p: p.updated_at), key=key) if found else None

    def set(self, user: str, key: str, regions: Sequence[str], world: str, utterance: str = "") -> Preference:
        """Remember (or replace) the user's preference for `key` in `world`; committed when this returns."""
        user, world, key = _check_name(user, "user id"), _check_name(world, "world name"), normalise_key(key)
        checked_regions = _check_regions(regions)
        checked_utterance = _check_utterance(utterance)
        with self._session():
            saved = self._upsert(user, world, key, checked_regions, checked_utterance)
            for earlier in stored_spellings(key)[1:]:  # the same key as the earlier rule stored it, now replaced
                self._delete(user, world, earlier)
            return saved

    def forget(self, user: str, key: str | None = None, world: str | None = None) -> int:
        """Remove the user's preferences, narrowed to `key` and/or `world` when given; returns how many."""
        user = _check_name(user, "user id")
        checked_world = None if world is None else _check_name(world, "world name")
        checked_key = None if key is None else normalise_key(key)
        spellings = [None] if checked_key is None else stored_spellings(checked_key)
        with self._session():
            return sum(self._delete(user, checked_world, spelling) for spelling in spellings)

    def list(self, user: str, world: str | None = None) -> builtins.list[Preference]:
        """The user's preferences (in `world` only, when given), ordered by world then key."""
        user = _check_name(user, "user id")
        checked_world = None if world is None else _check_name(world, "world name")
        with self._session():
            stored = self._select(user, checked_world)
        newest: dict[tuple[str, str], Preference] = {}  # per key the newest row, on a tie the current spelling
        for preference in sorted(stored, key=lambda p: (p.updated_at, _read_key(p.key) == p.key)):
            key = _read_key(preference.key)
            newest[(preference.world, key)] = replace(preference, key=key)
        return [newest[world_key] for world_key in sorted(newest)]

    def close(self) -> None:
        """Release the connection; further calls raise StoreError. Closing twice is harmless."""
        with self._lock:
            if not self._closed:
                self._closed = True
                self._disconnect()

    def __enter__(self) -> Self:
        return self

    def __exit__(self, exc_type: type[BaseException] | None, exc: BaseException | None,
                 traceback: TracebackType | None) -> None:
        self.close()

    def __repr__(self) -> str:
        return f"<{type(self).__name__} {self.location}{' closed' if self._closed else ''}>"

    @contextmanager
    def _session(self) -> Iterator[None]:
        with self._lock:
            if self._closed:
                raise StoreError(f"memory store {self.location} is closed")
            try:
                yield
            except self._driver_errors as exc:
                raise StoreError(f"memory store {self.location}: {_one_line(exc)}") from exc

    @abstractmethod
    def _fetch(self, user: str, world: str, key: str) -> Preference | None: ...

    @abstractmethod
    def _upsert(self, user: str, world: str, key: str, regions: tuple[str, ...], utterance: str) -> Preference:
        ...

    @abstractmethod
    def _delete(self, user: str, world: str | None, key: str | None) -> int: ...

    @abstractmethod
    def _select(self, user: str, world: str | None) -> builtins.list[Preference]: ...

    @abstractmethod
    def _disconnect(self) -> None: ...


def _read_key(stored: str) -> str:
    """A key as stored, in the current rule's form ("favourite room" from an earlier version -> "favorite room")."""
    try:
        return normalise_key(stored)
    except InputError:
        return stored


def _one_line(exc: BaseException) -> str:
    return " ".join(str(exc).split()) or type(exc).__name__


def _check_name(value: object, what: str) -> str:
    """User ids and world names are opaque, but must be printable and unambiguous: no padding, no controls."""
    if not isinstance(value, str) or not value:
        raise InputError(f"{what} must be non-empty text, got {value!r}")
    if value != value.strip() or len(value) > MAX_NAME_LENGTH:
        raise InputError(f"{what} {value!r} must have no surrounding spaces and at most {MAX_NAME_LENGTH} "
                         "characters")
    if any(unicodedata.category(char).startswith("C") for char in value):
        raise InputError(f"{what} {value!r} contains control characters")
    return value


def _check_regions(regions: object) -> tuple[str, ...]:
    if isinstance(regions, str) or not isinstance(regions, Sequence):
        raise InputError(f"regions must be a list of region ids, got {regions!r}")
    for region in regions:
        if not isinstance(region, str) or not REGION_ID.fullmatch(region):
            raise InputError(f"invalid region id {region!r}: ids are lower-case letters, digits and '_', "
                             "starting with a letter")
    if not regions:
        raise InputError("a preference needs at least one region id")
    return tuple(dict.fromkeys(regions))


def _check_utterance(utterance: object) -> str:
    if not isinstance(utterance, str):
        raise InputError(f"utterance must be text, got {type(utterance).__name__}")
    if len(utterance) > MAX_UTTERANCE_LENGTH:
        raise InputError(f"utterance is {len(utterance)} characters long; at most {MAX_UTTERANCE_LENGTH} are kept")
    return utterance
