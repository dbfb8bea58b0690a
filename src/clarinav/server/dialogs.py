"""Dialog sessions over HTTP: each request resumes the stored `DialogSession`, runs one turn, stores it back.

Nothing about a conversation lives in the process between requests (the state is `to_state()` JSON in
the database), so any server process can answer any turn. The turn is written with optimistic
concurrency: when two requests answer the same session at once, one wins and the other gets a conflict
(409) without writing anything. Preferences the turn learnt are already in the store by then (the dialog
writes them as the user answers), which is what the user said either way.

The language models keep per-thread state (the embedding cache holds a SQLite connection usable only by
the thread that opened it), and their work is CPU-bound under the GIL anyway, so every dialog turn of a
process runs on one dedicated thread, in arrival order; a deployment scales with processes.
"""

from __future__ import annotations

import uuid
from collections.abc import Callable
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from typing import Any, TypeVar

from clarinav.dialog import DialogSession, PlanEvent
from clarinav.server.database import ConflictError, ServerDatabase, SessionRecord, User
from clarinav.server.worlds import WorldCatalogue

T = TypeVar("T")
MAX_TURNS = 40
"""User messages per session; a conversation that needs more should start again."""


@dataclass(frozen=True)
class Turn:
    """What one request produced: the stored session, the dialog's events, and the plan's id if one was made."""

    session: SessionRecord
    events: list[dict[str, Any]]
    plan_id: str | None

    def to_json(self) -> dict[str, Any]:
        return {"session": self.session.summary(), "events": self.events, "plan_id": self.plan_id}


class FinishedSessionError(ConflictError):
    """The session already ended (with a plan or without), or is too long; the client starts a new one."""


class DialogService:
    """Creates and continues users' sessions; `detector` and `translator` are shared by every session."""

    def __init__(self, database: ServerDatabase, worlds: WorldCatalogue, *, detector: Any = None,
                 translator: Any = None) -> None:
        self.database, self.worlds = database, worlds
        self.detector, self.translator = detector, translator
        self._worker = ThreadPoolExecutor(max_workers=1, thread_name_prefix="clarinav-dialog")

    def on_dialog_thread(self, work: Callable[[], T]) -> T:
        """Run `work` on the thread every dialog turn of this process runs on, and wait for it."""
        return self._worker.submit(work).result()

    def close(self) -> None:
        self._worker.shutdown(wait=True, cancel_futures=True)

    def create(self, user: User, world_name: str, instruction: str | None, *, confirm: bool,
               max_questions: int) -> Turn:
        """A new session for `user` on `world_name`, running the instruction as its first turn when given."""
        world = self.worlds.get(world_name)
        session = DialogSession(world, user.id, store=self.database.preferences, detector=self.detector,
                                translator=self.translator, max_questions=max_questions, confirm=confirm)
        transcript: list[dict[str, Any]] = []
        events, plan = self.on_dialog_thread(lambda: self._run(session, instruction, transcript)) if instruction \
            else ([], None)
        record = self.database.create_session(user.id, world.name, session.to_state(), transcript,
                                              session.finished, plan)
        return Turn(record, events, plan[0] if plan else None)

    def get(self, user: User, session_id: str) -> SessionRecord | None:
        """The user's session, or None (also when it is another user's)."""
        return self.database.session(user.id, session_id)

    def post(self, user: User, record: SessionRecord, text: str) -> Turn:
        """Run the user's message as the session's next turn and store the result."""
        if record.finished:
            raise FinishedSessionError(f"session {record.id} is finished; create a new session")
        if sum(1 for entry in record.transcript if entry.get("role") == "user") >= MAX_TURNS:
            raise FinishedSessionError(f"session {record.id} has reached {MAX_TURNS} messages; create a new "
                                       "session")
        world = self.worlds.get(record.world)
        session = DialogSession.from_state(record.state, world, store=self.database.preferences,
                                           detector=self.detector, translator=self.translator)
        transcript = list(record.transcript)
        events, plan = self.on_dialog_thread(lambda: self._run(session, text, transcript))
        updated = self.database.save_turn(record, session.to_state(), transcript, session.finished, plan)
        return Turn(updated, events, plan[0] if plan else None)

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
