"""Speed of ambiguity detection: cold start of `clarinav analyze`, warm latency per instruction, training.

    .venv/bin/python benchmarks/ambiguity.py [--embedder minilm] [--repeats 5] [--retrain]
    .venv/bin/python benchmarks/ambiguity.py --baseline-src ../i13-base/src   # also another checkout

Prints one table of medians, wall-clock and CPU time (user + system; CPU time is what a loaded shared
machine distorts least). Cold start runs the real CLI in a fresh process (model already cached) and is
compared with `clarinav world show` on the same map, a CLI start that loads the world and nothing else. Warm latency analyses sentences the embedding
cache has never seen (an uncached embedder), so it is what a new instruction costs; the cached row is a
repeated instruction. `--retrain` also times training from scratch (embeddings served from the cache).
The warm rows are timed in a worker process (`benchmarks/baseline.py`); `--baseline-src DIR` runs a second
worker with DIR first on PYTHONPATH on the same sentences, the two taking turns, runs the cold starts with
DIR too, alternating, and prints both medians and the ratio ours / theirs.
"""

from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
import time
from pathlib import Path

from baseline import OURS, WORKER_FLAG, Rows, Sample, compare, run_rounds, serve, timed
from recording import record

ROOT = Path(__file__).resolve().parents[1]
WORLD = ROOT / "worlds" / "office.yaml"
SENTENCES = [
    "Go to the meeting room and then come back to the lobby.",
    "Visit the kitchen, then Ana's office, but never enter the server room.",
    "Could you head to the office next to the library?",
    "Take me to the room I like the most.",
    "Swing by the big meeting room after the lab.",
    "Go to the restroom and wait there.",
    "Navigate to the illuminated space near the corridor.",
    "Before lunch, stop by Ben's office and then the kitchen.",
    "Patrol the corridor, then return to reception.",
    "Drop the parcel in the quiet room, avoiding the lab.",
]


def _median_ms(samples: list[float]) -> float:
    return statistics.median(samples) * 1000


def _run(command: list[str], source: Path = OURS) -> Sample:
    """Wall and CPU seconds of one child process, with `source` first on PYTHONPATH."""
    before = os.times()
    start = time.perf_counter()
    subprocess.run(command, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                   env={**os.environ, "PYTHONPATH": str(source)})
    wall = time.perf_counter() - start
    after = os.times()
    return wall, (after.children_user - before.children_user) + (after.children_system - before.children_system)


def _row(name: str, samples: list[Sample], note: str = "") -> tuple[str, float, float, str]:
    return name, _median_ms([w for w, _ in samples]), _median_ms([c for _, c in samples]), note


COLD, COLD_BASELINE = "cold start: clarinav analyze, 1 instruction", "baseline: clarinav world show (same map)"
COMPARED = {"warm analyze, new instruction": "warm_new",
            "warm analyze, repeated instruction (cache hit)": "warm_repeated", "  of which grounding": "grounding", "  of which embedding": "embedding",
            "embedding 100 sentences in one call, per sentence": "embedding_batch", COLD: "cold_start"}


def prepare(given: dict) -> dict:
    """The worker's set-up: the detector loaded (trained once if not cached), the embedder's weights loaded."""
    from clarinav.language import ground
    from clarinav.language.ambiguity import AmbiguityDetector
    from clarinav.language.embedders import get_embedder
    from clarinav.world import load_world

    embedder, world, sentences = given["embedder"], load_world(given["world"]), given["sentences"]
    detector = AmbiguityDetector.load_default(embedder=embedder, progress=False)
    fresh = detector if embedder == "tfidf" else detector.with_embedder(get_embedder(embedder, cached=False))
    fresh.analyze(sentences[0], world)  # load the model weights once
    raw = None if embedder == "tfidf" else get_embedder(embedder, cached=False)
    return {"detector": detector, "fresh": fresh, "raw": raw, "ground": ground, "world": world,
            "sentences": sentences}


