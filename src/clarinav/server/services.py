"""What the routes work with, made once per process at start-up and closed at shutdown."""

from __future__ import annotations

import gc
import logging
from dataclasses import dataclass
from typing import TYPE_CHECKING

from clarinav.server.database import ServerDatabase
from clarinav.server.dialogs import DialogService
from clarinav.server.settings import ServerSettings
from clarinav.server.worlds import UploadQuota, WorldCatalogue

if TYPE_CHECKING:
    from clarinav.dialog.understanding import Detector
    from clarinav.language.translate import Translator

log = logging.getLogger("clarinav.server")


@dataclass
class Services:
    settings: ServerSettings
    database: ServerDatabase
    worlds: WorldCatalogue
    dialogs: DialogService

    def close(self) -> None:
        self.dialogs.close()
        self.database.close()


def open_services(settings: ServerSettings, *, detector: Detector | None = None,
                  translator: Translator | None = None) -> Services:
    """Open the database (migrating it) and, with `settings.warm_up`, load the language models turns use now."""
    database = ServerDatabase(settings.database_location(), durable=settings.durable)
    dialogs = None
    try:
        worlds = WorldCatalogue(settings.worlds_directory(), database,
                                UploadQuota(settings.upload_worlds, settings.upload_bytes))
        dialogs = DialogService(database, worlds, detector=detector, translator=translator)
        if settings.warm_up:
            settle_threads()
            dialogs.on_dialog_thread(lambda: _warm_up(dialogs))
            freeze_heap()
    except BaseException:
        if dialogs is not None:
            dialogs.close()
        database.close()
        raise
    log.info("clarinav server: %s database at %s, worlds from %s", database.backend, database.location,
             worlds.directory)
    return Services(settings, database, worlds, dialogs)


def settle_threads() -> None:
    """One BLAS/OpenMP thread per process: a server's parallelism is its requests (dialog threads, worker
    processes). With two OpenBLAS threads per matrix product, several dialog threads embedding a sentence at
    once in two processes on two cores took seconds per sentence instead of milliseconds (their threads spin
    waiting for each other); it was the 1-3 s tail of the load test on an idle machine (docs/server.md)."""
    from clarinav.language.embedders.minilm import fix_blas_threads

    fix_blas_threads(1)


def freeze_heap() -> None:
    """Move everything start-up made (models, vocabularies, automata, worlds) out of the garbage collector's
    reach (`gc.freeze`): it is never garbage, and a full collection that walked it held the interpreter for
    about 300 ms (measured on the 2-core machine) in the middle of some user's turn."""
    gc.collect()
    gc.freeze()


WARMED_WORLDS = 32
"""Directory worlds whose grounding and planning structures the warm-up builds (the first, by name)."""


def _warm_up(dialogs: DialogService) -> None:
    """Load the translator, translate, plan and compare a word with the map's names by meaning once on a
    two-cell grid (on a dialog thread), so the first user does not wait for training, imports and caches;
    then, on each directory world, ground a phrase, compare a word with the map's names by meaning (which
    loads the embedder that grounds places by meaning and embeds the map's names and their synonyms: 0.8 s
    on the first unknown phrase of a process otherwise) and build its planning graph. The ambiguity detector
    is not loaded: no turn uses it. A world that fails here is left for its first request to report."""
    from clarinav.language.grounding import ground
    from clarinav.language.grounding.index import index_of
    from clarinav.language.grounding.synonyms import similar
    from clarinav.language.translate import translate
    from clarinav.planning import plan
    from clarinav.planning.entry_graph import entry_graph
    from clarinav.world import grid_world

    dialogs.load_models()
    world = grid_world(1, 2)
    plan(world, translate("go to cell 0 1", world, translator=dialogs.translator).formula)
    similar(index_of(world), "room")
    for name in dialogs.worlds.file_names()[:WARMED_WORLDS]:
        try:
            served = dialogs.worlds.get(name)
            ground("go to the sleeping quarters", served)
            similar(index_of(served), "room")
            entry_graph(served)
        except Exception:   # noqa: BLE001 - a warm-up never stops the server; the request reports the problem
            log.warning("warm-up skipped world %s", name, exc_info=True)
