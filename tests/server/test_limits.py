"""Request limits and error bodies: 413 for large bodies, 422 naming the field, generic 500s, 409 conflicts;
on a real server on loopback: header and body timeouts (408), failed-login throttling (429), security headers."""

from __future__ import annotations

import logging

import pytest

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


# ---- abuse limits on a real server on loopback ---------------------------------------------------------------
@pytest.fixture
def loopback(make_app, monkeypatch):
    """(base URL, app) of a uvicorn server on 127.0.0.1 with `clarinav serve`'s protocol and short timeouts."""
    import socket
    import threading
    import time

    import uvicorn

    from clarinav.server.protocol import HEADER_TIMEOUT_ENV, HeaderTimeoutProtocol

    monkeypatch.setenv(HEADER_TIMEOUT_ENV, "1")
    app = make_app(body_timeout_s=1.0, failed_logins=5, failed_login_window_s=60.0)
    listener = socket.socket()
    listener.bind(("127.0.0.1", 0))
    server = uvicorn.Server(uvicorn.Config(app, http=HeaderTimeoutProtocol, log_level="warning"))
    thread = threading.Thread(target=server.run, kwargs={"sockets": [listener]}, daemon=True)
    thread.start()
    deadline = time.monotonic() + 60
    while not server.started and time.monotonic() < deadline:
        time.sleep(0.05)
    assert server.started
    yield f"http://127.0.0.1:{listener.getsockname()[1]}", app
    server.should_exit = True
    thread.join(15)


def raw_exchange(base: str, data: bytes, wait_s: float) -> tuple[bytes, float]:
    """Send `data` on a fresh connection, then read until the server closes it (or `wait_s` passes)."""
    import socket
    import time
    from urllib.parse import urlsplit

    address = urlsplit(base)
    started = time.monotonic()
    with socket.create_connection((address.hostname, address.port), timeout=wait_s) as connection:
        connection.sendall(data)
        received = b""
        try:
            while chunk := connection.recv(65536):
                received += chunk
        except TimeoutError:
            pass
    return received, time.monotonic() - started


def test_a_request_whose_headers_stop_half_way_is_cut_off(loopback):
    base, _ = loopback
    answer, elapsed = raw_exchange(base, b"GET /health HTTP/1.1\r\nHost: x\r\nX-Slow: ", wait_s=10)
    assert answer.startswith(b"HTTP/1.1 408") and elapsed < 5
    silent, elapsed = raw_exchange(base, b"", wait_s=10)
    assert silent.startswith(b"HTTP/1.1 408") and elapsed < 5
    whole, _ = raw_exchange(base, b"GET /health HTTP/1.1\r\nHost: x\r\nConnection: close\r\n\r\n", wait_s=10)
    assert whole.startswith(b"HTTP/1.1 200")


def test_a_body_that_stops_half_way_is_408(loopback):
    base, app = loopback
    _, token = app.state.services.database.add_user("slow")
    head = (f"POST /api/worlds HTTP/1.1\r\nHost: x\r\nAuthorization: Bearer {token}\r\n"
            "Content-Type: application/yaml\r\nContent-Length: 1000\r\n\r\nname: half").encode()
    answer, elapsed = raw_exchange(base, head, wait_s=10)
    assert answer.startswith(b"HTTP/1.1 408") and b"did not arrive within" in answer and elapsed < 5


def test_repeated_wrong_tokens_are_throttled_with_429(loopback):
    import httpx

    base, app = loopback
    _, token = app.state.services.database.add_user("alice")
    with httpx.Client(base_url=base) as client:
        statuses = [client.get("/api/me", headers={"Authorization": f"Bearer wrong-{i}"}).status_code
                    for i in range(8)]
        assert statuses[:5] == [401] * 5 and set(statuses[5:]) == {429}
        throttled = client.get("/api/me", headers={"Authorization": f"Bearer {token}"})
        assert throttled.status_code == 429 and int(throttled.headers["retry-after"]) >= 1
        assert client.get("/health").status_code == 200


