"""What the routes work with, made once per process at start-up and closed at shutdown."""

from __future__ import annotations

import logging
from dataclasses import dataclass
from typing import Any

from clarinav.server.database import ServerDatabase
from clarinav.server.dialogs import DialogService
from clarinav.server.settings import ServerSettings
from clarinav.server.worlds import WorldCatalogue

log = logging.getLogger("clarinav.server")


@dataclass
class Services:
    settings: ServerSettings
    database: ServerDatabase
    worlds: WorldCatalogue
    dialogs: DialogService

    def close(self) -> None:
        self.database.close()


def open_services(settings: ServerSettings, *, detector: Any = None, translator: Any = None) -> Services:
    """Open the database (migrating it) and, with `settings.warm_up`, load the language models now."""
    database = ServerDatabase(settings.database_location(), durable=settings.durable)
    try:
        worlds = WorldCatalogue(settings.worlds_directory(), database)
        if settings.warm_up and detector is None:
            from clarinav.dialog.session import default_detector

            detector = default_detector()
        if settings.warm_up and translator is None:
            from clarinav.language.translate import default_translator

            translator = default_translator()
        dialogs = DialogService(database, worlds, detector=detector, translator=translator)
        if settings.warm_up:
            _warm_up(translator)
    except BaseException:
        database.close()
        raise
    log.info("clarinav server: %s database at %s, worlds from %s", database.backend, database.location,
             worlds.directory)
    return Services(settings, database, worlds, dialogs)


def _warm_up(translator: Any) -> None:
    """Translate and plan once on a two-cell grid, so the first user does not wait for imports and caches."""
    from clarinav.language.translate import translate
    from clarinav.planning import plan
    from clarinav.world import grid_world

    world = grid_world(1, 2)
    plan(world, translate("go to cell 0 1", world, translator=translator).ltl)
