"""Dialog sessions (conversations): create, read, post messages (JSON answer, or Server-Sent Events on
request), end. A session takes errand after errand until it is ended."""

from __future__ import annotations

import json
from collections.abc import Iterator
from typing import Any

from fastapi import APIRouter, HTTPException, Request
from fastapi.responses import StreamingResponse

from clarinav.server.auth import CurrentUser, Found
from clarinav.server.database import SessionRecord, User
from clarinav.server.dialogs import Turn
from clarinav.server.schemas import Message, SessionCreate
from clarinav.server.services import Services

router = APIRouter(prefix="/api/sessions", tags=["sessions"])
EVENT_STREAM = "text/event-stream"


@router.post("", status_code=201, summary="Start a session on a world, optionally with its first message")
def create_session(body: SessionCreate, request: Request, user: CurrentUser,
                   found: Found) -> Any:
    turn = found.dialogs.create(user, body.world, body.instruction, confirm=body.confirm,
                                max_questions=body.max_questions)
    return _answer(turn, request, status=201)


@router.get("", summary="The caller's sessions, newest first")
def list_sessions(user: CurrentUser, found: Found) -> dict[str, Any]:
    return {"sessions": [record.summary() for record in found.database.sessions(user.id)]}


@router.get("/{session_id}", summary="One of the caller's sessions with its transcript and plans in order "
                                     "(404 for anyone else)")
def get_session(session_id: str, user: CurrentUser,
                found: Found) -> dict[str, Any]:
    record = _own_session(found, user, session_id)
    plans = [{"id": plan.id, "errand": plan.errand, "created_at": plan.created_at, "plan": plan.plan}
             for plan in found.database.session_plans(user.id, session_id)]
    return {**record.summary(), "transcript": record.transcript, "plans": plans}


@router.post("/{session_id}/messages",
             summary="Say something in the session; the answer is the dialog's events (as `clarinav chat --json`)",
             description="With `Accept: text/event-stream` the events come as Server-Sent Events (event name = "
                         "event type) followed by a `done` event carrying the session and the plan id.")
def post_message(session_id: str, body: Message, request: Request, user: CurrentUser,
                 found: Found) -> Any:
    record = _own_session(found, user, session_id)
    return _answer(found.dialogs.post(user, record, body.text), request, status=200)


@router.post("/{session_id}/end", summary="End the conversation; later messages get 409",
             description="An errand in progress is dropped. The answer is a turn whose events are the `info` "
                         "event of kind `ended`.")
def end_session(session_id: str, request: Request, user: CurrentUser, found: Found) -> Any:
    record = _own_session(found, user, session_id)
    return _answer(found.dialogs.end(user, record), request, status=200)


def _own_session(found: Services, user: User, session_id: str) -> SessionRecord:
    record = found.dialogs.get(user, session_id)
    if record is None:
        raise HTTPException(404, f"no session {session_id}")
    return record


def _answer(turn: Turn, request: Request, status: int) -> Any:
    if EVENT_STREAM not in request.headers.get("accept", ""):
        from fastapi.responses import JSONResponse

        return JSONResponse(turn.to_json(), status_code=status)
    return StreamingResponse(_sse(turn), status_code=status, media_type=EVENT_STREAM,
                             headers={"Cache-Control": "no-store"})


def _sse(turn: Turn) -> Iterator[str]:
    for event in turn.events:
        yield f"event: {event['type']}\ndata: {json.dumps(event, ensure_ascii=False)}\n\n"
    done = {"session": turn.session.summary(), "plan_id": turn.plan_id}
    yield f"event: done\ndata: {json.dumps(done, ensure_ascii=False)}\n\n"