def measure_round(state: dict) -> Rows:
    """One pass over the sentences for each warm row."""
    world, sentences = state["world"], state["sentences"]
    rows = {"warm analyze, new instruction": [timed(state["fresh"].analyze, s, world) for s in sentences],
            "warm analyze, repeated instruction (cache hit)": [timed(state["detector"].analyze, s, world)
                                                               for s in sentences],
            "  of which grounding": [timed(state["ground"], s, world) for s in sentences]}
    if state["raw"] is not None:
        rows["  of which embedding"] = [timed(state["raw"].embed, [s]) for s in sentences]
        wall, cpu = timed(state["raw"].embed, sentences * 10)
        rows["embedding 100 sentences in one call, per sentence"] = [(wall / 100, cpu / 100)]
    return rows


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--embedder", default="minilm", choices=("minilm", "tfidf", "openai"))
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--retrain", action="store_true", help="also time training from scratch")
    parser.add_argument("--baseline-src", type=Path, default=None, metavar="DIR",
                        help="also time another checkout's src (first on PYTHONPATH) on the same sentences")
    args = parser.parse_args()

    from clarinav.language.ambiguity import AmbiguityDetector

    rows: list[tuple[str, float, float, str]] = []
    if args.retrain:
        rows.append(_row("training from scratch (embeddings cached)", [timed(
            lambda: AmbiguityDetector.load_default(embedder=args.embedder, retrain=True, progress=False))]))
    ours, theirs = run_rounds(Path(__file__), {"embedder": args.embedder, "world": str(WORLD),
                                               "sentences": SENTENCES}, args.repeats, args.baseline_src)

    clarinav = str(Path(sys.executable).with_name("clarinav"))
    analyze = [clarinav, "analyze", "--world", str(WORLD), "--json", "--embedder", args.embedder,
               "Go to the meeting room"]
    baseline = [clarinav, "world", "show", str(WORLD), "--json"]
    sources = {"ours": OURS} | ({"theirs": args.baseline_src.resolve()} if args.baseline_src else {})
    cold: dict[str, Rows] = {side: {} for side in sources}
    for number in range(args.repeats):
        for side in list(sources)[::1 if number % 2 == 0 else -1]:
            for name, command in ((COLD, analyze), (COLD_BASELINE, baseline)):
                cold[side].setdefault(name, []).append(_run(command, sources[side]))
    mine = cold["ours"]
    ratio = _median_ms([w for w, _ in mine[COLD]]) / _median_ms([w for w, _ in mine[COLD_BASELINE]])
    rows.append(_row(COLD, mine[COLD], f"{ratio:.1f}x baseline (wall)"))
    rows.append(_row(COLD_BASELINE, mine[COLD_BASELINE]))
    rows += [_row(name, samples) for name, samples in ours.items()]

    width = max(len(name) for name, *_ in rows)
    print(f"load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} CPUs")
    print(f"{'measurement (median of ' + str(args.repeats) + ' repeats)':<{width}}  {'wall ms':>9}  {'CPU ms':>9}  notes")
    for name, wall, cpu, note in rows:
        print(f"{name:<{width}}  {wall:>9.1f}  {cpu:>9.1f}  {note}")
    figures = {row[0]: row for row in rows}
    samples = args.repeats * len(SENTENCES)
    for name, key, unit, scale, state, runs in (
            ("training from scratch (embeddings cached)", "ambiguity.retrain_s", "s", 1e-3, "cold", 1),
            (COLD, "ambiguity.cold_start_s", "s", 1e-3, "cold", args.repeats),
            ("warm analyze, new instruction", "ambiguity.warm_new_ms", "ms", 1.0, "warm", samples),
            ("warm analyze, repeated instruction (cache hit)", "ambiguity.warm_repeated_ms", "ms", 1.0, "warm",
             samples)):
        if name in figures:
            record(key, figures[name][1] * scale, unit, f"{name} ({args.embedder}), wall", runs=runs, state=state)
            record(key.rsplit("_", 1)[0] + "_cpu_" + unit, figures[name][2] * scale, unit,
                   f"{name} ({args.embedder}), CPU time", runs=runs, state=state)
    if theirs is not None:
        compare("ambiguity", COMPARED, {**ours, **mine}, {**theirs, **cold["theirs"]}, args.baseline_src)
    return 0


if __name__ == "__main__":
    if WORKER_FLAG in sys.argv:
        serve(prepare, measure_round)
    else:
        sys.exit(main())
