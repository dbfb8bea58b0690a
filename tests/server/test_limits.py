"""Request limits and error bodies: 413 for large bodies, 422 naming the field, generic 500s, 409 conflicts."""

from __future__ import annotations

import logging

from clarinav.server.database import ConflictError


def test_a_body_over_the_limit_is_413_by_its_declared_length(make_app):
    from fastapi.testclient import TestClient

    with TestClient(make_app(max_body_bytes=1000)) as client:
        _, token = client.app.state.services.database.add_user("alice")
        answer = client.post("/api/sessions", headers={"Authorization": f"Bearer {token}"},
                             content=b'{"world": "' + b"x" * 2000 + b'"}')
        assert answer.status_code == 413 and answer.json()["error"] == "too_large"


def test_a_streamed_body_over_the_limit_is_413(make_app):
    from fastapi.testclient import TestClient

    def chunks():
        for _ in range(10):
            yield b"name: x\n" + b"#" * 500 + b"\n"

    with TestClient(make_app(max_body_bytes=1000)) as client:
        _, token = client.app.state.services.database.add_user("alice")
        answer = client.post("/api/worlds", headers={"Authorization": f"Bearer {token}",
                                                     "Content-Type": "application/yaml"}, content=chunks())
        assert answer.status_code == 413


def test_invalid_bodies_are_422_naming_the_field(api):
    headers = api.user("alice")
    cases = [({"world": "paper", "max_questions": 0}, "body.max_questions"),
             ({"world": "paper", "colour": "red"}, "body.colour"),
             ({}, "body.world"),
             ({"world": "paper", "instruction": "x" * 2001}, "body.instruction")]
    for body, field in cases:
        answer = api.post("/api/sessions", headers=headers, json=body)
        assert answer.status_code == 422, body
        assert field in answer.json()["message"] and "x" * 50 not in answer.text
    session = api.post("/api/sessions", headers=headers, json={"world": "paper"}).json()["session"]["id"]
    for text in ["", "   "]:
        answer = api.post(f"/api/sessions/{session}/messages", headers=headers, json={"text": text})
        assert answer.status_code == 422 and "body.text" in answer.json()["message"]
    broken = api.post(f"/api/sessions/{session}/messages", headers={**headers, "Content-Type": "application/json"},
                      content=b"{not json")
    assert broken.status_code == 422


def test_an_unexpected_error_is_a_generic_500_logged_with_its_traceback(api, monkeypatch, caplog):
    headers = api.user("alice")

    def explode(*args, **kwargs):
        raise RuntimeError("secret internal detail")

    monkeypatch.setattr(api.app.state.services.dialogs, "create", explode)
    with caplog.at_level(logging.ERROR, logger="clarinav.server"):
        answer = api.post("/api/sessions", headers=headers, json={"world": "paper"})
    assert answer.status_code == 500
    assert answer.json() == {"error": "internal", "message": "internal server error"}
    assert "secret" not in answer.text and "Traceback" not in answer.text
    assert any("secret internal detail" in (record.exc_text or "") for record in caplog.records)


def test_a_stale_turn_is_refused_as_a_conflict(api):
    headers = api.user("alice")
    created = api.post("/api/sessions", headers=headers, json={"world": "paper"}).json()
    database = api.app.state.services.database
    user = database.user_for_token(headers["Authorization"].removeprefix("Bearer "))
    stale = database.session(user.id, created["session"]["id"])
    database.save_turn(stale, stale.state, stale.transcript, False)
    try:
        database.save_turn(stale, stale.state, stale.transcript, False)
    except ConflictError as error:
        assert "changed by another request" in str(error)
    else:
        raise AssertionError("a second write from the same revision must conflict")
