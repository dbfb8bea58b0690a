"""Places named by their kind ("the hotel", "the bank", "security"): ground / ask / unknown, per method.

    python benchmarks/kinds.py [--data data/referring/kinds.jsonl] [--worlds W1,W2] [--show] [--sweep]

Each record (data/README.md, "Kind nouns") is one instruction naming one place by its kind, with its gold:
`resolved` (one place of the map fits), `ask` (several fit: the robot must ask, offering them) or `unknown`
(nothing on the map fits). Per record the outcome is
- right: resolved to the gold place; asked offering every gold place (ask); unknown with nothing offered
  (unknown);
- asked: a safe answer that is not the best one: asked about a place that is unique, or asked about a phrase
  nothing fits (a needless question);
- wrong: grounded (resolved, collective, any) to another place, or to one place where several fit or none;
- dropped: no mention at all, or an unknown mention offering nothing when a place fits.
Methods, all in one process: `system` (clarinav's grounding as shipped), `no-lexicon` (the same with the
lexicon's decision switched off; its chunking of kind nouns stays), and with --sweep `minilm` alone (all-MiniLM-L6-v2 cosine between "a <phrase>"
and each region's name and its parts; ground at or above the threshold with MARGIN over the next place, ask
from ASK, else unknown) over a range of thresholds: the calibration table of docs/grounding.md.
"""

from __future__ import annotations

import argparse
import collections
import json
import re
import time
from pathlib import Path
from unittest import mock

import numpy as np

from clarinav.language import ground
from clarinav.language.grounding.model import Mention
from clarinav.world import World, load_world

from clarinav.language.grounding import matching

try:
    from clarinav.language.grounding import kinds
except ImportError:  # a checkout from before the kind lexicon: score its grounding as `system` only
    kinds = None  # type: ignore[assignment]
# The module `settle` finds the kind reading step in: matching, or kinds in checkouts from before session 11.
KIND_STEP = next((module for module in (matching, kinds) if hasattr(module, "by_kind")), None)

DATA = Path(__file__).resolve().parents[1] / "data" / "referring"
OUTCOMES = ("right", "asked", "wrong", "dropped")
ASKING = ("ambiguous", "unknown")


def outcome(gold: dict, mention: Mention | None) -> str:
    """The outcome of one record (module docstring)."""
    if mention is None:
        return "dropped"
    offered = set(mention.candidates)
    asking = mention.status in ASKING
    if gold["status"] == "unknown":
        if mention.status == "unknown" and not offered:
            return "right"
        return "asked" if asking else "wrong"
    if not offered:
        return "dropped"
    if gold["status"] == "ask":
        if asking and set(gold["offers"]) <= offered:
            return "right"
        return "asked" if asking and set(gold["offers"]) & offered else "wrong"
    wanted = set(gold["regions"])
    if mention.status == "resolved" and offered == wanted:
        return "right"
    return "asked" if asking and wanted <= offered else "wrong"


def _mention(record: dict, world: World) -> Mention | None:
    """The mention of the record's phrase (the one whose text holds its last word), else the only one."""
    mentions = ground(record["text"], world).mentions
    last = record["phrase"].split()[-1].lower()
    for mention in mentions:
        if last in mention.text.lower():
            return mention
    return mentions[0] if len(mentions) == 1 else None


def score_system(records: list[dict], worlds: dict[str, World]) -> tuple[collections.Counter, list[str], list[float]]:
    counts: collections.Counter = collections.Counter()
    shown, times = [], []
    for record in records:
        started = time.perf_counter()
        mention = _mention(record, worlds[record["world"]])
        times.append(time.perf_counter() - started)
        result = outcome(record["mention"], mention)
        counts[result] += 1
        counts[f"{record['mention']['status']}:{result}"] += 1
        if result != "right":
            got = "no mention" if mention is None else f"{mention.text!r} {mention.status} {list(mention.candidates)[:4]}"
            shown.append(f"{result:<7} {record['id']:<32} {record['text']!r}\n        gold {record['mention']} got {got}")
    return counts, shown, times


def _row(name: str, counts: collections.Counter) -> str:
    n = sum(counts[o] for o in OUTCOMES)
    cells = " ".join(f"{counts[o]:>7}" for o in OUTCOMES)
    by_gold = "  ".join(f"{g} {counts[f'{g}:right']}/{sum(counts[f'{g}:{o}'] for o in OUTCOMES)}"
                        for g in ("resolved", "ask", "unknown"))
    return f"{name:<22} {n:>5} {cells}   right {counts['right'] / max(n, 1):6.1%}   ({by_gold})"


