"""The public NL-to-LTL sets (CleanUp, Gopalan et al. 2018; Drone, Oh et al. 2019), read line-aligned.

They are not part of the repository (no licence is stated). `datasets_root` finds them: the
CLARINAV_DATASETS environment variable, else ``../shared/datasets`` beside the repository, else the user
cache directory that `clarinav data fetch` fills.
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import NamedTuple

from clarinav.errors import InputError, Location
from clarinav.resources import CHECKOUT_ROOT

ENV_VAR = "CLARINAV_DATASETS"
CLEANUP_DIR = "cleanup_gopalan2018"
DRONE_DIR = "drone_oh2019"


class Pair(NamedTuple):
    """One English command and its formula string in the data set's own syntax."""

    english: str
    formula: str


def cache_root() -> Path:
    """Where `clarinav data fetch` puts the sets by default."""
    from platformdirs import user_cache_dir

    return Path(user_cache_dir("clarinav")) / "datasets"


def datasets_root() -> Path:
    """The folder holding cleanup_gopalan2018/ and drone_oh2019/ (it may not exist yet)."""
    configured = os.environ.get(ENV_VAR)
    if configured:
        return Path(configured).expanduser()
    shared = CHECKOUT_ROOT.parent / "shared" / "datasets"
    if shared.is_dir():
        return shared
    return cache_root()


SET_FOLDERS = {"cleanup": CLEANUP_DIR, "drone": DRONE_DIR}
"""Folder of each public set under `datasets_root()`."""


def set_files(name: str, root: str | Path | None = None) -> tuple[Path, Path]:
    """The (English, formula) files of the public set `name` ('cleanup' or 'drone'; the augmented Drone set),
    which may not exist yet: what a trainer reads, and what a cache of its model is keyed by."""
    folder = _set_folder(root, SET_FOLDERS[name])
    return folder / "eng.txt", folder / "ltl.txt"


def load_cleanup(root: str | Path | None = None) -> list[Pair]:
    """The 3382 CleanUp pairs; formulas are in prefix notation (``F & B F C``; ``X`` is an atom).

    `root` is the folder holding cleanup_gopalan2018/ (default `datasets_root()`), or that folder itself.
    """
    return read_pairs(*set_files("cleanup", root))


def load_drone(root: str | Path | None = None, original: bool = False) -> list[Pair]:
    """The 6185 augmented Drone pairs, or with `original` the 809 commands collected on Mechanical Turk."""
    if original:
        folder = _set_folder(root, DRONE_DIR)
        return read_pairs(folder / "original_lang.tsv", folder / "original_ltl.tsv")
    return read_pairs(*set_files("drone", root))


def _set_folder(root: str | Path | None, name: str) -> Path:
    """`root`/`name`, or `root` itself when it is already the set's own folder (it holds eng.txt)."""
    base = Path(root) if root is not None else datasets_root()
    if not (base / name).is_dir() and (base / "eng.txt").is_file():
        return base
    return base / name


def read_pairs(english_file: Path, formula_file: Path) -> list[Pair]:
    """Line i of one file with line i of the other.

    The English side is read as latin-1 (a few lines are not UTF-8) and split on newlines only: latin-1
    decodes byte 0x85 to U+0085, which `str.splitlines` would treat as a line break and misalign the
    files. A missing final newline is tolerated; different line counts are an error.
    """
    english = _lines(english_file, "latin-1")
    formulas = _lines(formula_file, "utf-8")
    if len(english) != len(formulas):
        raise InputError(
            f"{len(english)} commands but {len(formulas)} formulas in {formula_file}; the files must be line-aligned",
            Location(file=str(english_file)),
        )
    return [Pair(e.strip(), f.strip()) for e, f in zip(english, formulas, strict=True)]


def _lines(file: Path, encoding: str) -> list[str]:
    try:
        text = file.read_text(encoding=encoding)
    except FileNotFoundError:
        raise InputError(f"data set file not found: {file} (run `clarinav data fetch` or set {ENV_VAR})") from None
    except (OSError, UnicodeDecodeError) as exc:
        raise InputError(f"cannot read {file}: {exc}") from None
    lines = text.replace("\r\n", "\n").split("\n")
    if lines and lines[-1] == "":
        lines.pop()
    return lines
