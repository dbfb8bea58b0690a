"""Black-box helpers: run the public `clarinav` CLI in-process (or as a subprocess) on the acceptance worlds.

The acceptance worlds in ``worlds/`` are maps nobody tuned the system to; every test here drives the CLI or the
public Python API the way a user would and checks the answers against the issues' acceptance criteria.
"""

from __future__ import annotations

import contextlib
import io
import json
import os
import subprocess
import sys
import traceback
from dataclasses import dataclass
from pathlib import Path

import pytest

from clarinav.cli.main import main

HERE = Path(__file__).parent
WORLDS = HERE / "worlds"
BROKEN = WORLDS / "broken"
REPO = HERE.parent.parent
CLARINAV = REPO / ".venv" / "bin" / "clarinav"


@dataclass
class Run:
    code: int
    out: str
    err: str

    def json_lines(self) -> list[dict]:
        return [json.loads(line) for line in self.out.splitlines() if line.strip()]

    def json(self) -> dict:
        lines = self.json_lines()
        assert len(lines) == 1, f"expected one JSON object, got {len(lines)}: {self.out[:500]}"
        return lines[0]

    def error_lines(self) -> list[str]:
        """stderr lines that are not progress bars or warnings."""
        return [line for line in self.err.splitlines()
                if line.strip() and "clarinav: warning" not in line and "\r" not in line and "it/s" not in line]


def world(name: str) -> str:
    return str(WORLDS / f"{name}.yaml")


def cli(*args: str, stdin: str | None = None) -> Run:
    """Run `clarinav ARGS` in-process; a Python exception escaping main() is a test failure (a traceback)."""
    out, err = io.StringIO(), io.StringIO()
    old_stdin = sys.stdin
    sys.stdin = io.TextIOWrapper(io.BytesIO((stdin or "").encode("utf-8", "surrogatepass")), encoding="utf-8")
    try:
        with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
            try:
                code = main(list(args))
            except SystemExit as exit_:
                code = exit_.code if isinstance(exit_.code, int) else (0 if exit_.code is None else 2)
            except Exception:  # noqa: BLE001 - any escaping exception is what we are testing for
                pytest.fail(f"clarinav {' '.join(args)!r} raised:\n{traceback.format_exc()}")
    finally:
        sys.stdin = old_stdin
    return Run(code, out.getvalue(), err.getvalue())


def run_subprocess(*args: str, stdin: str | None = None, timeout: float = 120, env: dict | None = None) -> Run:
    """Run the installed console script, as a user's shell would."""
    full_env = {**os.environ, **(env or {})}
    done = subprocess.run([str(CLARINAV), *args], input=stdin, capture_output=True, text=True,
                          timeout=timeout, env=full_env, check=False)
    return Run(done.returncode, done.stdout, done.stderr)


@pytest.fixture(autouse=True)
def private_memory(tmp_path, monkeypatch):
    """Never touch the real user's preference store."""
    path = tmp_path / "memory.sqlite3"
    monkeypatch.setenv("CLARINAV_MEMORY", str(path))
    monkeypatch.delenv("CLARINAV_LLM", raising=False)
    monkeypatch.delenv("OPENAI_API_KEY", raising=False)
    return path
