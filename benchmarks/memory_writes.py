"""Write throughput of the preference store: one process (median latency) and 8 processes x 1000 writes.

    python benchmarks/memory_writes.py [POSTGRES_URL] [--repeats 3]

PostgreSQL rows need a scratch database URL; each run uses a fresh schema there and drops it afterwards.
Prints medians over the repeats and each row's ratio against durable SQLite measured in the same run.
"""

from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time
import uuid
from pathlib import Path

from recording import record

from clarinav.memory import open_store

WRITER = Path(__file__).resolve().parents[1] / "tests" / "memory" / "writer_process.py"
REPEATS = 3
SINGLE_WRITES = 300


SCHEMAS: list[str] = []


def fresh_location(backend: str, base_url: str | None, scratch: Path) -> str:
    if backend == "sqlite":
        return str(scratch / f"{uuid.uuid4().hex}.sqlite3")
    import psycopg

    schema = f"bench_{uuid.uuid4().hex[:10]}"
    with psycopg.connect(base_url, autocommit=True) as connection:
        connection.execute(f'CREATE SCHEMA "{schema}"')
    SCHEMAS.append(schema)
    return f"{base_url}?options=-csearch_path%3D{schema}"


def drop_schemas(base_url: str) -> None:
    import psycopg

    with psycopg.connect(base_url, autocommit=True) as connection:
        for schema in SCHEMAS:
            connection.execute(f'DROP SCHEMA "{schema}" CASCADE')


def single_latency_ms(location: str, durable: bool) -> float:
    with open_store(location, durable=durable) as store:
        times = []
        for index in range(SINGLE_WRITES):
            started = time.perf_counter()
            store.set("bench", f"key {index}", ["hall"], "paper", "benchmark")
            times.append(time.perf_counter() - started)
    return statistics.median(times) * 1e3


def eight_writers_seconds(location: str, durable: bool) -> float:
    flags = ["--wait"] + ([] if durable else ["--not-durable"])
    processes = [subprocess.Popen([sys.executable, str(WRITER), location, "shared", f"w{n}", "1000", *flags],
                                  stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True) for n in range(8)]
    for process in processes:
        assert process.stdout.readline().strip() == "ready"
    started = time.perf_counter()
    for process in processes:
        process.stdin.write("go\n")
        process.stdin.flush()
    for process in processes:
        process.communicate(timeout=600)
        assert process.returncode == 0
    elapsed = time.perf_counter() - started
    with open_store(location) as store:
        assert len(store.list("shared")) == 8000
    return elapsed


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("postgres_url", nargs="?", metavar="POSTGRES_URL",
                        help="scratch PostgreSQL database for the PostgreSQL rows (default: SQLite only)")
    parser.add_argument("--repeats", type=int, default=REPEATS, help=f"runs per row (default: {REPEATS})")
    args = parser.parse_args()
    repeats, base_url = args.repeats, args.postgres_url
    backends = ["sqlite"] + (["postgresql"] if base_url else [])
    rows = []
    try:
        with tempfile.TemporaryDirectory() as scratch:
            for backend in backends:
                for durable in (True, False):
                    single = [single_latency_ms(fresh_location(backend, base_url, Path(scratch)), durable)
                              for _ in range(repeats)]
                    eight = [eight_writers_seconds(fresh_location(backend, base_url, Path(scratch)), durable)
                             for _ in range(repeats)]
                    rows.append((backend, durable, statistics.median(single), statistics.median(eight)))
    finally:
        if base_url:
            drop_schemas(base_url)
    base_single, base_eight = rows[0][2], rows[0][3]
    print(f"load average at end: {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores; medians of {repeats} runs")
    print(f"{'backend':<11} {'durable':<8} {'1 writer ms/set':>16} {'ratio':>6} {'8x1000 s':>9} {'ratio':>6} "
          f"{'sets/s':>7}")
    for backend, durable, single, eight in rows:
        print(f"{backend:<11} {durable!s:<8} {single:>16.2f} {single / base_single:>6.2f} {eight:>9.2f} "
              f"{eight / base_eight:>6.2f} {8000 / eight:>7.0f}")
        mode = "durable" if durable else "non_durable"
        record(f"memory.{backend}.{mode}.write_ms", single, "ms", f"one {mode.replace('_', '-')} {backend} write "
               "(set) by one process", runs=repeats)
        record(f"memory.{backend}.{mode}.eight_writers_s", eight, "s", f"8 processes x 1,000 {mode.replace('_', '-')} "
               f"{backend} writes, wall time", runs=repeats)


if __name__ == "__main__":
    main()
