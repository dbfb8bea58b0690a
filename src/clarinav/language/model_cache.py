"""Default models trained once per code and data, then unpickled from the user cache.

The cache file's name is the caller's digest of what the model learns from (code, data, settings), so a
stale file is never loaded; an unreadable one is trained again, and a new one is written atomically, so
two processes that train at once never read half a file.
"""

from __future__ import annotations

import pickle
from collections.abc import Callable
from pathlib import Path
from typing import TypeVar

from clarinav.files import write_pickle
from clarinav.language.training_notice import announce_training

Model = TypeVar("Model")


def load_or_train(path: Path, train: Callable[[], Model], *, name: str, duration: str, progress: bool) -> Model:
    """The model pickled at `path`, else `train()` (announced on stderr with `progress`), saved there."""
    if path.is_file():
        try:
            with path.open("rb") as handle:
                return pickle.load(handle)
        except (OSError, EOFError, pickle.UnpicklingError, AttributeError, ImportError):
            pass  # an unreadable cache entry is rebuilt below
    if progress:
        announce_training(name, duration)
    model = train()
    path.parent.mkdir(parents=True, exist_ok=True)
    write_pickle(path, model)
    return model