def test_the_api_sends_security_headers(loopback):
    import httpx

    base, _ = loopback
    with httpx.Client(base_url=base) as client:
        for path in ("/api/me", "/health", "/api/worlds/x", "/openapi.json"):
            headers = client.get(path).headers
            assert headers["x-content-type-options"] == "nosniff", path
            assert headers["content-security-policy"].startswith("default-src 'none'"), path
        page = client.get("/").headers
        assert page["x-content-type-options"] == "nosniff" and "script-src" not in page["content-security-policy"]
        assert page["content-security-policy"].startswith("default-src 'self'")


def test_an_alias_bomb_over_http_is_refused_in_a_second_without_memory_growth(loopback):
    import resource

    import httpx

    base, app = loopback
    _, token = app.state.services.database.add_user("mallory")
    bomb = "a0: &a0 [lol]\n" + "".join(f"a{n}: &a{n} [" + ", ".join([f"*a{n - 1}"] * 10) + "]\n" for n in range(1, 8))
    before = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    with httpx.Client(base_url=base, timeout=30) as client:
        answer = client.post("/api/worlds", content=bomb,
                             headers={"Authorization": f"Bearer {token}", "Content-Type": "application/yaml"})
    assert answer.status_code == 422 and "more values than the limit" in answer.json()["message"]
    assert answer.elapsed.total_seconds() < 5
    assert resource.getrusage(resource.RUSAGE_SELF).ru_maxrss - before < 50_000   # KiB: under 50 MB


def test_the_throttle_forgets_failures_after_its_window():
    from clarinav.server.throttle import FailedLoginThrottle

    now = [0.0]
    throttle = FailedLoginThrottle(limit=3, window_s=10.0, clock=lambda: now[0])
    for _ in range(3):
        assert throttle.retry_after("10.0.0.1") is None
        throttle.failed("10.0.0.1")
    assert throttle.retry_after("10.0.0.1") == 10 and throttle.retry_after("10.0.0.2") is None
    now[0] = 9.5
    assert throttle.retry_after("10.0.0.1") == 1
    now[0] = 10.5
    assert throttle.retry_after("10.0.0.1") is None


def test_each_hostile_upload_of_issue_15_is_a_4xx_over_http(loopback):
    import httpx

    base, app = loopback
    database = app.state.services.database
    user, token = database.add_user("mallory")
    headers = {"Authorization": f"Bearer {token}", "Content-Type": "application/yaml"}
    box = "{box: [[0, 0], [1, 1]]}"
    hostile = ["name: x\nregions: !!python/name:os.system\n", "name: !foo x\n", "b: &b {id: a}\n<<: *b\n",
               "? [a, b]\n: c\n", "name: " + "9" * 5000 + "\n", "regions: " + "[" * 5000 + "]" * 5000 + "\n",
               f"name: x\ndescription: {'d' * 900_000}\nregions: [{{id: a, shape: {box}}}]\n"]
    symbols = ("name: symbols\nregions:\n"
               f"  - {{id: a, name: 'cost $\\frac{{1}}{{$ room', shape: {box}}}\n"
               f"  - {{id: b, name: '100% <b> {{x}} \\ back', shape: {{box: [[1, 0], [2, 1]]}}}}\n")
    with httpx.Client(base_url=base, headers=headers, timeout=30) as client:
        for text in hostile:
            answer = client.post("/api/worlds", content=text)
            assert answer.status_code == 422 and answer.json()["message"].startswith("upload.yaml, line "), text[:40]
        assert client.post("/api/worlds", content=symbols).status_code == 201
        from clarinav.planning import plan

        result = plan(app.state.services.worlds.get("symbols"), "F b", smooth=False)
        database.create_session(user.id, "symbols", {}, [], True, plan=("sym", result.to_json()))
        for image_format in ("png", "svg"):
            assert client.get(f"/api/plans/sym/image.{image_format}").status_code == 200
        assert client.get("/api/worlds").status_code == 200
