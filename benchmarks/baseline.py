"""Warm latency of two checkouts in one run: the same measurement, the same inputs, in two resident processes.

A benchmark with `--baseline-src DIR` starts itself twice as a worker (`SCRIPT --worker INPUTS.json`): once with
this checkout's `src` first on PYTHONPATH and once with DIR (an older clarinav). Each worker loads its models and
warms up, says it is ready, then measures one round whenever it is asked, so that the two take turns round by
round (in the order A B B A A B ...) and a change of the shared machine's load falls on both alike. The inputs
(texts and world files) are chosen by the parent and handed to both workers in one JSON file, so an older
checkout measures exactly the same instructions. Without `--baseline-src` only this checkout's worker runs.

The worker's side is `serve(prepare, measure_round)`; the parent's is `run_rounds(...)`, and `compare(...)`
prints the medians of both and the ratio ours / theirs, and records that ratio in the results file.
"""

from __future__ import annotations

import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

from recording import record

ROOT = Path(__file__).resolve().parents[1]
OURS = ROOT / "src"
WORKER_FLAG = "--worker"
READY = "ready"

Sample = tuple[float, float]   # (wall s, CPU s) of one call
Rows = dict[str, list[Sample]]


def timed(function: Callable[..., object], *args: object) -> Sample:
    started, cpu = time.perf_counter(), time.process_time()
    function(*args)
    return time.perf_counter() - started, time.process_time() - cpu


def serve(prepare: Callable[[dict[str, Any]], Any], measure_round: Callable[[Any], Rows]) -> None:
    """The worker: prepare(inputs) once (models loaded, warmed up), then one JSON line of measure_round(state)
    per line 'run' on stdin. Whatever the measured code prints goes to stderr, not into the results."""
    results = os.fdopen(os.dup(sys.stdout.fileno()), "w", buffering=1)
    os.dup2(sys.stderr.fileno(), sys.stdout.fileno())
    inputs_path = Path(sys.argv[sys.argv.index(WORKER_FLAG) + 1])
    state = prepare(json.loads(inputs_path.read_text(encoding="utf-8")))
    results.write(READY + "\n")
    for line in sys.stdin:
        if line.strip() != "run":
            break
        results.write(json.dumps(measure_round(state)) + "\n")


class Worker:
    """One worker process with `source` first on PYTHONPATH."""

    def __init__(self, script: Path, source: Path, inputs: Path, arguments: list[str]) -> None:
        env = {**os.environ, "PYTHONPATH": os.pathsep.join([str(source), str(ROOT / "benchmarks")])}
        self.source = source
        self.process = subprocess.Popen([sys.executable, str(script), WORKER_FLAG, str(inputs), *arguments],
                                        stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True, env=env,
                                        cwd=ROOT)

    def _answer(self) -> str:
        line = self.process.stdout.readline()
        if not line:
            raise RuntimeError(f"the worker with {self.source} on PYTHONPATH stopped (exit {self.process.wait()})")
        return line

    def wait_ready(self) -> None:
        if self._answer().strip() != READY:
            raise RuntimeError(f"the worker with {self.source} on PYTHONPATH did not start")

    def round(self) -> Rows:
        self.process.stdin.write("run\n")
        self.process.stdin.flush()
        return {row: [tuple(sample) for sample in samples] for row, samples in json.loads(self._answer()).items()}

    def close(self) -> None:
        self.process.stdin.close()
        self.process.wait(60)


def run_rounds(script: Path, inputs: dict[str, Any], rounds: int, baseline: Path | None,
               arguments: tuple[str, ...] = ()) -> tuple[Rows, Rows | None]:
    """(our samples, the baseline's samples or None): `rounds` rounds of each worker, taking turns."""
    sources = {"ours": OURS} | ({"theirs": baseline.resolve()} if baseline else {})
    with tempfile.TemporaryDirectory() as directory:
        path = Path(directory) / "inputs.json"
        path.write_text(json.dumps(inputs), encoding="utf-8")
        workers = {side: Worker(script, source, path, list(arguments)) for side, source in sources.items()}
        try:
            for worker in workers.values():
                worker.wait_ready()
            samples: dict[str, Rows] = {side: {} for side in workers}
            order = list(workers)
            for number in range(rounds):
                for side in order if number % 2 == 0 else order[::-1]:
                    for row, values in workers[side].round().items():
                        samples[side].setdefault(row, []).extend(values)
        finally:
            for worker in workers.values():
                worker.close()
    return samples["ours"], samples.get("theirs")


def median_ms(samples: list[Sample], part: int = 0) -> float:
    """Median wall (part 0) or CPU (part 1) time of `samples`, in ms."""
    return statistics.median(sample[part] for sample in samples) * 1000


def compare(prefix: str, keys: dict[str, str], ours: Rows, theirs: Rows, baseline: Path) -> None:
    """Print our and the baseline's medians of each row named in `keys` (row -> figure key) and the ratios
    ours / theirs, and record the ratios as `PREFIX.KEY.baseline_ratio` (wall) and `.baseline_cpu_ratio`."""
    print(f"\nthis checkout ({OURS}) against {baseline} (same inputs, alternating rounds, load "
          f"{os.getloadavg()[0]:.1f}):\n")
    width = max(len(row) for row in keys)
    print(f"| {'measurement':<{width}} | ours ms | theirs ms | ours / theirs | ours CPU ms | theirs CPU ms "
          "| CPU ours / theirs |")
    print(f"|{'-' * (width + 2)}|--------:|----------:|--------------:|------------:|--------------:|"
          "------------------:|")
    for row, key in keys.items():
        if row not in ours or row not in theirs:
            continue
        wall = (median_ms(ours[row]), median_ms(theirs[row]))
        cpu = (median_ms(ours[row], 1), median_ms(theirs[row], 1))
        print(f"| {row:<{width}} | {wall[0]:7.2f} | {wall[1]:9.2f} | {wall[0] / wall[1]:13.2f} | {cpu[0]:11.2f} "
              f"| {cpu[1]:13.2f} | {cpu[0] / cpu[1]:17.2f} |")
        name = baseline.parent.name if baseline.name == "src" else baseline.name
        for suffix, (mine, other) in (("baseline_ratio", wall), ("baseline_cpu_ratio", cpu)):
            record(f"{prefix}.{key}.{suffix}", mine / other, "x",
                   f"{row}: {'wall' if suffix == 'baseline_ratio' else 'CPU'} time of this code over {name}'s, "
                   "same inputs, same run", statistic="ratio", runs=len(ours[row]), state="warm")
