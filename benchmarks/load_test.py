"""Load test of `clarinav serve`: concurrent clients hold conversations against a real uvicorn server.

The script starts the server itself (`clarinav serve`, loopback only) on a fresh database, creates one
user per client, and lets N clients (default 20) hold conversations until M messages (default 1,000) have
been sent. A conversation is one session on one world in which the client replays --errands (default 4)
scripted dialogs of that world from data/dialogs.jsonl (seeded), one after another, so every errand after
the first is planned from where the robot stopped: the first turn creates the session (POST /api/sessions
with the instruction), every later turn is POST /api/sessions/{id}/messages; a dialog that leaves a
question open is followed by "cancel", and the conversation ends with POST /api/sessions/{id}/end. A
message is one of those POSTs; its latency is measured by the client from request to complete response. Errors are transport failures and any status other than 200/201. Clients send their
next message as soon as the answer arrives unless --think-ms gives a mean pause (exponential, seeded), the
time a person takes to read and type. Bounded: --messages in total, 30 s per request, --deadline overall.

    .venv/bin/python benchmarks/load_test.py                          # SQLite (the embedded default)
    .venv/bin/python benchmarks/load_test.py --postgres postgresql://user:pw@127.0.0.1/db  # also PostgreSQL
    .venv/bin/python benchmarks/load_test.py --workers 2 --think-ms 500 --plot out/artifacts/load_test.png

With --postgres the run uses a fresh schema in that database, dropped afterwards. The table gives the
latency percentiles per store and, for PostgreSQL, the ratio to the SQLite run of this process.
"""

from __future__ import annotations

import argparse
import asyncio
import json
import os
import random
import socket
import subprocess
import sys
import tempfile
import time
import uuid
from dataclasses import dataclass, field
from pathlib import Path
from urllib.parse import parse_qsl, urlencode, urlsplit, urlunsplit

import httpx
from recording import record

ROOT = Path(__file__).resolve().parents[1]
DIALOGS = ROOT / "data" / "dialogs.jsonl"
WORLDS = ROOT / "worlds"
REQUEST_TIMEOUT_S = 30.0
CLIENT_KEEPALIVE_S = 2.0
"""How long a client keeps an idle connection: below uvicorn's 5 s keep-alive timeout. With httpx's default
(also 5 s) a client could send on a connection the server was closing that instant and see a ReadError, a
race between the two timers (the 1 error of 1,000 in some runs), not a failure of the server."""
START_TIMEOUT_S = 300.0


@dataclass
class Results:
    store: str
    latencies_ms: list[float] = field(default_factory=list)
    by_outcome: dict[str, list[float]] = field(default_factory=dict)
    errors: list[str] = field(default_factory=list)
    timings: list[tuple[float, str, dict[str, float]]] = field(default_factory=list)
    """(client latency, answer kind, the server's Server-Timing phases in ms) per message."""
    sessions: int = 0
    plans: int = 0
    wall_s: float = 0.0

    def percentile(self, q: float, outcome: str | None = None) -> float:
        ordered = sorted(self.latencies_ms if outcome is None else self.by_outcome[outcome])
        return ordered[min(len(ordered) - 1, max(0, round(q / 100 * len(ordered)) - 1))] if ordered else float("nan")


def scripted_dialogs() -> dict[str, list[list[str]]]:
    """world -> the turns of every scripted session on it in data/dialogs.jsonl."""
    dialogs: dict[str, list[list[str]]] = {}
    for line in DIALOGS.read_text(encoding="utf-8").splitlines():
        if line.strip():
            record = json.loads(line)
            for session in record["sessions"]:
                if session["turns"]:
                    dialogs.setdefault(session.get("world", record["world"]), []).append(session["turns"])
    return dialogs


def server_phases(header: str) -> dict[str, float]:
    """`Server-Timing: total;dur=12.3, queue;dur=0.1` -> {"total": 12.3, "queue": 0.1}."""
    phases: dict[str, float] = {}
    for item in header.split(","):
        name, _, rest = item.strip().partition(";")
        if rest.startswith("dur="):
            phases[name] = float(rest[4:])
    return phases


