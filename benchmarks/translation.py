"""Warm per-instruction latency of the embedded translator, against grounding alone as the baseline.

    .venv/bin/python benchmarks/translation.py [--repeat N]
    .venv/bin/python benchmarks/translation.py --baseline-src ../i13-base/src   # also another checkout

Prints one row per stage (median and 90th percentile in ms, and the ratio of medians to grounding alone);
the last row times every fourth command of data/patterns.jsonl (mission patterns on maps with long names).
The model is trained or loaded from the cache before timing starts, so every number is warm. The timing runs
in a worker process (`benchmarks/baseline.py`); `--baseline-src DIR` runs a second worker with DIR first on
PYTHONPATH on the same instructions, the two taking turns, and prints both medians and the ratio ours / theirs.
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
from pathlib import Path

from baseline import WORKER_FLAG, Rows, compare, run_rounds, serve, timed
from recording import record

ROOT = Path(__file__).resolve().parents[1]
WORLDS = ROOT / "worlds"
SENTENCES = {
    "paper": ["Go to the green room, then the red room, and never enter the blue room.",
              "Visit the red room and the green room in any order.",
              "Don't enter the blue room until you reach the green room.",
              "Go to the red room and come back.",
              "Stay in the hall and go to either the red room or the green room."],
    "office": ["Go to the kitchen, then the library, avoiding the server room.",
               "Visit the lab before Ben's office.",
               "Reach the restroom without passing through the corridor."],
}


STAGES = {"grounding only (baseline)": "grounding", "embedded, grammar only": "grammar",
          "embedded (grammar + model)": "embedded", "embedded, pattern commands": "patterns"}


def inputs() -> dict[str, list[tuple[str, str]]]:
    """The instructions and pattern commands, each with the file of its world."""
    from clarinav.language.translate.corpus import public_available, public_examples
    from clarinav.world import load_world

    items = [(text, str(WORLDS / f"{name}.yaml")) for name, texts in SENTENCES.items() for text in texts]
    for name in ("cleanup", "drone"):
        if public_available(name):
            items += [(e.text, str(WORLDS / f"{name}.yaml")) for e in public_examples(name)[::50]]
    files = {load_world(path).name: str(path) for path in [*(ROOT / "data" / "patterns").glob("*.yaml"),
                                                            *WORLDS.glob("*.yaml")]}
    rows = [json.loads(line) for line in (ROOT / "data" / "patterns.jsonl").open(encoding="utf-8")]
    return {"items": items, "patterns": [(row["text"], files[row["world"]]) for row in rows[::4]]}


def prepare(given: dict[str, list[list[str]]]) -> dict:
    """The worker's set-up: worlds loaded, the translators trained or loaded and run once."""
    from clarinav.errors import ClarinavError
    from clarinav.language import ground
    from clarinav.language.translate import EmbeddedTranslator, default_translator
    from clarinav.world import load_world

    worlds = {path: load_world(path) for path in {path for part in given.values() for _, path in part}}
    items = [(text, worlds[path]) for text, path in given["items"]]
    patterns = [(text, worlds[path]) for text, path in given["patterns"]]
    embedded = default_translator()
    embedded.translate(*items[0])

    def attempt(translator):
        def run(text, world):
            try:
                translator.translate(text, world)
            except ClarinavError:
                return  # unresolvable sentences still cost time; the benchmark only times them
        return run

    stages = list(STAGES)
    return {stages[0]: (ground, items), stages[1]: (attempt(EmbeddedTranslator(use_model=False)), items),
            stages[2]: (attempt(embedded), items), stages[3]: (attempt(embedded), patterns)}


def measure_round(stages: dict) -> Rows:
    return {stage: [timed(function, *item) for item in items] for stage, (function, items) in stages.items()}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=5, help="rounds over the instructions (default 5)")
    parser.add_argument("--baseline-src", type=Path, default=None, metavar="DIR",
                        help="also time another checkout's src (first on PYTHONPATH) on the same instructions")
    args = parser.parse_args()
    given = inputs()
    ours, theirs = run_rounds(Path(__file__), given, args.repeat, args.baseline_src)
    print(f"{len(given['items'])} instructions (and {len(given['patterns'])} mission-pattern commands) x "
          f"{args.repeat} repeats, warm\n")
    baseline = statistics.median(wall for wall, _ in ours["grounding only (baseline)"])
    print(f"| {'stage':<28} | median ms | p90 ms | x baseline |")
    print(f"|{'-' * 30}|----------:|-------:|-----------:|")
    for name, samples in ours.items():
        walls = [wall for wall, _ in samples]
        median = statistics.median(walls)
        p90 = statistics.quantiles(walls, n=10)[-1]
        print(f"| {name:<28} | {median * 1000:9.2f} | {p90 * 1000:6.2f} | {median / baseline:10.1f} |")
        record(f"translation.{STAGES[name]}_ms", median * 1000, "ms", f"translation latency per instruction, {name}",
               runs=len(samples), state="warm")
    if theirs is not None:
        compare("translation", STAGES, ours, theirs, args.baseline_src)


if __name__ == "__main__":
    if WORKER_FLAG in sys.argv:
        serve(prepare, measure_round)
    else:
        main()
