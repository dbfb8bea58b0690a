"""LTLf -> DFA construction time: clarinav.ltl beside Spot and ltlf2dfa+MONA, in one process.

    .venv/bin/python benchmarks/ltl_to_dfa.py [--repeats 21] [--regions 10000]

For each typical navigation formula (1 to 6 atoms, nesting up to 4: ordered visits, avoidance, until,
and combinations) it prints the median construction time of

- clarinav over region letters (the formula's regions plus one other; what the planner builds),
- clarinav over all 2^AP set letters (the alphabet Spot and ltlf2dfa work with),
- Spot 2.13: ``from_ltlf`` + ``translate(..., "deterministic", "sbacc", "buchi")`` (which includes
  Spot's WDBA minimisation) + ``to_finite``, when ``import spot`` works,
- ltlf2dfa + MONA: ``LTLfParser()(text).to_dfa()`` (spawns the ``mona`` binary), when both are installed,

with each tool's ratio to clarinav (regions) measured in the same run, the number of DFA states, and
clarinav's time over a world of `--regions` region ids (10,000 by default) with the cost of one step.
"""

from __future__ import annotations

import argparse
import itertools
import platform
import shutil
import statistics
import sys
import time
from collections.abc import Callable

from recording import record

from clarinav.ltl import parse, to_dfa, to_spot

FORMULAS = [
    # (family, Spot-style text)
    ("visit", "F a"),
    ("sequence 2", "F(a & F b)"),
    ("sequence 3", "F(a & F(b & F c))"),
    ("sequence 4", "F(a & F(b & F(c & F d)))"),
    ("avoid", "G !a"),
    ("avoid 2", "G !a & G !b"),
    ("until", "!a U b"),
    ("visit + avoid", "F a & G !b"),
    ("patrol", "G(a -> F b) & G !c"),
    ("unordered 4", "F a & F b & F c & F d"),
    ("seq 3 + avoid", "F(a & F(b & F c)) & G !d"),
    ("seq 3 + until", "(!a U b) & F(b & F(c & F d))"),
    ("combo 6", "F(a & F(b & F c)) & G !d & (!e U f)"),
    ("unordered 6", "F a & F b & F c & F d & F e & F f"),
    ("combo 6 deep", "(!a U b) & F(c & F(d & F(e & F f))) & G !a"),
]


def median_time(repeats: int, action: Callable[..., object], *args: object) -> float:
    """Median wall time of `action(*args)` over `repeats` runs, after one warm-up run."""
    action(*args)  # warm up (grammar compilation, imports)
    samples = []
    for _ in range(repeats):
        start = time.perf_counter()
        action(*args)
        samples.append(time.perf_counter() - start)
    return statistics.median(samples)


def spot_backend():
    try:
        import spot
    except ImportError:
        return None, "not importable"

    def build(text: str):
        f = spot.from_ltlf(spot.formula(text))
        return spot.to_finite(spot.translate(f, "deterministic", "sbacc", "buchi"))

    return (lambda text: build(text), lambda aut: aut.num_states()), f"Spot {spot.version()}"


def ltlf2dfa_backend():
    try:
        from ltlf2dfa.parser.ltlf import LTLfParser
    except ImportError:
        return None, "ltlf2dfa not installed (pip install ltlf2dfa)"
    if shutil.which("mona") is None:
        return None, "MONA not installed (apt-get install mona)"
    parser = LTLfParser()

    def states(dot: str) -> int:
        nodes = {line.split("->")[0].strip() for line in dot.splitlines() if "->" in line and "init" not in line}
        return len(nodes)

    return (lambda text: parser(text).to_dfa(), states), "ltlf2dfa + MONA"


