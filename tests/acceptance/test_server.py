"""`clarinav serve` as a user starts it: a real process on a random loopback port."""

from __future__ import annotations

import os
import socket
import subprocess
import time

import pytest

from .conftest import CLARINAV, WORLDS, cli


def free_port() -> int:
    with socket.socket() as sock:
        sock.bind(("127.0.0.1", 0))
        return sock.getsockname()[1]


# The server answers /health once its lifespan has loaded the translator and warmed its caches (seconds when the
# models are cached). Training them is not part of that: `trained_models` does it first, in this process.
HEALTH_WAIT_S = 120


@pytest.fixture(scope="module")
def trained_models():
    """Train (or load from the user cache) the models the server loads at start-up, before any server starts:
    they are cached by a hash of their data and code, so after a change of either the first server would spend
    its /health wait training them, for minutes when the machine is busy."""
    from clarinav.language.translate import default_translator

    default_translator().load()


def _log_tail(path, lines: int = 20) -> str:
    text = path.read_text(encoding="utf-8", errors="replace") if path.exists() else ""
    return "\n".join(text.splitlines()[-lines:]) or "(empty)"


@pytest.fixture
def server(tmp_path, trained_models):
    import httpx

    port = free_port()
    env = {**os.environ, "CLARINAV_DATABASE_URL": str(tmp_path / "server.sqlite3"), "CLARINAV_WORLDS": str(WORLDS)}
    log = tmp_path / "serve.log"
    with log.open("w", encoding="utf-8") as output:   # a file, not a pipe nobody reads: a full pipe blocks the server
        process = subprocess.Popen([str(CLARINAV), "serve", "--host", "127.0.0.1", "--port", str(port)], env=env,
                                   stdout=output, stderr=subprocess.STDOUT, text=True)
    base = f"http://127.0.0.1:{port}"
    try:
        started = time.monotonic()
        while True:
            try:
                if httpx.get(f"{base}/health", timeout=1).status_code == 200:
                    break
            except httpx.HTTPError:
                time.sleep(0.3)
            if process.poll() is not None:
                pytest.fail(f"clarinav serve exited with {process.returncode} before answering /health; "
                            f"its log ends:\n{_log_tail(log)}")
            if time.monotonic() - started > HEALTH_WAIT_S:
                pytest.fail(f"clarinav serve did not answer /health within {HEALTH_WAIT_S} s with its models "
                            f"cached (load average {os.getloadavg()[0]:.1f}); its log ends:\n{_log_tail(log)}")
        yield base, env, tmp_path / "server.sqlite3"
    finally:
        process.terminate()
        process.wait(timeout=10)


def test_health_needs_no_token_and_api_needs_one(server):
    import httpx

    base, _, _ = server
    assert httpx.get(f"{base}/health").status_code == 200
    for path in ("/api/worlds", "/api/preferences"):
        response = httpx.get(f"{base}{path}")
        assert response.status_code == 401, (path, response.status_code)
        assert "Traceback" not in response.text
    bad = httpx.get(f"{base}/api/worlds", headers={"Authorization": "Bearer not-a-token"})
    assert bad.status_code == 401


def test_openapi_description_is_served(server):
    import httpx

    base, _, _ = server
    response = httpx.get(f"{base}/openapi.json")
    assert response.status_code == 200
    assert response.json()["paths"]


def add_user(database, name: str) -> dict[str, str]:
    run = cli("users", "add", "--database", str(database), name)
    assert run.code == 0, run.err
    token = run.out.strip().split()[-1]
    return {"Authorization": f"Bearer {token}"}


def test_dialog_over_http_on_an_acceptance_world(server):
    import httpx

    base, _, database = server
    alice = add_user(database, "alice")
    names = [w["name"] if isinstance(w, dict) else w for w in httpx.get(f"{base}/api/worlds", headers=alice).json()
             ["worlds"]]
    assert "university" in names
    created = httpx.post(f"{base}/api/sessions", headers=alice, timeout=120,
                         json={"world": "university", "instruction": "go to the lab", "confirm": False})
    assert created.status_code == 201, created.text
    first = created.json()
    [question] = [e for e in first["events"] if e["type"] == "question"]
    assert set(question["options"]) == {"chemistry_lab", "physics_lab"}
    answer = httpx.post(f"{base}/api/sessions/{first['session']['id']}/messages", headers=alice, timeout=120,
                        json={"text": "the physics lab"})
    assert answer.status_code == 200, answer.text
    events = answer.json()["events"]
    [spec] = [e for e in events if e["type"] == "spec"]
    assert spec["ltl"] == "F physics_lab"
    [plan] = [e for e in events if e["type"] == "plan"]
    assert plan["regions"][-1] == "physics_lab"
    bob = add_user(database, "bob")
    other = httpx.get(f"{base}/api/sessions/{first['session']['id']}", headers=bob)
    assert other.status_code in (403, 404)
    plan_id = answer.json()["plan_id"]
    assert httpx.get(f"{base}/api/plans/{plan_id}", headers=alice).status_code == 200
    assert httpx.get(f"{base}/api/plans/{plan_id}", headers=bob).status_code in (403, 404)
    image = httpx.get(f"{base}/api/plans/{plan_id}/image.png", headers=alice, timeout=60)
    assert image.status_code == 200 and image.content.startswith(b"\x89PNG")


def test_preferences_are_per_user_and_checked_against_the_world(server):
    import httpx

    base, _, database = server
    carol, dave = add_user(database, "carol"), add_user(database, "dave")
    stored = httpx.put(f"{base}/api/preferences", headers=carol,
                       json={"world": "apartment", "key": "favourite room", "regions": ["study"]})
    assert stored.status_code == 200, stored.text
    assert [p["regions"] for p in httpx.get(f"{base}/api/preferences", headers=carol).json()["preferences"]] \
        == [["study"]]
    assert httpx.get(f"{base}/api/preferences", headers=dave).json()["preferences"] == []
    bad = httpx.put(f"{base}/api/preferences", headers=carol,
                    json={"world": "apartment", "key": "favourite room", "regions": ["sauna"]})
    assert bad.status_code == 422 and "sauna" in bad.text and "Traceback" not in bad.text


def test_broken_world_upload_is_422_with_line_and_field(server):
    import httpx

    base, _, database = server
    erin = add_user(database, "erin")
    text = (WORLDS / "broken" / "overlap.yaml").read_text()
    response = httpx.post(f"{base}/api/worlds", headers={**erin, "Content-Type": "application/yaml"},
                          content=text)
    assert response.status_code == 422
    assert "line 6" in response.text and "overlap" in response.text
    huge = httpx.post(f"{base}/api/worlds", headers={**erin, "Content-Type": "application/yaml"},
                      content="x" * 20_000_000)
    assert huge.status_code == 413