def free_port() -> int:
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        return probe.getsockname()[1]


def with_schema(url: str, schema: str) -> str:
    parts = urlsplit(url)
    query = [(k, v) for k, v in parse_qsl(parts.query) if k != "options"] + [("options", f"-csearch_path={schema}")]
    return urlunsplit(parts._replace(query=urlencode(query)))


def make_users(location: str, count: int) -> list[str]:
    from clarinav.server.database import ServerDatabase

    database = ServerDatabase(location)
    try:
        return [database.add_user(f"load{i:03d}")[1] for i in range(count)]
    finally:
        database.close()


def start_server(location: str, port: int, workers: int, log: Path) -> subprocess.Popen:
    """`clarinav serve` in a child process, its stderr (warnings, tracebacks) written to `log`."""
    command = [sys.executable, "-m", "clarinav.cli.main", "serve", "--host", "127.0.0.1", "--port", str(port),
               "--database", location, "--worlds", str(WORLDS), "--workers", str(workers), "--log-level", "warning"]
    log.parent.mkdir(parents=True, exist_ok=True)
    with log.open("w", encoding="utf-8") as stream:
        server = subprocess.Popen(command, stdout=subprocess.DEVNULL, stderr=stream, text=True)
    deadline = time.monotonic() + START_TIMEOUT_S
    while time.monotonic() < deadline:
        if server.poll() is not None:
            raise RuntimeError(f"the server exited: {log.read_text(encoding='utf-8')[-2000:]}")
        try:
            if httpx.get(f"http://127.0.0.1:{port}/health", timeout=2).status_code == 200:
                return server
        except httpx.HTTPError:
            pass
        time.sleep(0.25)
    server.kill()
    raise RuntimeError("the server did not answer /health in time")


async def client(base: str, token: str, dialogs: dict[str, list[list[str]]], errands: int, budget: list[int],
                 think_ms: float, rng: random.Random, results: Results, deadline: float) -> None:
    headers = {"Authorization": f"Bearer {token}"}
    worlds = sorted(dialogs)

    async def send(http: httpx.AsyncClient, path: str, body: dict | None) -> dict | None:
        """One message; None when it failed (counted) or the budget or deadline is spent."""
        if budget[0] <= 0 or time.monotonic() >= deadline:
            return None
        budget[0] -= 1
        if think_ms > 0:
            await asyncio.sleep(rng.expovariate(1000.0 / think_ms))
        began = time.perf_counter()
        try:
            answer = await http.post(path, json=body)
        except httpx.HTTPError as error:
            results.errors.append(f"{type(error).__name__}: {error}")
            return None
        elapsed_ms = (time.perf_counter() - began) * 1000
        results.latencies_ms.append(elapsed_ms)
        if answer.status_code not in (200, 201):
            results.errors.append(f"{answer.status_code}: {answer.text[:200]}")
            return None
        reply = answer.json()
        outcome = reply["events"][-1]["type"] if reply["events"] else "none"
        results.by_outcome.setdefault(outcome, []).append(elapsed_ms)
        results.timings.append((elapsed_ms, outcome, server_phases(answer.headers.get("server-timing", ""))))
        results.plans += reply["plan_id"] is not None
        return reply

    async with httpx.AsyncClient(base_url=base, headers=headers, timeout=REQUEST_TIMEOUT_S,
                                 limits=httpx.Limits(keepalive_expiry=CLIENT_KEEPALIVE_S)) as http:
        while budget[0] > 0 and time.monotonic() < deadline:
            world = worlds[rng.randrange(len(worlds))]
            session_id, waiting = None, False
            for _ in range(errands):
                turns = dialogs[world][rng.randrange(len(dialogs[world]))]
                if waiting:
                    turns = ["cancel", *turns]
                for turn in turns:
                    if session_id is None:
                        reply = await send(http, "/api/sessions", {"world": world, "instruction": turn,
                                                                   "confirm": False})
                        results.sessions += reply is not None
                    else:
                        reply = await send(http, f"/api/sessions/{session_id}/messages", {"text": turn})
                    if reply is None:
                        return
                    session_id = None if reply["session"]["finished"] else reply["session"]["id"]
                    waiting = bool(reply["events"]) and reply["events"][-1]["type"] == "question"
                    if session_id is None:
                        break
            if session_id is not None and await send(http, f"/api/sessions/{session_id}/end", None) is None:
                return


