"""The HTTP API on both stores: worlds, a dialog with a clarification, plans, preferences."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from clarinav.dialog import DialogSession
from clarinav.memory import open_store
from clarinav.world import load_world

WORLDS = Path(__file__).resolve().parents[2] / "worlds"

INSTRUCTION = "Go to the room and then pass by the red room"


def test_health_needs_no_token_and_reports_the_backend(api, database):
    answer = api.get("/health")
    assert answer.status_code == 200
    assert answer.json() == {"status": "ok", "database": "postgresql" if "://" in database else "sqlite"}


def test_openapi_describes_the_routes_and_the_bearer_scheme(api):
    schema = api.get("/openapi.json").json()
    assert {"/api/worlds", "/api/sessions", "/api/sessions/{session_id}/messages", "/api/plans/{plan_id}",
            "/api/preferences", "/health"} <= set(schema["paths"])
    assert any(s.get("scheme") == "bearer" for s in schema["components"]["securitySchemes"].values())


def test_worlds_are_listed_and_served_as_the_yaml_contract(api):
    headers = api.user("alice")
    names = {w["name"] for w in api.get("/api/worlds", headers=headers).json()["worlds"]}
    assert {"paper", "office", "house"} <= names
    world = api.get("/api/worlds/paper", headers=headers).json()
    assert world == load_world(WORLDS / "paper.yaml").to_dict()
    assert api.get("/api/worlds/atlantis", headers=headers).status_code == 404


def test_an_uploaded_world_is_validated_stored_and_offered(api):
    headers = {**api.user("alice"), "Content-Type": "application/yaml"}
    text = (WORLDS / "paper.yaml").read_text().replace("name: paper", "name: paper-copy")
    created = api.post("/api/worlds", headers=headers, content=text)
    assert created.status_code == 201 and created.json()["name"] == "paper-copy"
    assert "paper-copy" in {w["name"] for w in api.get("/api/worlds", headers=headers).json()["worlds"]}
    assert api.get("/api/worlds/paper-copy", headers=headers).json()["regions"][0]["id"] == "hall"
    again = api.post("/api/worlds", headers=headers, content=text)
    assert again.status_code == 409 and "already exists" in again.json()["message"]
    clash = api.post("/api/worlds", headers=headers, content=(WORLDS / "paper.yaml").read_text())
    assert clash.status_code == 409


@pytest.mark.parametrize(("text", "expected"), [
    ("name: bad\nregions:\n  - id: Hall\n    shape: {box: [[0, 0], [1, 1]]}\n", "line 3"),
    ("name: bad\nregions: 3\n", "field 'regions'"),
    ("regions:\n  - id: hall\n    shape: {box: [[0, 0], [1, 1]]}\n", "needs a 'name'"),
    ("name: [unclosed\n", "upload.yaml"),
])
def test_an_invalid_world_upload_is_422_with_the_loaders_message(api, text, expected):
    answer = api.post("/api/worlds", headers={**api.user("alice"), "Content-Type": "application/yaml"}, content=text)
    assert answer.status_code == 422
    assert expected in answer.json()["message"]


def test_a_world_upload_must_be_yaml(api):
    answer = api.post("/api/worlds", headers=api.user("alice"), json={"name": "x"})
    assert answer.status_code == 415


def test_a_dialog_asks_then_plans_with_the_same_events_as_the_dialog_itself(api, tmp_path, detector, translator):
    headers = api.user("alice")
    created = api.post("/api/sessions", headers=headers,
                       json={"world": "paper", "instruction": INSTRUCTION, "confirm": False})
    assert created.status_code == 201
    first = created.json()
    question = first["events"][-1]
    assert question["type"] == "question" and question["kind"] == "clarify"
    assert {"green_room", "blue_room"} <= set(question["options"])
    session_id = first["session"]["id"]
    second = api.post(f"/api/sessions/{session_id}/messages", headers=headers, json={"text": "the green room"})
    assert second.status_code == 200
    body = second.json()
    assert [e["type"] for e in body["events"]] == ["spec", "plan"]
    assert body["events"][0]["ltl"] == "F(green_room & F red_room)"
    assert body["session"]["finished"] is False and body["plan_id"]
    assert body["session"]["position"]["region"] == "red_room" and body["session"]["state"] == "await_instruction"

    with open_store(tmp_path / "direct.sqlite3") as store:
        direct = DialogSession(load_world(WORLDS / "paper.yaml"), "someone", store=store, detector=detector,
                               translator=translator, confirm=False)
        expected = [[e.to_json() for e in direct.reply(turn)] for turn in (INSTRUCTION, "the green room")]
    strip = [{k: v for k, v in e.items() if k != "time_ms"} for e in first["events"] + body["events"]]
    assert strip == [{k: v for k, v in e.items() if k != "time_ms"} for e in expected[0] + expected[1]]

    stored = api.get(f"/api/sessions/{session_id}", headers=headers).json()
    assert [entry["role"] for entry in stored["transcript"]] == ["user", "robot", "user", "robot", "robot"]
    assert stored["transcript"][-1]["plan_id"] == body["plan_id"]
    assert session_id in {s["id"] for s in api.get("/api/sessions", headers=headers).json()["sessions"]}

    plan = api.get(f"/api/plans/{body['plan_id']}", headers=headers).json()
    assert plan["plan"]["regions"] == body["events"][1]["regions"] and plan["session_id"] == session_id
    png = api.get(f"/api/plans/{body['plan_id']}/image.png", headers=headers)
    assert png.headers["content-type"] == "image/png" and png.content.startswith(b"\x89PNG")
    svg = api.get(f"/api/plans/{body['plan_id']}/image.svg", headers=headers)
    assert svg.headers["content-type"].startswith("image/svg+xml") and b"<svg" in svg.content
    assert api.get(f"/api/plans/{body['plan_id']}/image.gif", headers=headers).status_code == 422

    ended = api.post(f"/api/sessions/{session_id}/end", headers=headers)
    assert ended.status_code == 200 and ended.json()["session"]["finished"] is True
    assert [e["kind"] for e in ended.json()["events"]] == ["ended"]
    finished = api.post(f"/api/sessions/{session_id}/messages", headers=headers, json={"text": "again"})
    assert finished.status_code == 409 and "ended" in finished.json()["message"]


def _say(client, headers, session_id, text):
    answer = client.post(f"/api/sessions/{session_id}/messages", headers=headers, json={"text": text})
    assert answer.status_code == 200, answer.text
    return answer.json()


def test_a_conversation_plans_errand_after_errand_from_where_the_robot_is(api):
    headers = api.user("alice")
    created = api.post("/api/sessions", headers=headers,
                       json={"world": "office", "instruction": "Go to the kitchen", "confirm": False}).json()
    session_id = created["session"]["id"]
    first = created["events"][-1]
    assert first["type"] == "plan" and first["regions"][0] == "lobby"
    second = _say(api, headers, session_id, "Now go to the lab")
    [plan] = [e for e in second["events"] if e["type"] == "plan"]
    assert plan["regions"][0] == created["session"]["position"]["region"] == first["regions"][-1]
    where = _say(api, headers, session_id, "where are you?")
    assert [(e["type"], e["kind"]) for e in where["events"]] == [("info", "position")]
    assert where["events"][0]["details"]["region"] == plan["regions"][-1]
    back = _say(api, headers, session_id, "go back to where you started")
    assert [e for e in back["events"] if e["type"] == "plan"][0]["ltl"] == "F lobby"
    stored = api.get(f"/api/sessions/{session_id}", headers=headers).json()
    assert [p["errand"] for p in stored["plans"]] == [1, 2, 3]
    assert [p["plan"]["ltl"] for p in stored["plans"]] == ["F kitchen", "F lab", "F lobby"]
    assert stored["finished"] is False and stored["errands"] == 3
    bye = _say(api, headers, session_id, "bye")
    assert bye["session"]["finished"] is True


def test_control_words_and_a_correction_over_http(api):
    headers = api.user("alice")
    session_id = api.post("/api/sessions", headers=headers, json={"world": "office", "confirm": False}
                          ).json()["session"]["id"]
    asked = _say(api, headers, session_id, "Go to the meeting room")
    assert asked["events"][-1]["kind"] == "clarify"
    cancelled = _say(api, headers, session_id, "never mind")
    assert [(e["type"], e["kind"]) for e in cancelled["events"]] == [("info", "cancelled")]
    assert cancelled["session"]["state"] == "await_instruction"
    _say(api, headers, session_id, "Go to the meeting room")
    planned = _say(api, headers, session_id, "the big one")
    assert planned["events"][0]["ltl"] == "F meeting_room_a"
    corrected = _say(api, headers, session_id, "no, I meant the small one")
    kinds = [e["type"] for e in corrected["events"]]
    assert kinds == ["info", "spec", "plan"] and corrected["events"][1]["ltl"] == "F meeting_room_b"
    assert corrected["events"][2]["regions"][0] == "lobby"
    plans = api.get(f"/api/sessions/{session_id}", headers=headers).json()["plans"]
    assert [p["plan"]["ltl"] for p in plans] == ["F meeting_room_a", "F meeting_room_b"]


def test_a_conversation_survives_a_server_restart(make_app):
    from fastapi.testclient import TestClient

    with TestClient(make_app()) as first:
        _, token = first.app.state.services.database.add_user("alice")
        headers = {"Authorization": f"Bearer {token}"}
        created = first.post("/api/sessions", headers=headers,
                             json={"world": "office", "instruction": "Go to the kitchen", "confirm": False}).json()
        session_id = created["session"]["id"]
        _say(first, headers, session_id, "you are in the library now")
    with TestClient(make_app()) as restarted:
        answer = _say(restarted, headers, session_id, "where are you?")
        assert answer["events"][0]["details"]["region"] == "library"
        plan = [e for e in _say(restarted, headers, session_id, "go to the lab")["events"] if e["type"] == "plan"]
        assert plan[0]["regions"][0] == "library"
        back = [e for e in _say(restarted, headers, session_id, "go back")["events"] if e["type"] == "plan"]
        assert back[0]["ltl"] == "F library"


def test_messages_stream_as_server_sent_events(api):
    headers = api.user("alice")
    session_id = api.post("/api/sessions", headers=headers, json={"world": "paper", "confirm": False}).json()
    answer = api.post(f"/api/sessions/{session_id['session']['id']}/messages",
                      headers={**headers, "Accept": "text/event-stream"}, json={"text": INSTRUCTION})
    assert answer.status_code == 200 and answer.headers["content-type"].startswith("text/event-stream")
    blocks = [block for block in answer.text.split("\n\n") if block.strip()]
    names = [block.split("\n")[0].removeprefix("event: ") for block in blocks]
    assert names == ["question", "done"]
    question = json.loads(blocks[0].split("\n")[1].removeprefix("data: "))
    assert question["type"] == "question" and question["kind"] == "clarify"


def test_a_session_goes_on_in_another_server_process(make_app):
    """Two apps on one database stand for two processes (or machines): either can answer any turn."""
    from fastapi.testclient import TestClient

    with TestClient(make_app()) as first, TestClient(make_app()) as second:
        _, token = first.app.state.services.database.add_user("alice")
        headers = {"Authorization": f"Bearer {token}"}
        created = first.post("/api/sessions", headers=headers,
                             json={"world": "paper", "instruction": INSTRUCTION, "confirm": False}).json()
        answer = second.post(f"/api/sessions/{created['session']['id']}/messages", headers=headers,
                             json={"text": "the blue room"})
        assert answer.status_code == 200
        assert answer.json()["events"][0]["ltl"] == "F(blue_room & F red_room)"
        assert first.get(f"/api/plans/{answer.json()['plan_id']}", headers=headers).status_code == 200


def test_a_preference_learnt_in_a_dialog_is_listed_and_reused(api):
    headers = api.user("alice")
    first = api.post("/api/sessions", headers=headers,
                     json={"world": "paper", "instruction": "Go to my favourite room", "confirm": False}).json()
    assert first["events"][-1]["kind"] == "preference"
    api.post(f"/api/sessions/{first['session']['id']}/messages", headers=headers, json={"text": "the red room"})
    preferences = api.get("/api/preferences", headers=headers).json()["preferences"]
    assert [(p["key"], p["regions"], p["world"]) for p in preferences] == [("favourite room", ["red_room"], "paper")]
    assert "user" not in preferences[0]
    again = api.post("/api/sessions", headers=headers,
                     json={"world": "paper", "instruction": "Go to my favourite room", "confirm": False}).json()
    assert [e["type"] for e in again["events"]] == ["spec", "plan"]


def test_preferences_are_set_listed_and_forgotten(api):
    headers = api.user("alice")
    answer = api.put("/api/preferences", headers=headers,
                     json={"world": "paper", "key": "My favorite room", "regions": ["green_room"]})
    assert answer.status_code == 200 and answer.json()["key"] == "favourite room"
    api.put("/api/preferences", headers=headers, json={"world": "house", "key": "quiet room", "regions": ["garden"]})
    assert len(api.get("/api/preferences", headers=headers).json()["preferences"]) == 2
    assert len(api.get("/api/preferences?world=house", headers=headers).json()["preferences"]) == 1
    removed = api.delete("/api/preferences", headers=headers, params={"world": "paper", "key": "favourite room"})
    assert removed.json() == {"removed": 1}
    assert [p["world"] for p in api.get("/api/preferences", headers=headers).json()["preferences"]] == ["house"]
    unknown = api.put("/api/preferences", headers=headers,
                      json={"world": "paper", "key": "favourite room", "regions": ["kitchen"]})
    assert unknown.status_code == 422 and "unknown region(s) 'kitchen'" in unknown.json()["message"]


def test_a_version_2_database_is_migrated_and_its_sessions_go_on(tmp_path, detector, translator):
    """Step 3 adds the robot's region and plan numbers to a database a previous clarinav wrote (schema 2,
    one-errand sessions with a version-1 dialog state): old rows stay readable, a waiting session goes on."""
    import sqlite3

    from fastapi.testclient import TestClient

    from clarinav.memory import migrations
    from clarinav.server import ServerSettings, create_app
    from clarinav.server.tokens import hash_token

    path = tmp_path / "old.sqlite3"
    with sqlite3.connect(path) as old:
        old.execute(migrations.SCHEMA_VERSION_TABLE["sqlite"])
        for step in migrations.MIGRATIONS[:2]:
            for statement in step.sqlite:
                old.execute(statement)
            old.execute("INSERT INTO schema_version (version, description) VALUES (?, ?)",
                        (step.version, step.description))
        old.execute("INSERT INTO users VALUES ('u1', 'alice', ?, '2026-12-01T00:00:00+00:00')",
                    (hash_token("old-token"),))
        state = {"version": 1, "world": "paper", "user": "u1", "state": "await_clarification",
                 "instruction": INSTRUCTION, "text": INSTRUCTION,
                 "pending": {"kind": "clarify", "text": "the room", "start": 6, "end": 14,
                             "candidates": ["red_room", "green_room", "blue_room"], "status": "ambiguous",
                             "key": None, "negated": False},
                 "options": ["red_room", "green_room", "blue_room"], "asked": {"clarify": 1, "preference": 0,
                                                                             "confirm": 0},
                 "carried": "", "spec": None, "max_questions": 3, "confirm": False, "ambiguity": [0.9],
                 "rewrites": [], "remembered": [], "warnings": []}
        old.execute("INSERT INTO dialog_sessions VALUES ('s1', 'u1', 'paper', ?, '[]', 0, 0, "
                    "'2026-12-01T00:00:00+00:00', '2026-12-01T00:00:00+00:00')", (json.dumps(state),))
    settings = ServerSettings(database=str(path), worlds=WORLDS, warm_up=False, durable=False)
    with TestClient(create_app(settings, detector=detector, translator=translator)) as client:
        headers = {"Authorization": "Bearer old-token"}
        with sqlite3.connect(path) as migrated:
            assert migrated.execute("SELECT MAX(version) FROM schema_version").fetchone()[0] == \
                migrations.latest_version()
            assert migrated.execute("SELECT position FROM dialog_sessions").fetchone()[0] is None
        answer = _say(client, headers, "s1", "the green room")
        assert [e["type"] for e in answer["events"]] == ["spec", "plan"]
        assert answer["session"]["position"]["region"] == "red_room" and not answer["session"]["finished"]
        assert client.get("/api/sessions/s1", headers=headers).json()["plans"][0]["errand"] == 1
        with sqlite3.connect(path) as migrated:
            assert migrated.execute("SELECT position FROM dialog_sessions").fetchone()[0] == "red_room"
