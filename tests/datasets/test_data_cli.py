"""`clarinav data stats`: counts per label, world and data set."""

from __future__ import annotations

import json
from collections import Counter

from clarinav.cli.main import main
from clarinav.datasets import load_instructions


def test_stats_json_matches_the_file(tmp_path, capsys):
    assert main(["data", "stats", "--json", "--root", str(tmp_path)]) == 0
    lines = [json.loads(line) for line in capsys.readouterr().out.splitlines()]
    ours, *public = lines
    records = load_instructions()
    assert ours["records"] == len(records)
    assert ours["labels"] == dict(sorted(Counter(r.label for r in records).items()))
    assert sum(sum(c.values()) for c in ours["worlds"].values()) == len(records)
    assert [p["dataset"] for p in public] == ["cleanup", "drone", "drone_original"]
    assert all(p["available"] is False for p in public)


def test_stats_table_and_bad_file(tmp_path, capsys):
    assert main(["data", "stats", "--root", str(tmp_path)]) == 0
    out = capsys.readouterr().out
    assert out.startswith("instructions: ") and "studio" in out and "cleanup: not available" in out
    bad = tmp_path / "bad.jsonl"
    bad.write_text('{"id": "a"}\n', encoding="utf-8")
    assert main(["data", "stats", "--instructions", str(bad)]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "line 1" in err
