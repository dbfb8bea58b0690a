"""Dialog turns run on a pool of threads: a slow turn does not hold up others, a session's turns never overlap."""

from __future__ import annotations

import threading
from collections.abc import Iterator
from concurrent.futures import ThreadPoolExecutor

import pytest

from clarinav.server.database import ConflictError, ServerDatabase
from clarinav.server.dialogs import DialogService, dialog_threads
from clarinav.server.worlds import WorldCatalogue

from .conftest import WORLDS


class CountingTranslator:
    """The test translator, counting (under a lock) how many translations ran: one per turn that plans."""

    def __init__(self, inner) -> None:
        self.inner = inner
        self.name = inner.name
        self.calls = 0
        self._lock = threading.Lock()

    def translate(self, text, world):
        with self._lock:
            self.calls += 1
        return self.inner.translate(text, world)


@pytest.fixture
def service(database, detector, translator) -> Iterator[DialogService]:
    store = ServerDatabase(database, durable=False)
    dialogs = DialogService(store, WorldCatalogue(WORLDS, store), detector=detector,
                            translator=CountingTranslator(translator))
    try:
        yield dialogs
    finally:
        dialogs.close()
        store.close()


def test_the_pool_has_more_than_one_thread():
    assert 2 <= dialog_threads() <= 4


def test_a_blocked_turn_does_not_hold_up_another(service):
    release = threading.Event()
    slow = threading.Thread(target=service.on_dialog_thread, args=(lambda: release.wait(30),))
    slow.start()
    try:
        with ThreadPoolExecutor(1) as caller:
            quick = caller.submit(service.on_dialog_thread, lambda: threading.current_thread().name)
            assert quick.result(timeout=10).startswith("clarinav-dialog")
    finally:
        release.set()
        slow.join(30)


def test_concurrent_messages_to_one_session_run_one_turn(service):
    user, _ = service.database.add_user("alice")
    record = service.create(user, "paper", None, confirm=False, max_questions=3).session
    requests = 4
    start = threading.Barrier(requests)

    def send(_: int) -> str:
        start.wait(10)
        try:
            service.post(user, record, "go to the red room")
        except ConflictError:
            return "conflict"
        return "ok"

    with ThreadPoolExecutor(requests) as pool:
        outcomes = sorted(pool.map(send, range(requests)))
    assert outcomes == ["conflict"] * (requests - 1) + ["ok"]
    assert service.translator.calls == 1   # the losers were refused before their turn ran
    stored = service.get(user, record.id)
    assert stored.revision == record.revision + 1
    assert [entry["role"] for entry in stored.transcript].count("user") == 1


def test_sessions_of_different_users_run_side_by_side(service):
    users = [service.database.add_user(f"user{i}")[0] for i in range(4)]
    start = threading.Barrier(len(users))

    def dialog(user) -> str:
        start.wait(10)
        turn = service.create(user, "paper", "go to the red room", confirm=False, max_questions=3)
        return turn.events[-1]["type"]

    with ThreadPoolExecutor(len(users)) as pool:
        outcomes = list(pool.map(dialog, users))
    assert outcomes == ["plan"] * len(users)
    assert service.translator.calls == len(users)


def test_turns_load_only_the_translator(database, translator, monkeypatch):
    def no_detector():
        raise AssertionError("a turn loaded the ambiguity detector")

    monkeypatch.setattr("clarinav.dialog.session.default_detector", no_detector)
    store = ServerDatabase(database, durable=False)
    dialogs = DialogService(store, WorldCatalogue(WORLDS, store), translator=translator)
    try:
        dialogs.load_models()
        user, _ = store.add_user("alice")
        asked = dialogs.create(user, "paper", "go to the room", confirm=False, max_questions=3)
        assert asked.events[-1]["type"] == "question"
        planned = dialogs.post(user, asked.session, "the red room")
        assert planned.events[-1]["type"] == "plan"
        assert dialogs.detector is None
    finally:
        dialogs.close()
        store.close()
