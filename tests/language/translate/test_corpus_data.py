"""The translator's training data comes through `clarinav.datasets`: the same folders, line handling and cache."""

from __future__ import annotations

import pytest

from clarinav.datasets import public as public_sets
from clarinav.language.translate import corpus
from clarinav.language.translate.training import default_model_path

ENGLISH = ["go to the blue room", "visit the green room caf\x85 then the red room", "avoid the yellow room"]
FORMULAS = ["F B", "F & C F R", "G ! Y"]


def _write_cleanup(root, english=ENGLISH, formulas=FORMULAS):
    folder = root / public_sets.CLEANUP_DIR
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "eng.txt").write_bytes("\n".join(english).encode("latin-1") + b"\n")
    (folder / "ltl.txt").write_text("\n".join(formulas) + "\n", encoding="utf-8")
    return folder


@pytest.fixture
def only_the_user_cache(monkeypatch, tmp_path):
    """No CLARINAV_DATASETS and no ../shared/datasets: the sets are where `clarinav data fetch` put them."""
    monkeypatch.delenv(public_sets.ENV_VAR, raising=False)
    monkeypatch.setattr(public_sets, "CHECKOUT_ROOT", tmp_path / "checkout")
    cache = tmp_path / "cache"
    monkeypatch.setattr(public_sets, "cache_root", lambda: cache)
    return cache


def test_sets_fetched_into_the_user_cache_are_seen_by_training(only_the_user_cache):
    assert not corpus.public_available("cleanup")
    folder = _write_cleanup(only_the_user_cache)
    assert corpus.public_available("cleanup") and not corpus.public_available("drone")
    assert {folder / "eng.txt", folder / "ltl.txt"} <= set(corpus.source_files())
    examples = corpus.public_examples("cleanup")
    assert [e.text for e in examples] == ENGLISH
    assert [sorted(e.gold.atoms()) for e in examples] == [["blue_room"], ["green_room", "red_room"], ["yellow_room"]]


def test_a_next_line_byte_in_the_english_file_does_not_misalign_the_labels(only_the_user_cache):
    _write_cleanup(only_the_user_cache)
    second = corpus.public_examples("cleanup")[1]
    assert "\x85" in second.text and sorted(second.gold.atoms()) == ["green_room", "red_room"]


def test_the_model_cache_key_changes_with_the_data(only_the_user_cache):
    _write_cleanup(only_the_user_cache)
    before = default_model_path()
    assert default_model_path() == before
    _write_cleanup(only_the_user_cache, formulas=["F B", "F & C F R", "G ! R"])
    assert default_model_path() != before
