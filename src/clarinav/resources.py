"""Where the example worlds and the project's data files are: in the installed package or the source checkout.

A wheel carries copies of ``worlds/*.yaml`` and ``data/*.jsonl`` under ``clarinav/_bundled/`` (``setup.py``
copies them at build time), so ``pip install`` alone gives the demo, the examples and the training data of the
default models. The repository keeps one copy of each file, at the paths its docs and tests name; a source
checkout (an editable install, or ``PYTHONPATH=src``) reads those.
"""

from __future__ import annotations

import hashlib
import os
from pathlib import Path

from clarinav.errors import InputError

PACKAGE_ROOT = Path(__file__).resolve().parent
BUNDLED_ROOT = PACKAGE_ROOT / "_bundled"
CHECKOUT_ROOT = PACKAGE_ROOT.parents[1]
WORLDS_ENV = "CLARINAV_WORLDS"


def data_root() -> Path:
    """The folder holding worlds/ and data/: the package's bundled copy when installed from a wheel."""
    return BUNDLED_ROOT if BUNDLED_ROOT.is_dir() else CHECKOUT_ROOT


def worlds_dir() -> Path:
    """The example worlds (``worlds/`` of the repository, or their copy in the package)."""
    return data_root() / "worlds"


def data_file(name: str) -> Path:
    """A file of the project's ``data/`` folder, e.g. ``instructions.jsonl``."""
    return data_root() / "data" / name


def example_worlds() -> dict[str, Path]:
    """Name -> file of every example world, sorted by name."""
    return {path.stem: path for path in sorted(worlds_dir().glob("*.yaml"))}


def world_search_dirs() -> list[Path]:
    """Where a bare world name is looked up: $CLARINAV_WORLDS first (a user's own maps), then the examples."""
    configured = os.environ.get(WORLDS_ENV)
    dirs = [Path(configured).expanduser()] if configured else []
    return [*dirs, worlds_dir()]


def find_world(name_or_path: str | os.PathLike[str]) -> Path:
    """The file a ``--world`` argument means: an existing path as given, else a name such as ``office``
    (or ``office.yaml``) in $CLARINAV_WORLDS or the example worlds. InputError (exit 2) names what was tried."""
    path = Path(name_or_path).expanduser()
    if path.is_file():
        return path
    text = str(name_or_path)
    if "/" not in text and os.sep not in text:
        stem = text[:-5] if text.endswith(".yaml") else text
        for folder in world_search_dirs():
            candidate = folder / f"{stem}.yaml"
            if candidate.is_file():
                return candidate
        names = ", ".join(example_worlds()) or "none installed"
        raise InputError(f"world '{text}' not found: no such file, and no world of that name in "
                         f"{' or '.join(str(d) for d in world_search_dirs())} (examples: {names}; "
                         "`clarinav world list` shows them)")
    raise InputError(f"world file not found: {path}")


def source_digest(packages: tuple[str, ...]) -> hashlib._Hash:
    """A running hash of clarinav's version, the library versions a pickled model depends on, and the code of
    `packages` (folders or modules of clarinav, e.g. "language/grounding", "language/text"): a model cache
    keyed by it is rebuilt exactly when that code, scikit-learn or NumPy changes, and a pickle from another
    version is never loaded."""
    import numpy
    import sklearn

    from clarinav import __version__

    digest = hashlib.sha256(__version__.encode())
    digest.update(f"sklearn {sklearn.__version__} numpy {numpy.__version__}".encode())
    for package in packages:
        root = PACKAGE_ROOT / package
        for path in [root] if root.is_file() else sorted(root.rglob("*.py")):
            digest.update(path.relative_to(PACKAGE_ROOT).as_posix().encode())
            digest.update(path.read_bytes())
    return digest