def main(argv: list[str] | None = None) -> int:
    options = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    options.add_argument("--repeats", type=int, default=21, help="timed runs per cell (median reported)")
    options.add_argument("--regions", type=int, default=10_000, help="region ids in the large-world column")
    args = options.parse_args(argv)

    spot_tool, spot_name = spot_backend()
    mona_tool, mona_name = ltlf2dfa_backend()
    print(f"# LTLf -> DFA, median of {args.repeats} runs (ltlf2dfa: {max(3, args.repeats // 4)} runs)")
    print(f"python {platform.python_version()} on {platform.machine()}; {spot_name}; {mona_name}")
    print()
    header = (
        "| family | formula | atoms | states | clarinav regions ms | clarinav 2^AP ms | Spot ms (states) "
        "| Spot/clarinav | ltlf2dfa+MONA ms (states) | ltlf2dfa/clarinav "
        f"| clarinav {args.regions:,} regions ms |"
    )
    print(header)
    print("|" + "---|" * (header.count("|") - 1))
    world = [f"region_{i}" for i in range(args.regions)]
    totals: dict[str, list[float]] = {"ours": [], "spot": [], "mona": [], "big": []}
    for family, text in FORMULAS:
        f = parse(text)
        atoms = sorted(f.atoms())
        regions = [*atoms, "elsewhere"]
        sets = [frozenset(c) for r in range(len(atoms) + 1) for c in itertools.combinations(atoms, r)]
        big_world = [*world, *atoms]
        dfa = to_dfa(f, regions)
        ours = median_time(args.repeats, to_dfa, f, regions)
        ours_sets = median_time(args.repeats, to_dfa, f, sets)
        ours_big = median_time(max(5, args.repeats // 3), to_dfa, f, big_world)
        totals["ours"].append(ours)
        totals["big"].append(ours_big)
        cells = [
            family,
            f"`{text}`",
            str(len(atoms)),
            str(dfa.num_states),
            f"{ours * 1e3:.3f}",
            f"{ours_sets * 1e3:.3f}",
        ]
        spot_text = to_spot(f, spot_ltlf=True)
        if spot_tool is not None:
            build, count = spot_tool
            spot_time = median_time(args.repeats, build, spot_text)
            totals["spot"].append(spot_time)
            cells += [f"{spot_time * 1e3:.3f} ({count(build(spot_text))})", f"{spot_time / ours:.1f}x"]
        else:
            cells += ["n/a", "n/a"]
        if mona_tool is not None:
            build, count = mona_tool
            mona_time = median_time(max(3, args.repeats // 4), build, text)
            totals["mona"].append(mona_time)
            cells += [f"{mona_time * 1e3:.1f} ({count(build(text))})", f"{mona_time / ours:.0f}x"]
        else:
            cells += ["n/a", "n/a"]
        cells.append(f"{ours_big * 1e3:.2f}")
        print("| " + " | ".join(cells) + " |")
        sys.stdout.flush()

    print()
    geo = lambda xs: statistics.geometric_mean(xs)
    print(f"clarinav (regions): median over formulas {statistics.median(totals['ours']) * 1e3:.3f} ms")
    record("ltl_to_dfa.median_ms", statistics.median(totals["ours"]) * 1e3, "ms",
           f"LTLf -> DFA over region letters, median over {len(FORMULAS)} formulas of each one's median",
           runs=args.repeats, state="warm")
    record(f"ltl_to_dfa.regions_{args.regions}.max_ms", max(totals["big"]) * 1e3, "ms",
           f"LTLf -> DFA over a {args.regions:,}-region alphabet, slowest of the {len(FORMULAS)} formulas",
           statistic="max of medians", runs=max(5, args.repeats // 3), state="warm")
    if totals["spot"]:
        ratios = [s / o for s, o in zip(totals["spot"], totals["ours"])]
        print(f"Spot / clarinav: geometric mean {geo(ratios):.1f}x (min {min(ratios):.1f}x, max {max(ratios):.1f}x)")
        record("ltl_to_dfa.spot_ratio", geo(ratios), "x", "Spot's DFA construction time / clarinav's, same "
               "process", statistic="geometric mean of per-formula median ratios", runs=args.repeats)
    if totals["mona"]:
        ratios = [m / o for m, o in zip(totals["mona"], totals["ours"])]
        print(f"ltlf2dfa+MONA / clarinav: geometric mean {geo(ratios):.0f}x")
        record("ltl_to_dfa.mona_ratio", geo(ratios), "x", "ltlf2dfa+MONA's DFA construction time / clarinav's, "
               "same process", statistic="geometric mean of per-formula median ratios")

    # Stepping a 10,000-region DFA: what the planner pays per move.
    f = parse(FORMULAS[-3][1])
    big_world = [*world, *sorted(f.atoms())]
    dfa = to_dfa(f, big_world)
    walk = big_world * 10
    start = time.perf_counter()
    state = dfa.initial
    for letter in walk:
        state = dfa.step(state, letter)
    per_step = (time.perf_counter() - start) / len(walk)
    print(
        f"{len(big_world):,}-letter alphabet, `{FORMULAS[-3][1]}`: {len(dfa.letter_classes)} letter classes, "
        f"{dfa.num_states} states, step() {per_step * 1e9:.0f} ns per letter"
    )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
