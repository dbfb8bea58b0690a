"""The wheel carries what `pip install` alone needs: the example worlds, the data of the default models, and a
CLI that finds them with no checkout around (the full clean-venv run is .ci/wheel-check)."""

from __future__ import annotations

import json
import os
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
pytestmark = pytest.mark.slow


@pytest.fixture(scope="module")
def wheel(tmp_path_factory: pytest.TempPathFactory) -> Path:
    out = tmp_path_factory.mktemp("wheel")
    build = subprocess.run([sys.executable, "-m", "pip", "wheel", "-q", "--no-deps", "-w", str(out), str(ROOT)],
                           capture_output=True, text=True, timeout=600)
    wheels = list(out.glob("clarinav-*.whl"))
    if build.returncode != 0 or not wheels:
        pytest.skip(f"no wheel build possible here: {build.stderr.strip().splitlines()[-1:]}")
    return wheels[0]


@pytest.fixture(scope="module")
def installed(wheel: Path, tmp_path_factory: pytest.TempPathFactory) -> Path:
    """The wheel's files, unpacked as pip installs a pure-Python wheel (without its dependencies)."""
    target = tmp_path_factory.mktemp("site")
    with zipfile.ZipFile(wheel) as archive:
        archive.extractall(target)
    return target


def _clarinav(installed: Path, cwd: Path, *args: str) -> subprocess.CompletedProcess[str]:
    env = {**os.environ, "PYTHONPATH": str(installed)}
    env.pop("CLARINAV_WORLDS", None)
    return subprocess.run([sys.executable, "-c", "import sys; from clarinav.cli.main import main; "
                           "sys.exit(main())", *args], capture_output=True, text=True, cwd=cwd, env=env,
                          timeout=600)


def test_the_wheel_bundles_every_example_world_and_the_training_data(wheel: Path) -> None:
    names = set(zipfile.ZipFile(wheel).namelist())
    for world in sorted((ROOT / "worlds").glob("*.yaml")):
        assert f"clarinav/_bundled/worlds/{world.name}" in names
    for data in ("instructions.jsonl", "dialogs.jsonl"):
        assert f"clarinav/_bundled/data/{data}" in names
    assert any(name.endswith("entry_points.txt") for name in names)


def test_the_installed_cli_lists_and_finds_the_packaged_worlds(installed: Path, tmp_path: Path) -> None:
    listing = _clarinav(installed, tmp_path, "world", "list", "--json")
    assert listing.returncode == 0, listing.stderr
    worlds = {row["name"]: row["path"] for row in json.loads(listing.stdout)["worlds"]}
    assert {path.stem for path in (ROOT / "worlds").glob("*.yaml")} <= set(worlds)
    assert all(Path(path).is_relative_to(installed) for path in worlds.values())
    shown = _clarinav(installed, tmp_path, "world", "show", "office", "--json")
    assert shown.returncode == 0, shown.stderr
    assert json.loads(shown.stdout)["name"] == "office"


def test_the_installed_cli_analyzes_and_plans_on_a_packaged_world(installed: Path, tmp_path: Path) -> None:
    analysis = _clarinav(installed, tmp_path, "analyze", "--world", "office", "--json", "go to the meeting room")
    assert analysis.returncode == 0, analysis.stderr
    assert json.loads(analysis.stdout)["ambiguous"] is True
    plan = _clarinav(installed, tmp_path, "plan", "--world", "paper", "--ltl", "F green_room & G !blue_room",
                     "--json")
    assert plan.returncode == 0, plan.stderr
    assert json.loads(plan.stdout)["regions"][-1] == "green_room"


def test_an_unknown_world_name_is_one_line_naming_the_examples(installed: Path, tmp_path: Path) -> None:
    result = _clarinav(installed, tmp_path, "world", "show", "atlantis")
    assert result.returncode == 2
    assert result.stderr.count("\n") == 1 and "office" in result.stderr and "world list" in result.stderr


def test_the_installed_cli_translates_and_runs_the_demo(installed: Path, tmp_path: Path) -> None:
    translation = _clarinav(installed, tmp_path, "translate", "--world", "office", "--json",
                            "go to the kitchen, then the library, and never enter the lab")
    assert translation.returncode == 0, translation.stderr
    assert json.loads(translation.stdout)["ltl"]
    demo = _clarinav(installed, tmp_path, "demo", "--out", str(tmp_path / "demo"))
    assert demo.returncode == 0, demo.stderr
    assert any((tmp_path / "demo").iterdir())


def test_the_installed_server_answers_health_and_serves_its_page(installed: Path, tmp_path: Path) -> None:
    import socket
    import time
    import urllib.request

    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        port = probe.getsockname()[1]
    env = {**os.environ, "PYTHONPATH": str(installed)}
    env.pop("CLARINAV_WORLDS", None)
    log = tmp_path / "serve.log"
    with log.open("w") as output:
        server = subprocess.Popen([sys.executable, "-c", "import sys; from clarinav.cli.main import main; "
                                   "sys.exit(main())", "serve", "--port", str(port), "--database",
                                   str(tmp_path / "server.sqlite3")], cwd=tmp_path, env=env, stdout=output,
                                  stderr=subprocess.STDOUT)
    try:
        started = time.monotonic()
        while True:
            try:
                with urllib.request.urlopen(f"http://127.0.0.1:{port}/health", timeout=2) as answer:
                    assert json.load(answer)
                break
            except OSError:
                assert server.poll() is None, f"serve exited: {log.read_text()[-2000:]}"
                assert time.monotonic() - started < 300, f"no /health within 300 s: {log.read_text()[-2000:]}"
                time.sleep(0.5)
        with urllib.request.urlopen(f"http://127.0.0.1:{port}/", timeout=10) as page:
            assert b"<html" in page.read().lower()
    finally:
        server.terminate()
        server.wait(timeout=10)
