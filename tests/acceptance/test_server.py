"""`clarinav serve` as a user starts it: a real process on a random loopback port."""

from __future__ import annotations

import os
import socket
import subprocess
import time

import pytest

from .conftest import CLARINAV, WORLDS, cli


def serve_exists() -> bool:
    return cli("serve", "--help").code == 0


def free_port() -> int:
    with socket.socket() as sock:
        sock.bind(("127.0.0.1", 0))
        return sock.getsockname()[1]


@pytest.fixture
def server(tmp_path):
    if not serve_exists():
        pytest.skip("`clarinav serve` is not a command yet (issue 6)")
    httpx = pytest.importorskip("httpx")
    port = free_port()
    env = {**os.environ, "CLARINAV_DATABASE_URL": str(tmp_path / "server.sqlite3"), "CLARINAV_WORLDS": str(WORLDS)}
    process = subprocess.Popen([str(CLARINAV), "serve", "--host", "127.0.0.1", "--port", str(port)], env=env,
                               stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    base = f"http://127.0.0.1:{port}"
    try:
        deadline = time.monotonic() + 60
        while time.monotonic() < deadline:
            try:
                if httpx.get(f"{base}/health", timeout=1).status_code == 200:
                    break
            except httpx.HTTPError:
                time.sleep(0.3)
            assert process.poll() is None, process.stderr.read()
        else:
            pytest.fail("server did not answer /health within 60 s")
        yield base, env
    finally:
        process.terminate()
        process.wait(timeout=10)


def test_health_needs_no_token_and_api_needs_one(server):
    import httpx

    base, _ = server
    assert httpx.get(f"{base}/health").status_code == 200
    for path in ("/api/worlds", "/api/preferences"):
        response = httpx.get(f"{base}{path}")
        assert response.status_code == 401, (path, response.status_code)
        assert "Traceback" not in response.text
    bad = httpx.get(f"{base}/api/worlds", headers={"Authorization": "Bearer not-a-token"})
    assert bad.status_code == 401


def test_openapi_description_is_served(server):
    import httpx

    base, _ = server
    response = httpx.get(f"{base}/openapi.json")
    assert response.status_code == 200
    assert response.json()["paths"]
