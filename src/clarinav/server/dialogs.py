"""Dialog sessions over HTTP: each request resumes the stored `DialogSession`, runs one turn, stores it back.

A session is a conversation: it takes errand after errand (the robot's position, the errands and their
plans are in the stored state and the `plans` table) until the user ends it ("exit", "quit", "bye" or
`POST /api/sessions/{id}/end`); only then is it `finished` and further messages get 409.

Nothing about a conversation lives in the process between requests (the state is `to_state()` JSON in
the database), so any server process can answer any turn. The turn is written with optimistic
concurrency: when two requests answer the same session at once, one wins and the other gets a conflict
(409) without writing anything. Preferences the turn learnt are already in the store by then (the dialog
writes them as the user answers), which is what the user said either way.

Turns run on a small pool of dialog threads (`dialog_threads()`), so a cheap question turn does not wait
behind another user's 300 ms plan: Python switches threads every few milliseconds, and BLAS and SQLite
release the GIL while they work. The models are shared by the threads: the one a turn uses, the translator,
is loaded once under a lock (`load_models`; the ambiguity detector decides nothing in a turn, so it is not
loaded), and the embedding cache opens one SQLite connection per thread. A session's own turns
never run at once: a per-session lock orders them within the process, and a turn whose session changed
while it waited is refused (409) before it runs.
"""

from __future__ import annotations

import contextvars
import os
import threading
import time
import uuid
import weakref
from collections.abc import Callable
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, TypeVar

from clarinav.dialog import DialogSession, PlanEvent
from clarinav.server.database import ConflictError, ServerDatabase, SessionRecord, User
from clarinav.server.worlds import WorldCatalogue
from clarinav.timing import add_time, phase

if TYPE_CHECKING:
    from clarinav.dialog.understanding import Detector
    from clarinav.language.translate import Translator

T = TypeVar("T")
MAX_TURNS = 400
"""User messages per session; a conversation that needs more should start again."""


def dialog_threads() -> int:
    """Threads that run dialog turns: two per core, at most four (more would only add GIL contention)."""
    return min(4, 2 * (os.cpu_count() or 1))


@dataclass(frozen=True)
class Turn:
    """What one request produced: the stored session, the dialog's events, and the plan's id if one was made."""

    session: SessionRecord
    events: list[dict[str, Any]]
    plan_id: str | None

    def to_json(self) -> dict[str, Any]:
        return {"session": self.session.summary(), "events": self.events, "plan_id": self.plan_id}


class FinishedSessionError(ConflictError):
    """The conversation was ended by the user, or is too long; the client starts a new one."""


