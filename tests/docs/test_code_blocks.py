"""Every code block of README.md and docs/*.md runs as written, from a copy of the repository root.

One test per block, named by file and line (`test_block[docs/ltl.md:40]`). ```sh blocks run under bash -e with
`clarinav` on PATH, ```python blocks under this interpreter (as doctests when they hold `>>> ` lines), and
```text transcripts ("$ command" then its output) compare the output; a block marked
`<!-- skip: reason -->` is reported as skipped with that reason. Blocks of one file share a working directory
(symlinks to the repository's top-level entries) and run in order, so a block may use a file an earlier one
wrote; they get a private data directory, no LLM and no API key.
"""

from __future__ import annotations

import os
import shutil
import signal
import subprocess
import sys
import tempfile
from pathlib import Path

import pytest

from tests.docs.markdown_blocks import ROOT, Block, blocks, doc_files, missing_lines, transcript

TIMEOUT_S = 300
_WORKDIRS: dict[Path, Path] = {}


def _all_blocks() -> list[Block]:
    return [block for path in doc_files() for block in blocks(path)]


def _runnable() -> list[pytest.param]:
    return [pytest.param(block, id=block.where,
                         marks=[pytest.mark.skip(reason=f"{block.where}: {block.skip}")] if block.skip else [])
            for block in _all_blocks() if block.kind in ("sh", "python", "transcript")]


def _workdir(path: Path) -> Path:
    """One scratch copy of the repository root per Markdown file: symlinks, so outputs stay out of the tree."""
    if path not in _WORKDIRS:
        work = Path(tempfile.mkdtemp(prefix=f"clarinav-docs-{path.stem}-"))
        for entry in ROOT.iterdir():
            if entry.name not in (".git", ".venv", "out"):
                (work / entry.name).symlink_to(entry)
        (work / "xdg-data").mkdir()
        _WORKDIRS[path] = work
    return _WORKDIRS[path]


@pytest.fixture(scope="module", autouse=True)
def _clean_workdirs():
    yield
    for work in _WORKDIRS.values():
        shutil.rmtree(work, ignore_errors=True)


def _env(work: Path) -> dict[str, str]:
    env = {key: value for key, value in os.environ.items()
           if not key.startswith(("CLARINAV_LLM", "OPENAI_")) and key not in ("CLARINAV_MEMORY", "CLARINAV_WORLDS")}
    env["PATH"] = os.pathsep.join([str(Path(sys.executable).parent), env.get("PATH", "")])
    env["XDG_DATA_HOME"] = str(work / "xdg-data")
    env["MPLBACKEND"] = "Agg"
    return env


def _run(command: list[str], block: Block, work: Path, stdin: str | None = None, merged: bool = False) -> str:
    """Run in its own process group, so that a block that starts a server leaves nothing behind on time-out;
    `merged` interleaves stderr with stdout as a terminal shows them (transcripts)."""
    process = subprocess.Popen(command, cwd=work, env=_env(work), stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                               stderr=subprocess.STDOUT if merged else subprocess.PIPE, text=True,
                               start_new_session=True)
    try:
        stdout, stderr = process.communicate(stdin, timeout=TIMEOUT_S)
    except subprocess.TimeoutExpired:
        os.killpg(process.pid, signal.SIGKILL)
        process.communicate()
        pytest.fail(f"{block.where}: the {block.lang} block did not finish in {TIMEOUT_S} s (a server? mark it "
                    "<!-- skip: reason -->)", pytrace=False)
    finally:
        try:
            os.killpg(process.pid, signal.SIGKILL)   # whatever the block left running in the background
        except ProcessLookupError:
            pass
    stderr = stderr or ""
    if process.returncode != 0:
        pytest.fail(f"{block.where}: the {block.lang} block exited {process.returncode}\n--- block ---\n"
                    f"{block.code}--- stderr ---\n{stderr[-3000:]}--- stdout ---\n{stdout[-2000:]}", pytrace=False)
    return stdout + stderr


@pytest.mark.parametrize("block", _runnable())
def test_block(block: Block) -> None:
    work = _workdir(block.path)
    if block.kind == "sh":
        _run(["bash", "-e", "-o", "pipefail", "-c", block.code], block, work)
    elif block.kind == "python" and any(line.startswith(">>> ") for line in block.code.splitlines()):
        runner = "import doctest, sys; t = doctest.DocTestParser().get_doctest(sys.stdin.read(), {}, 'block', None, 0); " \
                 "r = doctest.DocTestRunner(optionflags=doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE); " \
                 "r.run(t); sys.exit(1 if r.failures else 0)"
        _run([sys.executable, "-c", runner], block, work, stdin=block.code)
    elif block.kind == "python":
        _run([sys.executable, "-c", block.code], block, work)
    else:
        for command, expected in transcript(block.code):
            output = _run(["bash", "-e", "-o", "pipefail", "-c", command], block, work, merged=True)
            missing = missing_lines(expected, output)
            if missing:
                pytest.fail(f"{block.where}: `{command}` did not print, in this order:\n  "
                            + "\n  ".join(missing) + f"\n--- it printed ---\n{output[-3000:]}", pytrace=False)


def test_every_block_says_what_it_is() -> None:
    """A fence without a known language would silently escape the test: sh/python run, text is output."""
    unknown = [f"{block.where}: ```{block.lang or '(no language)'}" for block in _all_blocks()
               if block.kind == "untagged"]
    assert not unknown, ("tag these code blocks sh or python (they run), or text (output, transcripts):\n"
                         + "\n".join(unknown))


def test_skip_markers_give_a_reason_and_sit_on_a_runnable_block() -> None:
    misplaced = [block.where for block in _all_blocks() if block.skip is not None
                 and block.kind not in ("sh", "python", "transcript")]
    assert not misplaced, f"<!-- skip: ... --> before a block that never runs: {', '.join(misplaced)}"
