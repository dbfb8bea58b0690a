"""What the README and --help promise about the CLI holds: world names, model readiness, exit codes, variables."""

from __future__ import annotations

import json
import re
import subprocess
import sys
from pathlib import Path

import pytest

from clarinav.cli.main import main
from clarinav.resources import example_worlds, find_world

ROOT = Path(__file__).resolve().parents[2]


def test_world_list_names_every_example_world(capsys):
    assert main(["world", "list", "--json"]) == 0
    listed = {row["name"] for row in json.loads(capsys.readouterr().out)["worlds"]}
    assert {path.stem for path in (ROOT / "worlds").glob("*.yaml")} <= listed


def test_a_world_name_finds_the_example_and_a_path_still_works(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    monkeypatch.delenv("CLARINAV_WORLDS", raising=False)
    assert find_world("office") == example_worlds()["office"]
    assert find_world("office.yaml") == example_worlds()["office"]
    own = tmp_path / "mine" / "office.yaml"
    own.parent.mkdir()
    own.write_text((ROOT / "worlds" / "paper.yaml").read_text())
    monkeypatch.setenv("CLARINAV_WORLDS", str(own.parent))
    assert find_world("office") == own           # the user's folder comes first
    assert find_world(str(ROOT / "worlds" / "house.yaml")).name == "house.yaml"


def test_an_unknown_world_is_one_line_that_points_at_world_list(capsys):
    assert main(["analyze", "--world", "atlantis", "go to the kitchen"]) == 2
    error = capsys.readouterr().err
    assert error.count("\n") == 1 and "atlantis" in error and "world list" in error


def test_models_status_says_whether_each_default_model_is_built(capsys):
    assert main(["models", "status", "--json"]) == 0
    rows = json.loads(capsys.readouterr().out)["models"]
    assert [row["model"] for row in rows] == ["ambiguity detector", "translation model", "mission-pattern model"]
    assert all(isinstance(row["ready"], bool) and row["path"] for row in rows)


def test_training_a_default_model_is_announced_in_one_line_before_it_starts(tmp_path, monkeypatch, capsys):
    from clarinav.language.translate import training

    path = tmp_path / "models" / "translation.pkl"
    monkeypatch.setattr(training, "default_model_path", lambda: path)
    monkeypatch.setattr(training, "available_examples", lambda: ["one sentence"])
    monkeypatch.setattr(training, "lifted_examples", lambda examples, progress=None: list(examples))
    monkeypatch.setattr(training, "train", lambda examples: {"trained on": examples})
    training.default_model.cache_clear()
    try:
        assert training.default_model() == {"trained on": ["one sentence"]}
    finally:
        training.default_model.cache_clear()
    notice = capsys.readouterr().err
    assert notice.count("\n") == 1
    assert notice.startswith("clarinav: training the translation model") and "clarinav models build" in notice
    assert path.is_file()


def test_serve_help_exempts_health_from_the_token(capsys):
    with pytest.raises(SystemExit):
        main(["serve", "--help"])
    text = " ".join(capsys.readouterr().out.split())
    assert "/health and the page do not" in text or "except /health" in text


def test_world_plot_in_the_readme_table_has_its_output_flag():
    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    for row in re.findall(r"`clarinav world[^`]*plot[^`]*`", readme):
        assert "-o" in row or "--output" in row, row


def test_every_environment_variable_the_code_reads_is_in_the_readme():
    used = set()
    for path in (ROOT / "src" / "clarinav").rglob("*.py"):
        used |= set(re.findall(r"[\"'](CLARINAV_[A-Z_]+)[\"']", path.read_text(encoding="utf-8")))
    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    missing = sorted(name for name in used if f"`{name}`" not in readme)
    assert not missing, f"README's list of variables lacks {missing}"


def test_memory_writes_benchmark_has_help():
    result = subprocess.run([sys.executable, str(ROOT / "benchmarks" / "memory_writes.py"), "--help"],
                            capture_output=True, text=True, timeout=120)
    assert result.returncode == 0 and "POSTGRES_URL" in result.stdout and not result.stderr