class DialogService:
    """Creates and continues users' sessions; `detector` and `translator` are shared by every session (a
    session without a detector loads the default one only if its `ambiguity` is read, which no turn does)."""

    def __init__(self, database: ServerDatabase, worlds: WorldCatalogue, *, detector: Detector | None = None,
                 translator: Translator | None = None) -> None:
        self.database, self.worlds = database, worlds
        self.detector, self.translator = detector, translator
        self._workers = ThreadPoolExecutor(max_workers=dialog_threads(), thread_name_prefix="clarinav-dialog")
        self._session_locks: weakref.WeakValueDictionary[str, threading.Lock] = weakref.WeakValueDictionary()
        self._session_locks_guard = threading.Lock()
        self._models_lock = threading.Lock()

    def load_models(self) -> None:
        """Load the default translator once, before threads share it (no double loading): the one model every
        turn that plans uses."""
        if self.translator is not None:
            return
        with self._models_lock:
            if self.translator is None:
                from clarinav.language.translate import default_translator

                self.translator = default_translator().load()

    def on_dialog_thread(self, work: Callable[[], T]) -> T:
        """Run `work` on one of the dialog threads and wait for it, in a copy of the caller's context (so
        its phases go to the request's recorder: `queue` before it starts, `turn` and `turn.cpu` for it)."""
        submitted = time.perf_counter()

        def timed() -> T:
            began, cpu = time.perf_counter(), time.thread_time()
            add_time("queue", (began - submitted) * 1000.0)
            try:
                return work()
            finally:
                add_time("turn", (time.perf_counter() - began) * 1000.0)
                add_time("turn.cpu", (time.thread_time() - cpu) * 1000.0)

        return self._workers.submit(contextvars.copy_context().run, timed).result()

    def _session_lock(self, session_id: str) -> threading.Lock:
        """The lock a session's turns take in this process; dropped once no request holds a reference."""
        with self._session_locks_guard:
            lock = self._session_locks.get(session_id)
            if lock is None:
                lock = self._session_locks[session_id] = threading.Lock()
            return lock

    def close(self) -> None:
        self._workers.shutdown(wait=True, cancel_futures=True)

    def create(self, user: User, world_name: str, instruction: str | None, *, confirm: bool,
               max_questions: int) -> Turn:
        """A new session for `user` on `world_name`, running the instruction as its first turn when given."""
        world = self.worlds.get(world_name)
        with phase("models"):
            self.load_models()
        session = DialogSession(world, user.id, store=self.database.preferences, detector=self.detector,
                                translator=self.translator, max_questions=max_questions, confirm=confirm)
        transcript: list[dict[str, Any]] = []
        events, plan = self.on_dialog_thread(lambda: self._run(session, instruction, transcript)) if instruction \
            else ([], None)
        with phase("db.write"):
            stored = self.database.create_session(user.id, world.name, session.to_state(), transcript,
                                                  session.finished, plan)
        return Turn(stored, events, plan[0] if plan else None)

    def get(self, user: User, session_id: str) -> SessionRecord | None:
        """The user's session, or None (also when it is another user's)."""
        with phase("db.read"):
            return self.database.session(user.id, session_id)

    def post(self, user: User, record: SessionRecord, text: str) -> Turn:
        """Run the user's message as the session's next turn and store the result."""
        if sum(1 for entry in record.transcript if entry.get("role") == "user") >= MAX_TURNS:
            raise FinishedSessionError(f"session {record.id} has reached {MAX_TURNS} messages; create a new "
                                       "session")
        return self._turn(user, record, lambda session, transcript: self._run(session, text, transcript))

    def end(self, user: User, record: SessionRecord) -> Turn:
        """End the conversation (an errand in progress is dropped); later messages get 409."""
        return self._turn(user, record, self._end)

    def _turn(self, user: User, record: SessionRecord,
              work: Callable[[DialogSession, list[dict[str, Any]]],
                             tuple[list[dict[str, Any]], tuple[str, dict[str, Any]] | None]]) -> Turn:
        if record.finished:
            raise FinishedSessionError(f"session {record.id} has ended; create a new session")
        world = self.worlds.get(record.world)
        lock = self._session_lock(record.id)
        with phase("lock"):
            lock.acquire()
        try:
            with phase("db.read"):
                current = self.database.session(user.id, record.id)
            if current is None or current.revision != record.revision:
                raise ConflictError(f"session {record.id} was changed by another request; send the message again")
            with phase("models"):
                self.load_models()
            session = DialogSession.from_state(record.state, world, store=self.database.preferences,
                                               detector=self.detector, translator=self.translator)
            transcript = list(record.transcript)
            events, plan = self.on_dialog_thread(lambda: work(session, transcript))
            with phase("db.write"):
                updated = self.database.save_turn(record, session.to_state(), transcript, session.finished, plan)
        finally:
            lock.release()
        return Turn(updated, events, plan[0] if plan else None)

    @staticmethod
    def _end(session: DialogSession, transcript: list[dict[str, Any]]
             ) -> tuple[list[dict[str, Any]], tuple[str, dict[str, Any]] | None]:
        events = [event.to_json() for event in session.end()]
        transcript.extend({"role": "robot", "event": event} for event in events)
        return events, None

    @staticmethod
    def _run(session: DialogSession, text: str, transcript: list[dict[str, Any]]
             ) -> tuple[list[dict[str, Any]], tuple[str, dict[str, Any]] | None]:
        """One turn; appends it to `transcript` and returns the events and the (new id, plan) if one was made."""
        produced = session.reply(text)
        events = [event.to_json() for event in produced]
        plan = next(((uuid.uuid4().hex, event.plan) for event in produced if isinstance(event, PlanEvent)), None)
        transcript.append({"role": "user", "text": " ".join(text.split())})
        for event in events:
            entry: dict[str, Any] = {"role": "robot", "event": event}
            if event["type"] == "plan" and plan is not None:
                entry["plan_id"] = plan[0]
            transcript.append(entry)
        return events, plan
