"""Every API answer says where its time went (Server-Timing) and the server logs one line per request."""

from __future__ import annotations

import logging


def phases_of(answer) -> dict[str, float]:
    found = {}
    for item in answer.headers["server-timing"].split(","):
        name, _, duration = item.strip().partition(";dur=")
        found[name] = float(duration)
    return found


def test_a_planned_turn_reports_its_phases_in_the_header_and_the_log(api, caplog):
    headers = api.user("alice")
    with caplog.at_level(logging.INFO, logger="clarinav.server.timing"):
        answer = api.post("/api/sessions", headers=headers,
                          json={"world": "paper", "instruction": "Go to the red room", "confirm": False})
    assert answer.status_code == 201 and answer.json()["plan_id"] is not None
    phases = phases_of(answer)
    assert {"total", "auth", "queue", "turn", "turn.cpu", "ground", "translate", "plan", "plan.search",
            "db.write", "gc"} <= set(phases)
    assert all(ms >= 0 for ms in phases.values())
    assert phases["total"] >= phases["turn"] >= phases["translate"]
    lines = [r.getMessage() for r in caplog.records if r.name == "clarinav.server.timing"]
    assert any(line.startswith("POST /api/sessions 201 total=") and " translate=" in line for line in lines)


def test_a_message_in_a_session_is_timed_with_its_read_and_lock(api):
    headers = api.user("alice")
    session = api.post("/api/sessions", headers=headers, json={"world": "paper", "confirm": False}).json()
    answer = api.post(f"/api/sessions/{session['session']['id']}/messages", headers=headers,
                      json={"text": "where are you?"})
    assert answer.status_code == 200
    assert {"total", "db.read", "lock", "models", "queue", "turn", "db.write"} <= set(phases_of(answer))


def test_errors_and_the_page_outside_the_api(api):
    assert "total" in phases_of(api.get("/api/me"))           # 401, still timed
    assert "server-timing" not in api.get("/health").headers   # not an /api route
