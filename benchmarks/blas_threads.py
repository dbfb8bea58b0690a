"""Concurrent MiniLM embeddings as a server makes them: one BLAS thread per process against one per core.

A server embeds one sentence at a time from several dialog threads in several worker processes. This starts
--processes child processes, each with --threads threads that embed an instruction of data/dialogs.jsonl
after a pause (exponential, mean --think-ms, seeded), for --seconds, once with every process fixed at one
BLAS thread and once at one per core (`clarinav.language.embedders.minilm.fix_blas_threads`), and prints
the latency of one embedding per setting, with the p50 and p99 ratios against one thread.

    .venv/bin/python benchmarks/blas_threads.py                    # 2 processes x 4 threads, 15 s per setting
    .venv/bin/python benchmarks/blas_threads.py --processes 1 --threads 1

The server fixes one thread (docs/server.md, "Where the tail came from"); this is the measurement behind it.
"""

from __future__ import annotations

import argparse
import json
import os
import random
import subprocess
import sys
import threading
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
DIALOGS = ROOT / "data" / "dialogs.jsonl"


def instructions() -> list[str]:
    """The first turn of every scripted session: what a server embeds."""
    found = []
    for line in DIALOGS.read_text(encoding="utf-8").splitlines():
        if line.strip():
            found += [session["turns"][0] for session in json.loads(line)["sessions"] if session["turns"]]
    return found


def child(blas: int, threads: int, seconds: float, think_ms: float, seed: int) -> None:
    """Embed from `threads` threads for `seconds`; print the latencies (ms) as one JSON list."""
    from clarinav.language.embedders.minilm import MiniLMEmbedder, fix_blas_threads

    fix_blas_threads(blas)
    embedder = MiniLMEmbedder()
    texts = instructions()
    embedder.embed(texts[:1])
    latencies: list[float] = []
    end = time.monotonic() + seconds

    def work(rng: random.Random) -> None:
        while time.monotonic() < end:
            time.sleep(rng.expovariate(1000.0 / think_ms))
            began = time.perf_counter()
            embedder.embed([texts[rng.randrange(len(texts))]])
            latencies.append((time.perf_counter() - began) * 1000.0)

    workers = [threading.Thread(target=work, args=(random.Random(seed * 100 + i),)) for i in range(threads)]
    for worker in workers:
        worker.start()
    for worker in workers:
        worker.join()
    print(json.dumps(latencies))


def percentile(ordered: list[float], q: float) -> float:
    return ordered[min(len(ordered) - 1, max(0, round(q / 100 * len(ordered)) - 1))] if ordered else float("nan")


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--processes", type=int, default=2)
    parser.add_argument("--threads", type=int, default=4, help="embedding threads per process (default 4)")
    parser.add_argument("--seconds", type=float, default=15.0, help="per setting (default 15)")
    parser.add_argument("--think-ms", type=float, default=100.0, help="mean pause before each embedding (100)")
    parser.add_argument("--child", type=int, metavar="BLAS", help=argparse.SUPPRESS)
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()
    if not (0 < args.processes <= 16 and 0 < args.threads <= 16 and 0 < args.seconds <= 600 and args.think_ms > 0):
        parser.error("--processes and --threads must be 1-16, --seconds 1-600, --think-ms positive")
    if args.child is not None:
        child(args.child, args.threads, args.seconds, args.think_ms, args.seed)
        return 0
    cores = os.cpu_count() or 1
    print(f"{args.processes} processes x {args.threads} threads, mean pause {args.think_ms:g} ms, {args.seconds:g} s "
          f"per setting, {cores} cores, load average {os.getloadavg()[0]:.1f} before")
    print("| BLAS threads per process | embeddings | p50 ms | p90 ms | p99 ms | max ms | p50, p99 vs 1 thread |")
    print("| --- | --- | --- | --- | --- | --- | --- |")
    baseline: list[float] = []
    for blas in dict.fromkeys((1, cores)):
        children = [subprocess.Popen([sys.executable, __file__, "--child", str(blas), "--threads", str(args.threads),
                                      "--seconds", str(args.seconds), "--think-ms", str(args.think_ms),
                                      "--seed", str(args.seed + i)], stdout=subprocess.PIPE, text=True)
                    for i in range(args.processes)]
        ordered = sorted(ms for process in children for ms in json.loads(process.communicate()[0].splitlines()[-1]))
        baseline = baseline or ordered
        ratio = (f"{percentile(ordered, 50) / percentile(baseline, 50):.2f}, "
                 f"{percentile(ordered, 99) / percentile(baseline, 99):.2f}")
        print(f"| {blas} | {len(ordered)} | {percentile(ordered, 50):.1f} | {percentile(ordered, 90):.1f} "
              f"| {percentile(ordered, 99):.1f} | {max(ordered):.1f} | {ratio} |")
    print(f"load average {os.getloadavg()[0]:.1f} after")
    return 0


if __name__ == "__main__":
    sys.exit(main())
