"""Other processes: a writer killed by SIGKILL mid-write, and eight writers at once.

Writers are real processes (tests/memory/writer_process.py) so that locking and durability are those of
separate connections, as in production. The crash test runs with both durability settings, since both
promise to survive a killed writer; the concurrency tests check locking, which does not depend on disk
flushes, so they use durable=False to stay fast on a busy disk. Timing is left to benchmarks.
"""

from __future__ import annotations

import random
import signal
import sqlite3
import subprocess
import sys
import time
from pathlib import Path

import pytest

from clarinav.memory import open_store

WRITER = Path(__file__).with_name("writer_process.py")
PROCESS_TIMEOUT = 120


def start_writer(location: str, user: str, prefix: str, count: int, *flags: str) -> subprocess.Popen[str]:
    return subprocess.Popen([sys.executable, str(WRITER), location, user, prefix, str(count), *flags],
                            stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)


def is_sqlite(location: str) -> bool:
    return not location.startswith(("postgresql://", "postgres://"))


@pytest.mark.parametrize("durability", [(), ("--not-durable",)], ids=["durable", "not-durable"])
def test_sigkill_mid_write_loses_no_acknowledged_preference(location, durability):
    rng = random.Random(20261213)
    acknowledged: set[str] = set()
    for round_number in range(3):
        writer = start_writer(location, "crash", f"r{round_number}", 10**9, "--ack", *durability)
        kill_after = rng.randint(10, 100)
        seen = 0
        assert writer.stdout is not None
        for line in writer.stdout:
            acknowledged.add(f"r{round_number} {int(line)}")
            seen += 1
            if seen == kill_after:
                break
        time.sleep(rng.uniform(0, 0.003))
        writer.send_signal(signal.SIGKILL)
        writer.wait(timeout=PROCESS_TIMEOUT)
        assert writer.returncode == -signal.SIGKILL, writer.stderr.read() if writer.stderr else ""
        assert seen == kill_after

    if is_sqlite(location):
        connection = sqlite3.connect(location)
        assert connection.execute("PRAGMA integrity_check").fetchall() == [("ok",)]
        connection.close()
    with open_store(location) as store:
        present = {preference.key for preference in store.list("crash")}
        assert acknowledged <= present
        assert all(store.get("crash", key, "paper").regions == (f"{key.split()[0]}_region",)
                   for key in sorted(acknowledged)[:50])
        store.set("crash", "after the crash", ["hall"], "paper")
    with open_store(location) as store:
        assert store.get("crash", "after the crash", "paper") is not None


def run_writers_together(location: str, writers: list[tuple[str, str, int]]) -> None:
    """Start every (user, prefix, count) writer, wait until all are ready, then release them at once."""
    processes = [start_writer(location, user, prefix, count, "--wait", "--not-durable")
                 for user, prefix, count in writers]
    for process in processes:
        assert process.stdout is not None and process.stdout.readline().strip() == "ready", \
            process.stderr.read() if process.stderr else ""
    for process in processes:
        assert process.stdin is not None
        process.stdin.write("go\n")
        process.stdin.flush()
    for process in processes:
        _, errors = process.communicate(timeout=PROCESS_TIMEOUT)
        assert process.returncode == 0, errors


@pytest.mark.slow
def test_eight_concurrent_writers_lose_nothing(location):
    run_writers_together(location, [("shared", f"w{n}", 1000) for n in range(8)])
    with open_store(location) as store:
        keys = {preference.key for preference in store.list("shared")}
    assert keys == {f"w{n} {index}" for n in range(8) for index in range(1000)}
    if is_sqlite(location):
        connection = sqlite3.connect(location)
        assert connection.execute("PRAGMA integrity_check").fetchall() == [("ok",)]
        connection.close()


def test_concurrent_writers_of_the_same_key_all_succeed(location):
    run_writers_together(location, [("alice", "same", 100)] * 4 + [("alice", "other", 100)])
    with open_store(location) as store:
        preferences = store.list("alice")
    assert sorted(preference.key for preference in preferences) == sorted(
        f"{prefix} {index}" for prefix in ("same", "other") for index in range(100))
    assert all(preference.regions == (f"{preference.key.split()[0]}_region",) for preference in preferences)
