"""Download the public CleanUp and Drone sets from GitHub into the layout `clarinav.datasets.public` reads.

Each file has mirrors (the original authors' repository and the UM-ARM-Lab copy), pinned to commits so
the bytes never change under us; the first mirror that answers wins. After downloading, each pair of files
must be line-aligned or the fetch fails. Files are written atomically (temporary file, then rename).
"""

from __future__ import annotations

import os
import sys
import tempfile
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

from clarinav.datasets.public import CLEANUP_DIR, DRONE_DIR, read_pairs
from clarinav.errors import InfeasibleError, InputError

GITHUB_RAW = "https://raw.githubusercontent.com"
UM_ARM_LAB = "UM-ARM-Lab/Efficient-Eng-2-LTL/893dc512e916b57e6b5a65eb2049e9509ef0ac48"
LTL_AMDP = "h2r/ltl-amdp/f3d0d070e8e8002701077b9b1caf4e3c96fa56b5"
LANGUAGE_DATASETS = "h2r/language_datasets/master"
TIMEOUT_SECONDS = 30.0


@dataclass(frozen=True)
class RemoteFile:
    """One file of a data set: where it goes under the root and the paths (below GITHUB_RAW) it comes from."""

    target: str
    mirrors: tuple[str, ...]


SOURCES: tuple[RemoteFile, ...] = (
    RemoteFile(
        f"{CLEANUP_DIR}/eng.txt",
        (
            f"{UM_ARM_LAB}/datasets/clean-up/raw/eng.txt",
            f"{LANGUAGE_DATASETS}/RSS_2018_Gopalan_et_al/hard_pc_src_syn.txt",
        ),
    ),
    RemoteFile(
        f"{CLEANUP_DIR}/ltl.txt",
        (
            f"{UM_ARM_LAB}/datasets/clean-up/raw/ltl.txt",
            f"{LANGUAGE_DATASETS}/RSS_2018_Gopalan_et_al/hard_pc_tar_syn.txt",
        ),
    ),
    RemoteFile(
        f"{DRONE_DIR}/eng.txt",
        (f"{LTL_AMDP}/language/data_files/lang_dup.tsv", f"{UM_ARM_LAB}/datasets/drone-planning/raw/eng.txt"),
    ),
    RemoteFile(
        f"{DRONE_DIR}/ltl.txt",
        (f"{LTL_AMDP}/language/data_files/ltl_dup.tsv", f"{UM_ARM_LAB}/datasets/drone-planning/raw/ltl.txt"),
    ),
    RemoteFile(f"{DRONE_DIR}/original_lang.tsv", (f"{LTL_AMDP}/language/data_files/lang.tsv",)),
    RemoteFile(f"{DRONE_DIR}/original_ltl.tsv", (f"{LTL_AMDP}/language/data_files/ltl.tsv",)),
)
ALIGNED = (
    (f"{CLEANUP_DIR}/eng.txt", f"{CLEANUP_DIR}/ltl.txt"),
    (f"{DRONE_DIR}/eng.txt", f"{DRONE_DIR}/ltl.txt"),
    (f"{DRONE_DIR}/original_lang.tsv", f"{DRONE_DIR}/original_ltl.tsv"),
)

Progress = Callable[[str], None]


def fetch_datasets(
    dest: Path, base_url: str = GITHUB_RAW, progress: Progress | None = None, show_bar: bool | None = None
) -> list[Path]:
    """Download every file of `SOURCES` below `dest`; returns the written paths.

    `base_url` replaces https://raw.githubusercontent.com (a local mirror, or a test server). Raises
    InfeasibleError when no mirror of a file answers (offline) or the downloaded files do not align.
    """
    import httpx

    say = progress or (lambda message: print(message, file=sys.stderr))
    bar = sys.stderr.isatty() if show_bar is None else show_bar
    written = []
    with httpx.Client(timeout=TIMEOUT_SECONDS, follow_redirects=True) as client:
        for remote in SOURCES:
            written.append(_fetch_one(client, remote, dest, base_url.rstrip("/"), say, bar))
    for english, formulas in ALIGNED:
        try:
            pairs = read_pairs(dest / english, dest / formulas)
        except InputError as error:
            raise InfeasibleError(f"downloaded files are not usable: {error}") from None
        say(f"{english.split('/')[0]}: {len(pairs)} pairs in {english.split('/')[1]} / {formulas.split('/')[1]}")
    return written


def _fetch_one(client, remote: RemoteFile, dest: Path, base_url: str, say: Progress, bar: bool) -> Path:
    import httpx
    from tqdm import tqdm

    target = dest / remote.target
    failures = []
    for mirror in remote.mirrors:
        url = f"{base_url}/{mirror}"
        say(f"fetching {remote.target} from {url}")
        try:
            with client.stream("GET", url) as response:
                if response.status_code != 200:
                    failures.append(f"{url}: HTTP {response.status_code}")
                    continue
                size = int(response.headers.get("content-length", 0)) or None
                target.parent.mkdir(parents=True, exist_ok=True)
                handle, temporary = tempfile.mkstemp(dir=target.parent, prefix=f".{target.name}.")
                try:
                    with (
                        os.fdopen(handle, "wb") as out,
                        tqdm(
                            total=size, unit="B", unit_scale=True, desc=remote.target, disable=not bar, file=sys.stderr
                        ) as meter,
                    ):
                        for chunk in response.iter_bytes():
                            out.write(chunk)
                            meter.update(len(chunk))
                    os.replace(temporary, target)
                except BaseException:
                    Path(temporary).unlink(missing_ok=True)
                    raise
                say(f"  wrote {target} ({target.stat().st_size} bytes)")
                return target
        except httpx.HTTPError as exc:
            failures.append(f"{url}: {type(exc).__name__}")
    raise InfeasibleError(f"cannot download {remote.target} (offline?): {'; '.join(failures)}")