async def drive(base: str, tokens: list[str], messages: int, errands: int, think_ms: float, seed: int,
                results: Results, deadline_s: float) -> None:
    dialogs = scripted_dialogs()
    budget = [messages]
    deadline = time.monotonic() + deadline_s
    began = time.perf_counter()
    await asyncio.gather(*(client(base, token, dialogs, errands, budget, think_ms, random.Random(seed + i), results,
                                  deadline) for i, token in enumerate(tokens)))
    results.wall_s = time.perf_counter() - began


def run_store(store: str, location: str, args: argparse.Namespace) -> Results:
    tokens = make_users(location, args.clients)
    port = free_port()
    log = args.server_log.with_suffix(f".{store.lower()}.{time.strftime('%Y%m%dT%H%M%S')}.log")
    server = start_server(location, port, args.workers, log)
    results = Results(store)
    try:
        asyncio.run(drive(f"http://127.0.0.1:{port}", tokens, args.messages, args.errands, args.think_ms, args.seed,
                          results, args.deadline))
    finally:
        server.terminate()
        try:
            server.wait(timeout=20)
        except subprocess.TimeoutExpired:
            server.kill()
    return results


def table(runs: list[Results], args: argparse.Namespace) -> str:
    baseline = runs[0]
    lines = [(f"clients {args.clients}, {args.errands} scripted dialogs per conversation, workers {args.workers}, "
              f"think time {args.think_ms:g} ms (mean), load "
              f"average {args.load_before:.1f} before and {os.getloadavg()[0]:.1f} after, {os.cpu_count()} cores"),
             ("| store | messages | errors | sessions | plans | p50 ms | p90 ms | p99 ms | max ms | msg/s "
              "| p50, p99 vs SQLite |"),
             "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
    for run in runs:
        ratio = "1.00, 1.00" if run is baseline else \
            f"{run.percentile(50) / baseline.percentile(50):.2f}, {run.percentile(99) / baseline.percentile(99):.2f}"
        lines.append(f"| {run.store} | {len(run.latencies_ms)} | {len(run.errors)} | {run.sessions} | {run.plans} "
                     f"| {run.percentile(50):.1f} | {run.percentile(90):.1f} | {run.percentile(99):.1f} "
                     f"| {max(run.latencies_ms, default=float('nan')):.1f} "
                     f"| {len(run.latencies_ms) / max(run.wall_s, 1e-9):.1f} | {ratio} |")
    lines += ["", "By the last event of the answer (question: the robot asks; plan: translated and planned; info: "
              "cancel, end, where are you):",
              "| store | answer | messages | p50 ms | p90 ms | p99 ms |", "| --- | --- | --- | --- | --- | --- |"]
    for run in runs:
        for outcome in sorted(run.by_outcome):
            lines.append(f"| {run.store} | {outcome} | {len(run.by_outcome[outcome])} "
                         f"| {run.percentile(50, outcome):.1f} | {run.percentile(90, outcome):.1f} "
                         f"| {run.percentile(99, outcome):.1f} |")
    for run in runs:
        lines += ["", *slow_messages(run)]
    return "\n".join(lines)


SLOW_MS = 200.0
SHOWN_SLOWEST = 8


def slow_messages(run: Results) -> list[str]:
    """Where the time of the messages slower than SLOW_MS went, from the server's Server-Timing phases:
    the median of each phase over them, and the slowest few one by one. `client - total` is time outside
    the server's handler (connection, event loop, the client's own scheduling)."""
    slow = sorted((t for t in run.timings if t[0] > SLOW_MS), key=lambda t: -t[0])
    if not slow:
        return [f"{run.store}: no message took more than {SLOW_MS:g} ms."]
    names = list(dict.fromkeys(name for _, _, phases in slow for name in phases))

    def median(values: list[float]) -> float:
        ordered = sorted(values)
        return ordered[len(ordered) // 2]

    lines = [f"{run.store}: {len(slow)} messages over {SLOW_MS:g} ms; median ms of each server phase over them:",
             " ".join(f"{name} {median([phases.get(name, 0.0) for _, _, phases in slow]):.1f}" for name in names)
             + f", client - total {median([c - p.get('total', c) for c, _, p in slow]):.1f}",
             f"The {min(SHOWN_SLOWEST, len(slow))} slowest (client ms, answer: server phases ms):"]
    for client_ms, outcome, phases in slow[:SHOWN_SLOWEST]:
        shown = ", ".join(f"{name} {ms:.0f}" for name, ms in phases.items() if ms >= 1.0)
        lines.append(f"  {client_ms:.0f} {outcome}: {shown}")
    return lines


def plot(runs: list[Results], path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7, 4))
    for run in runs:
        ordered = sorted(run.latencies_ms)
        ax.plot(ordered, [(i + 1) / len(ordered) for i in range(len(ordered))], label=run.store)
    ax.axvline(200, color="grey", linestyle="--", linewidth=1, label="200 ms")
    ax.set_xscale("log")
    ax.set_xlabel("message latency (ms, log scale)")
    ax.set_ylabel("fraction of messages")
    ax.set_title("clarinav serve under load: latency CDF")
    ax.legend()
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=120)
    plt.close(fig)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--clients", type=int, default=20)
    parser.add_argument("--errands", type=int, default=4, help="scripted dialogs per conversation (default 4)")
    parser.add_argument("--messages", type=int, default=1000)
    parser.add_argument("--workers", type=int, default=1, help="server processes (default 1)")
    parser.add_argument("--think-ms", type=float, default=0.0, help="mean pause before each message (default 0)")
    parser.add_argument("--postgres", metavar="URL", help="also run on PostgreSQL (fresh schema in this database)")
    parser.add_argument("--deadline", type=float, default=600.0, help="seconds per store before stopping (600)")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--plot", type=Path, help="write a latency CDF (PNG)")
    parser.add_argument("--server-log", type=Path, default=ROOT / "out" / "artifacts" / "load_test_server.log",
                        help="where the server's stderr goes (one file per store and run, time-stamped)")
    args = parser.parse_args()
    if not (0 < args.clients <= 200 and 0 < args.messages <= 100_000 and 0 < args.errands <= 50):
        parser.error("--clients must be 1-200, --messages 1-100000 and --errands 1-50")
    args.load_before = os.getloadavg()[0]
    runs = []
    with tempfile.TemporaryDirectory(prefix="clarinav-load-") as directory:
        runs.append(run_store("SQLite", str(Path(directory) / "server.sqlite3"), args))
    if args.postgres:
        import psycopg

        schema = f"clarinav_load_{uuid.uuid4().hex[:10]}"
        with psycopg.connect(args.postgres, autocommit=True) as connection:
            connection.execute(f'CREATE SCHEMA "{schema}"')
        try:
            runs.append(run_store("PostgreSQL", with_schema(args.postgres, schema), args))
        finally:
            with psycopg.connect(args.postgres, autocommit=True) as connection:
                connection.execute(f'DROP SCHEMA "{schema}" CASCADE')
    print(table(runs, args))
    for run in runs:
        store = run.store.lower()
        setup = f"{args.clients} clients, {args.workers} workers, {args.think_ms:g} ms mean think time"
        for percentile in (50, 99):
            record(f"load_test.{store}.p{percentile}_ms", run.percentile(percentile), "ms",
                   f"HTTP API message latency, {setup}, {run.store}", statistic=f"p{percentile}",
                   runs=len(run.latencies_ms))
        record(f"load_test.{store}.errors", len(run.errors), "", f"failed messages, {setup}, {run.store}",
               statistic="count", runs=len(run.latencies_ms))
    for run in runs:
        for error in sorted(set(run.errors))[:5]:
            print(f"{run.store} error: {error}")
    if args.plot:
        plot(runs, args.plot)
        print(f"wrote {args.plot}")
    return 1 if any(run.errors for run in runs) else 0


if __name__ == "__main__":
    sys.exit(main())
