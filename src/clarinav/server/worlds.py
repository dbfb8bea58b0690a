"""Which maps the server offers: the YAML files of a directory, plus worlds users uploaded (in the database).

Uploaded worlds are shared by every user and every server process, and never replaced: a name that is
taken (by a file, an upload, or an upload since deleted) is a conflict, so a session's world cannot change
under it. An upload is parsed and validated once, within the loader's limits: its description, size and
content hash are stored beside the YAML, so listing worlds reads no YAML at all, and the validated world
is kept by content hash in this process and in the machine's world cache (`clarinav.world.cache`), so
another process opening it does not validate it again. Each user may keep a bounded number of uploads
(`UploadQuota`) and delete their own. The directory is looked at again at most every `RESCAN_S` seconds
(every request names a world, and listing and stating the files cost more than the rest of a short turn),
so a file added or edited there is served within that time.
"""

from __future__ import annotations

import hashlib
import logging
import re
import threading
import time
from collections import OrderedDict
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from clarinav.errors import InputError
from clarinav.server.database import ConflictError, ServerDatabase, WorldSummary, check_quota
from clarinav.world import World, load_world, world_from_yaml

log = logging.getLogger(__name__)

WORLD_NAME = re.compile(r"[A-Za-z0-9][A-Za-z0-9_.-]{0,63}", re.ASCII)
UPLOAD_SOURCE = "upload.yaml"
MAX_PAGE = 200
KEPT_UPLOADS = 32
RESCAN_S = 2.0
"""Validated uploads a process keeps in memory (the least recently used beyond this are dropped; the
machine's world cache still has them)."""


class UnknownWorldError(InputError):
    """No world of that name (the API answers 404)."""


class NotYourWorldError(InputError):
    """The world exists but the caller may not change it (the API answers 403)."""


@dataclass(frozen=True)
class UploadQuota:
    """How much one user may keep uploaded: worlds, and bytes of YAML in all of them."""

    worlds: int = 20
    bytes: int = 8 * 1024 * 1024


@dataclass(frozen=True)
class WorldInfo:
    name: str
    description: str
    source: str  # "file" or "upload"
    regions: int
    mine: bool = False

    def to_json(self) -> dict[str, Any]:
        return {"name": self.name, "description": self.description, "source": self.source,
                "regions": self.regions, "mine": self.mine}


@dataclass(frozen=True)
class WorldPage:
    worlds: list[WorldInfo]
    total: int
    offset: int

    def to_json(self) -> dict[str, Any]:
        following = self.offset + len(self.worlds)
        return {"worlds": [info.to_json() for info in self.worlds], "total": self.total, "offset": self.offset,
                "next_offset": following if following < self.total else None}


def check_world_name(name: str) -> str:
    """Names of uploads go in URLs: 1-64 letters, digits, '.', '_' or '-', starting with a letter or digit."""
    if not WORLD_NAME.fullmatch(name):
        raise InputError(f"world name {name[:80]!r} must be 1-64 letters, digits, '.', '_' or '-', starting with "
                         "a letter or digit")
    return name


def content_hash(text: str) -> str:
    return hashlib.sha256(text.encode("utf-8")).hexdigest()


