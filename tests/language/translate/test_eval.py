"""`clarinav eval translation` options and output, and cross-dataset generalisation on samples."""

from __future__ import annotations

import json
import random

import pytest

from clarinav.cli.main import main
from clarinav.language.translate.corpus import public_available, public_examples
from clarinav.language.translate.evaluation import across

needs_data = pytest.mark.skipif(not (public_available("cleanup") and public_available("drone")),
                                reason="public data sets not available (set CLARINAV_DATASETS)")


def sample(name: str, size: int, seed: int = 0) -> list:
    examples = public_examples(name)
    return random.Random(seed).sample(examples, size)


@needs_data
@pytest.mark.parametrize("train_on, test_on, floor", [("drone", "cleanup", 0.8), ("cleanup", "drone", 0.8)])
def test_a_model_trained_on_one_set_translates_the_other(train_on: str, test_on: str, floor: float) -> None:
    """Floors sit below the full-set figures (87 % and 91 % without known noise) to allow for the sample."""
    found = across(sample(train_on, 1500), sample(test_on, 300, seed=1), "sample")
    measured = found.accuracy if test_on == "cleanup" else found.clean_accuracy
    assert measured >= floor
    assert found.fixed_correct <= found.total and found.clean_total <= found.total


@needs_data
def test_the_cli_runs_chosen_protocols_and_prints_json(tmp_path, capsys) -> None:
    code = main(["eval", "translation", "--sets", "cleanup", "--protocols", "cv", "across", "--limit", "200",
                 "--out", str(tmp_path), "--json"])
    assert code == 0
    rows = json.loads(capsys.readouterr().out)
    assert [row["data"] for row in rows] == ["CleanUp", "train Drone, test CleanUp"]
    assert all(0.0 <= row["accuracy"] <= 1.0 and row["total"] == 200 for row in rows)
    assert (tmp_path / "translation.md").is_file() and (tmp_path / "translation.png").is_file()


def test_a_tiny_limit_is_bad_input(tmp_path, capsys) -> None:
    assert main(["eval", "translation", "--limit", "3", "--out", str(tmp_path)]) == 2
    error = capsys.readouterr().err.strip()
    assert "--limit" in error and len(error.splitlines()) == 1


@needs_data
def test_the_llm_is_scored_alone_and_an_invented_room_counts_as_wrong(tmp_path, capsys, monkeypatch) -> None:
    from clarinav.llm.stub import StubLLMServer

    invented = json.dumps({"ltl": "F kitchen", "english": "Go to the kitchen."})
    with StubLLMServer(lambda messages: invented) as server:
        monkeypatch.setenv("OPENAI_BASE_URL", server.base_url)
        monkeypatch.setenv("OPENAI_API_KEY", "test")
        code = main(["eval", "translation", "--sets", "cleanup", "--protocols", "--limit", "20", "--llm",
                     f"openai:{server.model}", "--llm-limit", "5", "--out", str(tmp_path), "--json"])
        requests = len(server.chat_requests)
    assert code == 0
    [row] = json.loads(capsys.readouterr().out)
    assert row["translator"].startswith("llm:") and "no fallback" in row["protocol"]
    assert row["total"] == 5 and row["correct"] == 0
    assert requests >= 10  # every sentence retried with the error, and no embedded answer taken


def test_nothing_to_evaluate_is_bad_input(tmp_path, capsys) -> None:
    assert main(["eval", "translation", "--protocols", "--out", str(tmp_path)]) == 2
    assert "nothing to evaluate" in capsys.readouterr().err
