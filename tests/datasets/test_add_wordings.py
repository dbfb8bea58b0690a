"""data/add_wordings.py refuses a writer's file with malformed lines, naming each line and field, and adds
nothing; well-formed lines of every slot kind pass."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
SCRIPT = ROOT / "data" / "add_wordings.py"
TARGET = ROOT / "data" / "pattern_wordings.jsonl"

GOOD = [
    {"pattern": "visit", "wording": "could you swing by {L} at some point"},
    {"pattern": "sequenced_visit", "wording": "start at {A}, then {B}, finish at {C}"},
    {"pattern": "wait", "wording": "hang around {A} till {B} is reached"},
    {"pattern": "upper_restricted_avoidance", "wording": "{P}: {D} visits tops"},
]
BAD = [
    ({"pattern": "visit", "wording": "go to {L}", "writer": "me"}, "field 'writer'"),
    ({"pattern": "visiting", "wording": "go to {L}"}, "field 'pattern'"),
    ({"pattern": "wait", "wording": "stay at {A} until {C}"}, "exactly {A} and {B}"),
    ({"pattern": "sequenced_visit", "wording": "go to {A} then {C}"}, "none skipped"),
    ({"pattern": "sequenced_visit", "wording": "go to {L}, then {A}"}, "not mixed"),
    ({"pattern": "exact_restricted_avoidance", "wording": "go to {P} a few times"}, "needs a count"),
    ({"pattern": "visit", "wording": "go to {E}"}, "unknown slot {E}"),
]


def _run(tmp_path: Path, records: list[dict], extra: str = "") -> subprocess.CompletedProcess[str]:
    source = tmp_path / "writer.jsonl"
    source.write_text("".join(json.dumps(r) + "\n" for r in records) + extra, encoding="utf-8")
    return subprocess.run([sys.executable, str(SCRIPT), str(source), "--writer", "test_writer", "--dry-run"],
                          capture_output=True, text=True, timeout=120)


def test_well_formed_lines_are_counted(tmp_path: Path) -> None:
    result = _run(tmp_path, GOOD)
    assert result.returncode == 0, result.stderr
    assert result.stdout.startswith(f"{len(GOOD)} lines of test_writer added")


def test_every_malformed_line_is_named_and_nothing_is_added(tmp_path: Path) -> None:
    before = TARGET.read_bytes()
    result = _run(tmp_path, GOOD + [record for record, _ in BAD], extra="not json\n")
    assert result.returncode == 2
    lines = result.stderr.splitlines()
    for number, (_, message) in enumerate(BAD, len(GOOD) + 1):
        line = next(text for text in lines if f"line {number}," in text)
        assert message in line, line
    assert any(f"line {len(GOOD) + len(BAD) + 1}, column 1: not JSON" in text for text in lines)
    assert lines[-1].endswith(f"{len(BAD) + 1} malformed lines, nothing added")
    assert "Traceback" not in result.stderr
    assert TARGET.read_bytes() == before