class _MiniLM:
    """MiniLM alone: cosine between "a <phrase>" and each region's name and name parts, best per region."""

    def __init__(self) -> None:
        from clarinav.language.embedders import get_embedder

        self.embedder = get_embedder("minilm")
        self.cache: dict[str, tuple[list[str], np.ndarray]] = {}

    def scores(self, world: World, phrase: str) -> list[tuple[str, float]]:
        if world.name not in self.cache:
            owners, texts = [], []
            for region in world.places:
                for label in region.labels:
                    for text in {label, *(p.strip() for p in re.split(r"\s[-–]\s|[,()#@/]", label) if p.strip())}:
                        owners.append(region.id)
                        texts.append(text)
            self.cache[world.name] = (owners, self.embedder.embed(texts))
        owners, vectors = self.cache[world.name]
        query = re.sub(r"^(the|a|an)\s+", "", phrase.strip(), flags=re.I)
        sims = vectors @ self.embedder.embed([f"a {query}"])[0]
        best: dict[str, float] = {}
        for owner, s in zip(owners, sims.tolist()):
            best[owner] = max(best.get(owner, -1.0), s)
        return sorted(best.items(), key=lambda item: -item[1])


def _minilm_mention(ranked: list[tuple[str, float]], threshold: float, margin: float, ask: float) -> Mention:
    (top, s1), s2 = ranked[0], ranked[1][1] if len(ranked) > 1 else 0.0
    if s1 >= threshold and s1 - s2 >= margin:
        return Mention("x", 0, 1, (top,), "resolved")
    if s1 >= ask:
        return Mention("x", 0, 1, tuple(r for r, s in ranked if s >= s1 - margin), "unknown")
    return Mention("x", 0, 1, (), "unknown")


def sweep(records: list[dict], worlds: dict[str, World], margin: float, ask: float) -> None:
    model = _MiniLM()
    ranked = [model.scores(worlds[r["world"]], r["phrase"]) for r in records]
    print(f"\nMiniLM alone (margin {margin}, ask from {ask}):")
    print(f"{'ground at':<22} {'n':>5} " + " ".join(f"{o:>7}" for o in OUTCOMES))
    for threshold in (0.40, 0.45, 0.50, 0.55, 0.60, 0.65, 0.70, 0.80):
        counts: collections.Counter = collections.Counter()
        for record, rank in zip(records, ranked):
            result = outcome(record["mention"], _minilm_mention(rank, threshold, margin, ask))
            counts[result] += 1
            counts[f"{record['mention']['status']}:{result}"] += 1
        print(_row(f"{threshold:.2f}", counts))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--data", type=Path, default=DATA / "kinds.jsonl", help="records to score (jsonl)")
    parser.add_argument("--worlds", default="", help="comma-separated maps to keep (default: all)")
    parser.add_argument("--show", action="store_true", help="print every record that is not right")
    parser.add_argument("--sweep", action="store_true", help="also score MiniLM alone over a range of thresholds")
    parser.add_argument("--margin", type=float, default=0.05, help="MiniLM: lead over the next place to ground")
    parser.add_argument("--ask", type=float, default=0.35, help="MiniLM: similarity from which to ask")
    args = parser.parse_args()
    records = [json.loads(line) for line in args.data.read_text(encoding="utf-8").splitlines() if line.strip()]
    if args.worlds:
        keep = set(args.worlds.split(","))
        records = [r for r in records if r["world"] in keep]
    worlds = {name: load_world(DATA / "worlds" / f"{name}.yaml") for name in sorted({r["world"] for r in records})}
    print(f"{len(records)} records on {len(worlds)} maps ({', '.join(worlds)})")
    print(f"{'method':<22} {'n':>5} " + " ".join(f"{o:>7}" for o in OUTCOMES))
    if KIND_STEP is not None:
        with mock.patch.object(KIND_STEP, "by_kind", lambda index, phrase, reading: reading):
            before, _, _ = score_system(records, {n: load_world(DATA / "worlds" / f"{n}.yaml") for n in worlds})
        print(_row("no-lexicon", before))
    counts, shown, times = score_system(records, worlds)
    print(_row("system", counts))
    print(f"median ground {sorted(times)[len(times) // 2] * 1000:.2f} ms per instruction")
    if args.sweep:
        sweep(records, worlds, args.margin, args.ask)
    if args.show:
        print("\n" + "\n".join(shown))


if __name__ == "__main__":
    main()
