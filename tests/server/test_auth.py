"""Authentication and isolation on both stores: 401 without a valid token, 404 for another user's data."""

from __future__ import annotations

import pytest

from clarinav.cli.main import main

PROTECTED = [("GET", "/api/me"), ("GET", "/api/worlds"), ("GET", "/api/worlds/paper"), ("POST", "/api/worlds"),
             ("DELETE", "/api/worlds/paper"),
             ("GET", "/api/sessions"), ("POST", "/api/sessions"), ("GET", "/api/sessions/x"),
             ("POST", "/api/sessions/x/messages"), ("GET", "/api/plans/x"), ("GET", "/api/plans/x/image.png"),
             ("GET", "/api/preferences"), ("PUT", "/api/preferences"), ("DELETE", "/api/preferences")]


@pytest.mark.parametrize("headers", [{}, {"Authorization": "Bearer wrong-token"}, {"Authorization": "Basic YTpi"},
                                     {"Authorization": "Bearer " + "x" * 500}])
def test_every_api_route_is_401_without_a_valid_token(api, headers):
    api.user("alice")
    for method, path in PROTECTED:
        answer = api.request(method, path, headers=headers)
        assert answer.status_code == 401, (method, path)
        assert answer.headers["www-authenticate"] == "Bearer"
        assert answer.json()["error"] == "unauthorized"


def test_the_page_and_health_need_no_token(api):
    assert api.get("/").status_code == 200
    assert api.get("/static/app.js").status_code == 200
    assert api.get("/health").status_code == 200


def test_a_token_names_its_user(api):
    alice, bob = api.user("alice"), api.user("bob")
    assert api.get("/api/me", headers=alice).json()["name"] == "alice"
    assert api.get("/api/me", headers=bob).json()["name"] == "bob"


def test_another_users_sessions_and_plans_are_404(api):
    alice, bob = api.user("alice"), api.user("bob")
    created = api.post("/api/sessions", headers=alice, json={"world": "paper", "confirm": False,
                                                             "instruction": "Go to the room and then the red room"})
    session_id = created.json()["session"]["id"]
    done = api.post(f"/api/sessions/{session_id}/messages", headers=alice, json={"text": "the green room"}).json()
    plan_id = done["plan_id"]
    assert plan_id
    for method, path in [("GET", f"/api/sessions/{session_id}"), ("POST", f"/api/sessions/{session_id}/messages"),
                         ("GET", f"/api/plans/{plan_id}"), ("GET", f"/api/plans/{plan_id}/image.svg")]:
        answer = api.request(method, path, headers=bob, json={"text": "the blue room"})
        assert answer.status_code == 404, (method, path)
        assert session_id not in answer.text or "no session" in answer.json()["message"]
    assert api.get("/api/sessions", headers=bob).json() == {"sessions": []}
    assert api.get(f"/api/sessions/{session_id}", headers=alice).status_code == 200


def test_preferences_are_only_ever_the_callers(api):
    alice, bob = api.user("alice"), api.user("bob")
    api.put("/api/preferences", headers=alice, json={"world": "paper", "key": "favourite room",
                                                     "regions": ["red_room"]})
    assert api.get("/api/preferences", headers=bob).json() == {"preferences": []}
    assert api.delete("/api/preferences", headers=bob).json() == {"removed": 0}
    api.put("/api/preferences", headers=bob, json={"world": "paper", "key": "favourite room",
                                                   "regions": ["blue_room"]})
    [kept] = api.get("/api/preferences", headers=alice).json()["preferences"]
    assert kept["regions"] == ["red_room"]
    assert api.put("/api/preferences", headers=bob, json={"world": "paper", "key": "k", "regions": ["red_room"],
                                                          "user": "alice"}).status_code == 422


def test_the_users_command_issues_lists_and_revokes_tokens(api, database, capsys):
    assert main(["users", "add", "carol", "--database", database]) == 0
    token = capsys.readouterr().out.strip()
    headers = {"Authorization": f"Bearer {token}"}
    assert api.get("/api/me", headers=headers).json()["name"] == "carol"
    assert main(["users", "add", "carol", "--database", database]) == 2
    assert "already exists" in capsys.readouterr().err
    assert main(["users", "list", "--database", database, "--json"]) == 0
    listed = capsys.readouterr().out
    assert '"name":"carol"' in listed and token not in listed
    carol_id = api.get("/api/me", headers=headers).json()["id"]
    api.put("/api/preferences", headers=headers, json={"world": "paper", "key": "favourite room",
                                                       "regions": ["red_room"]})
    assert main(["users", "remove", "carol", "--database", database]) == 0
    assert api.get("/api/me", headers=headers).status_code == 401
    assert api.app.state.services.database.preferences.list(carol_id) == []
    assert main(["users", "remove", "carol", "--database", database]) == 2


def test_tokens_are_stored_only_as_hashes(api, database):
    from clarinav.server.tokens import hash_token

    headers = api.user("dave")
    token = headers["Authorization"].removeprefix("Bearer ")
    database_object = api.app.state.services.database
    with database_object._transaction() as cursor:
        rows = cursor.all("SELECT token_hash FROM users")
    assert rows == [(hash_token(token),)] and token not in repr(rows)