class WorldCatalogue:
    """The worlds of `directory` (*.yaml, *.yml) and of the database's `worlds` table."""

    def __init__(self, directory: Path | None, database: ServerDatabase, quota: UploadQuota | None = None) -> None:
        self.directory = directory
        self.database = database
        self.quota = quota or UploadQuota()
        self._lock = threading.Lock()
        self._files: dict[Path, tuple[float, World | None]] = {}
        self._uploads: OrderedDict[str, World] = OrderedDict()   # content hash -> world, least recent first
        self._indexed = False
        self._scanned: tuple[float, dict[str, World]] | None = None

    def _file_worlds(self) -> dict[str, World]:
        """Name -> world for the directory's valid files, as of at most `RESCAN_S` seconds ago."""
        now = time.monotonic()
        with self._lock:
            scanned = self._scanned
        if scanned is not None and now - scanned[0] < RESCAN_S:
            return scanned[1]
        found = self._scan()
        with self._lock:
            self._scanned = (now, found)
        return found

    def _scan(self) -> dict[str, World]:
        """Name -> world for the directory's valid files (an invalid file is skipped, and logged once)."""
        if self.directory is None or not self.directory.is_dir():
            return {}
        found: dict[str, World] = {}
        for path in sorted([*self.directory.glob("*.yaml"), *self.directory.glob("*.yml")]):
            mtime = path.stat().st_mtime
            with self._lock:
                cached = self._files.get(path)
            if cached is None or cached[0] != mtime:
                try:
                    world: World | None = load_world(path)
                except InputError as error:
                    log.warning("skipping world file %s: %s", path, error)
                    world = None
                with self._lock:
                    self._files[path] = (mtime, world)
                cached = (mtime, world)
            if cached[1] is not None:
                found.setdefault(cached[1].name, cached[1])
        return found

    def file_names(self) -> list[str]:
        """The names of the directory's valid worlds, sorted."""
        return sorted(self._file_worlds())

    def list(self, offset: int = 0, limit: int = 100, user_id: str | None = None) -> WorldPage:
        """One page of the worlds: the directory's first, then the uploads, each by name."""
        if offset < 0 or not 0 < limit <= MAX_PAGE:
            raise InputError(f"offset must be >= 0 and limit 1-{MAX_PAGE}")
        self._index_old_uploads()
        files = [WorldInfo(name, world.description, "file", len(world.regions))
                 for name, world in sorted(self._file_worlds().items())]
        page = files[offset:offset + limit]
        room = limit - len(page)
        uploads, upload_total = self.database.world_summaries(
            max(0, offset - len(files)), max(room, 1), exclude=tuple(info.name for info in files))
        page += [self._upload_info(summary, user_id) for summary in uploads[:room]]
        return WorldPage(page, len(files) + upload_total, offset)

    @staticmethod
    def _upload_info(summary: WorldSummary, user_id: str | None) -> WorldInfo:
        return WorldInfo(summary.name, summary.description, "upload", summary.region_count,
                         mine=user_id is not None and summary.uploaded_by == user_id)

    def _index_old_uploads(self) -> None:
        """Uploads stored before summaries were (schema version 4) get theirs, once per database."""
        if self._indexed:
            return
        for record in self.database.unindexed_worlds():
            try:
                world = world_from_yaml(record.yaml, source=UPLOAD_SOURCE, default_name=None)
            except InputError as error:
                log.warning("uploaded world %s no longer loads: %s", record.name, error)
                continue
            self.database.index_world(record.name, world.description, len(world.regions), content_hash(record.yaml))
        self._indexed = True

    def get(self, name: str) -> World:
        """The world called `name`; UnknownWorldError when there is none."""
        files = self._file_worlds()
        if name in files:
            return files[name]
        self._index_old_uploads()
        digest = self.database.world_hash(name)
        if digest is None:
            raise UnknownWorldError(f"unknown world {name[:80]!r}")
        with self._lock:
            cached = self._uploads.get(digest) if digest else None
            if cached is not None:
                self._uploads.move_to_end(digest)
                return cached
        record = self.database.world(name)
        if record is None:
            raise UnknownWorldError(f"unknown world {name[:80]!r}")
        world = world_from_yaml(record.yaml, source=UPLOAD_SOURCE, default_name=None)
        self._keep(content_hash(record.yaml), world)
        return world

    def upload(self, yaml_text: str, user_id: str) -> World:
        """Validate and store a world; InputError with the loader's file/line/field message when invalid,
        QuotaError when the user keeps as many uploads as allowed, ConflictError when the name is taken."""
        count, used = self.database.world_usage(user_id)
        check_quota(count + 1, used + len(yaml_text.encode("utf-8")), self.quota.worlds, self.quota.bytes)
        world = world_from_yaml(yaml_text, source=UPLOAD_SOURCE, default_name=None)
        check_world_name(world.name)
        if world.name in self._file_worlds() or self.database.world_name_taken(world.name):
            raise ConflictError(f"a world named '{world.name}' already exists (names of deleted worlds are not "
                                "reused)")
        digest = content_hash(yaml_text)
        try:
            self.database.add_world(world.name, yaml_text, user_id, description=world.description,
                                    region_count=len(world.regions), content_hash=digest,
                                    max_worlds=self.quota.worlds, max_bytes=self.quota.bytes)
        except ConflictError:
            raise ConflictError(f"a world named '{world.name}' already exists") from None
        self._keep(digest, world)
        return world

    def _keep(self, digest: str, world: World) -> None:
        with self._lock:
            self._uploads[digest] = world
            while len(self._uploads) > KEPT_UPLOADS:
                self._uploads.popitem(last=False)

    def delete(self, name: str, user_id: str) -> None:
        """Delete an upload of `user_id`'s; UnknownWorldError or NotYourWorldError otherwise."""
        if name in self._file_worlds():
            raise NotYourWorldError(f"'{name}' is one of the server's world files; it cannot be deleted here")
        outcome = self.database.delete_world(name, user_id)
        if outcome == "missing":
            raise UnknownWorldError(f"unknown world {name[:80]!r}")
        if outcome == "not_owner":
            raise NotYourWorldError(f"only the user who uploaded '{name}' can delete it")
