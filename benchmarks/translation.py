"""Warm per-instruction latency of the embedded translator, against grounding alone as the baseline.

    .venv/bin/python benchmarks/translation.py [--repeat N]

Prints one row per stage (median and 90th percentile in ms, and the ratio of medians to grounding alone);
the last row times every fourth command of data/patterns.jsonl (mission patterns on maps with long names).
The model is trained or loaded from the cache before timing starts, so every number is warm.
"""

from __future__ import annotations

import argparse
import json
import statistics
import time
from pathlib import Path

from recording import record

from clarinav.errors import ClarinavError
from clarinav.language import ground
from clarinav.language.translate import EmbeddedTranslator, default_translator
from clarinav.language.translate.corpus import public_available, public_examples
from clarinav.world import load_world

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


def timed(function, items, repeat: int) -> list[float]:
    samples = []
    for _ in range(repeat):
        for item in items:
            started = time.perf_counter()
            function(*item)
            samples.append((time.perf_counter() - started) * 1000.0)
    return samples


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=5)
    args = parser.parse_args()
    items = [(text, load_world(WORLDS / f"{name}.yaml")) for name, texts in SENTENCES.items() for text in texts]
    for name in ("cleanup", "drone"):
        if public_available(name):
            world = load_world(WORLDS / f"{name}.yaml")
            items += [(e.text, world) for e in public_examples(name)[::50]]
    pattern_worlds = {w.name: w for w in map(load_world, [*(ROOT / "data" / "patterns").glob("*.yaml"),
                                                          *WORLDS.glob("*.yaml")])}
    rows_of_patterns = [json.loads(line) for line in (ROOT / "data" / "patterns.jsonl").open(encoding="utf-8")]
    patterns = [(row["text"], pattern_worlds[row["world"]]) for row in rows_of_patterns[::4]]
    embedded = default_translator()
    grammar_only = EmbeddedTranslator(use_model=False)
    embedded.translate(*items[0])

    def attempt(translator):
        def run(text, world):
            try:
                translator.translate(text, world)
            except ClarinavError:
                return  # unresolvable sentences still cost time; the benchmark only times them
        return run

    rows = [("grounding only (baseline)", timed(ground, items, args.repeat)),
            ("embedded, grammar only", timed(attempt(grammar_only), items, args.repeat)),
            ("embedded (grammar + model)", timed(attempt(embedded), items, args.repeat)),
            ("embedded, pattern commands", timed(attempt(embedded), patterns, args.repeat))]
    baseline = statistics.median(rows[0][1])
    print(f"{len(items)} instructions (and {len(patterns)} mission-pattern commands) x {args.repeat} repeats, "
          "warm\n")
    print(f"| {'stage':<28} | median ms | p90 ms | x baseline |")
    print(f"|{'-' * 30}|----------:|-------:|-----------:|")
    for name, samples in rows:
        median = statistics.median(samples)
        p90 = statistics.quantiles(samples, n=10)[-1]
        print(f"| {name:<28} | {median:9.2f} | {p90:6.2f} | {median / baseline:10.1f} |")
    keys = {"grounding only (baseline)": "grounding", "embedded, grammar only": "grammar",
            "embedded (grammar + model)": "embedded", "embedded, pattern commands": "patterns"}
    for name, samples in rows:
        record(f"translation.{keys[name]}_ms", statistics.median(samples), "ms",
               f"translation latency per instruction, {name}", runs=len(samples), state="warm")


if __name__ == "__main__":
    main()
