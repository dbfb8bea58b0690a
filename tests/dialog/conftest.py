"""Shared fixtures: the grammar-only translator and temporary memory (the light detector is in tests/conftest.py)."""

from __future__ import annotations

from pathlib import Path

import pytest

from clarinav.world import World, load_world

WORLDS = Path(__file__).resolve().parents[2] / "worlds"


@pytest.fixture(scope="session")
def translator():
    from clarinav.language.translate import EmbeddedTranslator

    return EmbeddedTranslator(use_model=False)


@pytest.fixture(scope="session")
def worlds() -> dict[str, World]:
    return {name: load_world(WORLDS / f"{name}.yaml") for name in ("paper", "office", "house", "studio", "school")}


@pytest.fixture
def store(tmp_path):
    from clarinav.memory import open_store

    with open_store(tmp_path / "memory.sqlite3") as opened:
        yield opened


@pytest.fixture
def make_session(detector, translator, store, worlds):
    from clarinav.dialog import DialogSession

    def make(world: str = "paper", user: str = "alice", *, confirm: bool = False, **options):
        return DialogSession(worlds[world], user, store=options.pop("store", store), detector=detector,
                             translator=options.pop("translator", translator), confirm=confirm, **options)

    return make


@pytest.fixture
def use_test_models(monkeypatch, detector, translator):
    """Make the CLI's default detector and translator the fast test ones."""
    import clarinav.dialog.session as session_module
    import clarinav.language.translate as translate_module

    monkeypatch.setattr(session_module, "_DEFAULT_DETECTOR", [detector])
    monkeypatch.setattr(translate_module, "_DEFAULT", [translator])
