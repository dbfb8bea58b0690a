"""Which maps the server offers: the YAML files of a directory, plus worlds users uploaded (in the database).

Uploaded worlds are shared by every user and every server process, and never replaced: a name that is
taken (by a file or an upload) is a conflict, so a session's world cannot change under it. Parsed worlds
are cached per process; a file's cache entry is refreshed when its modification time changes.
"""

from __future__ import annotations

import re
import threading
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import yaml

from clarinav.errors import InputError
from clarinav.server.database import ConflictError, ServerDatabase
from clarinav.world import World, load_world, world_from_yaml

WORLD_NAME = re.compile(r"^[A-Za-z0-9][A-Za-z0-9_.-]{0,63}$")
UPLOAD_SOURCE = "upload.yaml"


class UnknownWorldError(InputError):
    """No world of that name (the API answers 404)."""


@dataclass(frozen=True)
class WorldInfo:
    name: str
    description: str
    source: str  # "file" or "upload"

    def to_json(self) -> dict[str, Any]:
        return {"name": self.name, "description": self.description, "source": self.source}


class WorldCatalogue:
    """The worlds of `directory` (*.yaml, *.yml) and of the database's `worlds` table."""

    def __init__(self, directory: Path | None, database: ServerDatabase) -> None:
        self.directory = directory
        self.database = database
        self._lock = threading.Lock()
        self._files: dict[Path, tuple[float, World | None]] = {}
        self._uploads: dict[str, World] = {}

    def _file_worlds(self) -> dict[str, World]:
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
                    import logging

                    logging.getLogger(__name__).warning("skipping world file %s: %s", path, error)
                    world = None
                with self._lock:
                    self._files[path] = (mtime, world)
                cached = (mtime, world)
            if cached[1] is not None:
                found.setdefault(cached[1].name, cached[1])
        return found

    def list(self) -> list[WorldInfo]:
        files = self._file_worlds()
        infos = [WorldInfo(name, world.description, "file") for name, world in files.items()]
        for name in self.database.world_names():
            if name not in files:
                infos.append(WorldInfo(name, self.get(name).description, "upload"))
        return sorted(infos, key=lambda info: info.name)

    def get(self, name: str) -> World:
        """The world called `name`; UnknownWorldError when there is none."""
        files = self._file_worlds()
        if name in files:
            return files[name]
        with self._lock:
            cached = self._uploads.get(name)
        if cached is not None:
            return cached
        record = self.database.world(name)
        if record is None:
            raise UnknownWorldError(f"unknown world '{name}'")
        world = world_from_yaml(record.yaml, source=f"world '{name}'")
        with self._lock:
            self._uploads[name] = world
        return world

    def upload(self, yaml_text: str, user_id: str) -> World:
        """Validate and store a world; InputError with the loader's file/line/field message when invalid."""
        world = world_from_yaml(yaml_text, source=UPLOAD_SOURCE)
        document = yaml.safe_load(yaml_text)
        if not isinstance(document, dict) or "name" not in document:
            raise InputError("an uploaded world needs a 'name' (it is how sessions and preferences refer to it)")
        if not WORLD_NAME.fullmatch(world.name):
            raise InputError(f"world name {world.name!r} must be 1-64 letters, digits, '.', '_' or '-', "
                             "starting with a letter or digit")
        if world.name in self._file_worlds():
            raise ConflictError(f"a world named '{world.name}' already exists")
        try:
            self.database.add_world(world.name, yaml_text, user_id)
        except ConflictError:
            raise ConflictError(f"a world named '{world.name}' already exists") from None
        return world
