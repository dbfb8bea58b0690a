"""Writing a cache file so that no reader ever sees half of it: into a temporary file beside it, then renamed.

The model caches (`language/model_cache.py`, the ambiguity detector's `save`) and the world cache
(`world/cache.py`) are read by other processes that may start while one is writing; `os.replace` is atomic
on POSIX and Windows within one directory, which is why the temporary file is made in the target's folder.
"""

from __future__ import annotations

import os
import pickle
import tempfile
from pathlib import Path
from typing import Any


def write_pickle(path: Path, value: Any) -> None:
    """Pickle `value` to `path` atomically; the temporary file is removed when writing fails."""
    handle, temporary = tempfile.mkstemp(dir=path.parent, prefix=path.name, suffix=".tmp")
    try:
        with os.fdopen(handle, "wb") as stream:
            pickle.dump(value, stream, protocol=pickle.HIGHEST_PROTOCOL)
        os.replace(temporary, path)
    except BaseException:
        Path(temporary).unlink(missing_ok=True)
        raise
