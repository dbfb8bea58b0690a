"""`clarinav data fetch` against a local HTTP server standing in for raw.githubusercontent.com."""

from __future__ import annotations

import functools
import socket
import threading
from collections.abc import Iterator
from http.server import SimpleHTTPRequestHandler, ThreadingHTTPServer
from pathlib import Path

import pytest

from clarinav.cli.main import main
from clarinav.datasets import load_cleanup, load_drone
from clarinav.datasets.fetch import SOURCES

FIXTURE = {
    "eng.txt": "go to the red room\nvisit the blue room then the green room\n",
    "ltl.txt": "F R\nF & B F C\n",
    "original_lang.tsv": "go to landmark 1 .\n",
    "original_ltl.tsv": "F ( landmark_1 )\n",
}


class QuietHandler(SimpleHTTPRequestHandler):
    def log_message(self, format: str, *args: object) -> None:
        pass


@pytest.fixture
def mirror(tmp_path: Path) -> Iterator[tuple[str, Path]]:
    served = tmp_path / "served"
    served.mkdir()
    handler = functools.partial(QuietHandler, directory=str(served))
    server = ThreadingHTTPServer(("127.0.0.1", 0), handler)
    thread = threading.Thread(target=server.serve_forever, daemon=True)
    thread.start()
    try:
        yield f"http://127.0.0.1:{server.server_address[1]}", served
    finally:
        server.shutdown()
        server.server_close()


def publish(served: Path, mirror_index: int = 0, skip: str | None = None) -> None:
    for remote in SOURCES:
        if remote.target == skip:
            continue
        path = served / remote.mirrors[min(mirror_index, len(remote.mirrors) - 1)]
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(FIXTURE[remote.target.split("/")[1]], encoding="utf-8")


def test_fetch_writes_the_shared_layout(mirror, tmp_path, capsys):
    url, served = mirror
    publish(served)
    dest = tmp_path / "datasets"
    assert main(["data", "fetch", "--dest", str(dest), "--mirror", url]) == 0
    assert load_cleanup(dest)[1] == ("visit the blue room then the green room", "F & B F C")
    assert len(load_drone(dest)) == 2 and load_drone(dest, original=True)[0].formula == "F ( landmark_1 )"
    err = capsys.readouterr().err
    assert "fetching cleanup_gopalan2018/eng.txt" in err and "2 pairs" in err
    assert not list(dest.rglob(".*"))


def test_fetch_falls_back_to_the_second_mirror(mirror, tmp_path):
    url, served = mirror
    publish(served, mirror_index=1)
    assert main(["data", "fetch", "--dest", str(tmp_path / "d"), "--mirror", url]) == 0
    assert len(load_cleanup(tmp_path / "d")) == 2


def test_missing_file_everywhere_is_exit_3(mirror, tmp_path, capsys):
    url, served = mirror
    publish(served, skip="drone_oh2019/ltl.txt")
    assert main(["data", "fetch", "--dest", str(tmp_path / "d"), "--mirror", url]) == 3
    err = capsys.readouterr().err.strip().splitlines()
    assert err[-1].startswith("clarinav: error: cannot download drone_oh2019/ltl.txt") and "HTTP 404" in err[-1]


def test_misaligned_download_is_exit_3(mirror, tmp_path, capsys):
    url, served = mirror
    publish(served)
    (served / SOURCES[1].mirrors[0]).write_text("F R\n", encoding="utf-8")
    assert main(["data", "fetch", "--dest", str(tmp_path / "d"), "--mirror", url]) == 3
    assert "line-aligned" in capsys.readouterr().err


def test_offline_is_one_line_and_exit_3(tmp_path, capsys):
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        port = probe.getsockname()[1]
    assert main(["data", "fetch", "--dest", str(tmp_path / "d"), "--mirror", f"http://127.0.0.1:{port}"]) == 3
    last = capsys.readouterr().err.strip().splitlines()[-1]
    assert last.startswith("clarinav: error: cannot download cleanup_gopalan2018/eng.txt (offline?)")
    assert not (tmp_path / "d" / "cleanup_gopalan2018" / "eng.txt").exists()
