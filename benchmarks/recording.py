"""How a benchmark script hands its figures to `benchmarks/run.py` (`make bench`), which writes them, with the
date, machine, load average and versions, into the one results file benchmarks/results/results.json.

A script calls `record(...)` for each figure the docs may quote; run by hand (without the runner) it only
prints its tables, since CLARINAV_BENCH_RECORD is unset and `record` does nothing.
"""

from __future__ import annotations

import json
import os

RECORD_ENV = "CLARINAV_BENCH_RECORD"


def record(key: str, value: float, unit: str, what: str, *, statistic: str = "median", runs: int | None = None,
           state: str | None = None) -> None:
    """One figure: `key` is dotted and stable (e.g. "planning.grid_1000.discrete_ms"), `unit` is what the
    README prints after the number ("ms", "s", "x", "%", ""), `statistic` how `runs` samples were reduced
    (median, p50, p99, max, min, count, ratio ...) and `state` "warm" or "cold" where that matters."""
    target = os.environ.get(RECORD_ENV)
    if not target:
        return
    entry = {"key": key, "value": float(value), "unit": unit, "what": what, "statistic": statistic,
             "runs": runs, "state": state, "load": round(os.getloadavg()[0], 1)}
    with open(target, "a", encoding="utf-8") as handle:
        handle.write(json.dumps(entry) + "\n")
