"""Speed of ambiguity detection: cold start of `clarinav analyze`, warm latency per instruction, training.

    .venv/bin/python benchmarks/ambiguity.py [--embedder minilm] [--repeats 5] [--retrain]

Prints one table of medians, wall-clock and CPU time (user + system; CPU time is what a loaded shared
machine distorts least). Cold start runs the real CLI in a fresh process (model already cached) and is
compared with `clarinav world show` on the same map, a CLI start that loads the world and nothing else. Warm latency analyses sentences the embedding
cache has never seen (an uncached embedder), so it is what a new instruction costs; the cached row is a
repeated instruction. `--retrain` also times training from scratch (embeddings served from the cache).
"""

from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
import time
from pathlib import Path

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


def _run(command: list[str]) -> tuple[float, float]:
    """Wall and CPU seconds of one child process."""
    before = os.times()
    start = time.perf_counter()
    subprocess.run(command, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    wall = time.perf_counter() - start
    after = os.times()
    return wall, (after.children_user - before.children_user) + (after.children_system - before.children_system)


def _timed(function, *args) -> tuple[float, float]:
    start, cpu = time.perf_counter(), time.process_time()
    function(*args)
    return time.perf_counter() - start, time.process_time() - cpu


def _row(name: str, samples: list[tuple[float, float]], note: str = "") -> tuple[str, float, float, str]:
    return name, _median_ms([w for w, _ in samples]), _median_ms([c for _, c in samples]), note


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--embedder", default="minilm", choices=("minilm", "tfidf", "openai"))
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--retrain", action="store_true", help="also time training from scratch")
    args = parser.parse_args()

    from clarinav.language.ambiguity import AmbiguityDetector
    from clarinav.language.embedders import get_embedder
    from clarinav.world import load_world

    rows: list[tuple[str, float, float, str]] = []
    if args.retrain:
        rows.append(_row("training from scratch (embeddings cached)", [_timed(
            lambda: AmbiguityDetector.load_default(embedder=args.embedder, retrain=True, progress=False))]))
    detector = AmbiguityDetector.load_default(embedder=args.embedder)  # trains once if not cached

    clarinav = str(Path(sys.executable).with_name("clarinav"))
    analyze = [clarinav, "analyze", "--world", str(WORLD), "--json", "--embedder", args.embedder,
               "Go to the meeting room"]
    baseline = [clarinav, "world", "show", str(WORLD), "--json"]
    cold = [_run(analyze) for _ in range(args.repeats)]
    base = [_run(baseline) for _ in range(args.repeats)]
    ratio = _median_ms([w for w, _ in cold]) / _median_ms([w for w, _ in base])
    rows.append(_row("cold start: clarinav analyze, 1 instruction", cold, f"{ratio:.1f}x baseline (wall)"))
    rows.append(_row("baseline: clarinav world show (same map)", base))

    world = load_world(WORLD)
    fresh = detector if args.embedder == "tfidf" else detector.with_embedder(get_embedder(args.embedder, cached=False))
    fresh.analyze(SENTENCES[0], world)  # load the model weights once
    new = [_timed(fresh.analyze, sentence, world) for _ in range(args.repeats) for sentence in SENTENCES]
    repeated = [_timed(detector.analyze, sentence, world) for _ in range(args.repeats) for sentence in SENTENCES]
    rows.append(_row("warm analyze, new instruction", new))
    rows.append(_row("warm analyze, repeated instruction (cache hit)", repeated))

    from clarinav.language import ground

    rows.append(_row("  of which grounding", [_timed(ground, s, world) for s in SENTENCES * args.repeats]))
    if args.embedder != "tfidf":
        raw = get_embedder(args.embedder, cached=False)
        rows.append(_row("  of which embedding", [_timed(raw.embed, [s]) for s in SENTENCES * args.repeats]))
        batch = [_timed(raw.embed, SENTENCES * 10) for _ in range(args.repeats)]
        rows.append(_row("embedding 100 sentences in one call, per sentence",
                         [(w / 100, c / 100) for w, c in batch]))

    width = max(len(name) for name, *_ in rows)
    print(f"load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} CPUs")
    print(f"{'measurement (median of ' + str(args.repeats) + ' repeats)':<{width}}  {'wall ms':>9}  {'CPU ms':>9}  notes")
    for name, wall, cpu, note in rows:
        print(f"{name:<{width}}  {wall:>9.1f}  {cpu:>9.1f}  {note}")
    figures = {row[0]: row for row in rows}
    samples = args.repeats * len(SENTENCES)
    for name, key, unit, scale, state, runs in (
            ("training from scratch (embeddings cached)", "ambiguity.retrain_s", "s", 1e-3, "cold", 1),
            ("cold start: clarinav analyze, 1 instruction", "ambiguity.cold_start_s", "s", 1e-3, "cold", args.repeats),
            ("warm analyze, new instruction", "ambiguity.warm_new_ms", "ms", 1.0, "warm", samples),
            ("warm analyze, repeated instruction (cache hit)", "ambiguity.warm_repeated_ms", "ms", 1.0, "warm",
             samples)):
        if name in figures:
            record(key, figures[name][1] * scale, unit, f"{name} ({args.embedder}), wall", runs=runs, state=state)
            record(key.rsplit("_", 1)[0] + "_cpu_" + unit, figures[name][2] * scale, unit,
                   f"{name} ({args.embedder}), CPU time", runs=runs, state=state)
    return 0


if __name__ == "__main__":
    sys.exit(main())
