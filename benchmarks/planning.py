"""Planning time and path cost against map size and formula size.

Grids of 10 to 10,000 square rooms; formulas "visit k cells in order while avoiding one", k = 1..4:
F(g1 & F(g2 & ...)) & G !d. Methods: the discrete product search alone (door-midpoint polyline), the
discrete search + convex restriction (the default plan), and the full GCS solve (relaxation + rounding),
which also gives a lower bound on the length of any plan. Times are medians over repeats in this process,
with the ratio to the discrete search; GCS runs once per case and only on small maps (it takes minutes on
100 rooms with two goals and grows with doors x DFA states: one vertex per entry door and state).

    .venv/bin/python benchmarks/planning.py [--quick] [--plot benchmarks/results/planning.png]
    .venv/bin/python benchmarks/planning.py --gaps     # optimality gaps on every map in worlds/
    .venv/bin/python benchmarks/planning.py --patrol   # ongoing tasks and counting on the hospital map

`--patrol` plans patrols of k = 2..5 seeded places on worlds/hospital.yaml (G F p1 & ... & G F pk, a
lasso) and counted visits (exactly N visits of a room, N = 1..5, which end; and "patrol two places and
enter a third at most N times", which does not). Per case: the first call in the process ("cold":
includes importing Spot for the first lasso), the median of repeated calls ("warm": the smoothed curve
comes from the per-world memo), the median with that memo cleared before each call ("fresh": every
convex restriction solved again) and without smoothing; the ratio is against `F <room>` planned the same
ways in the same process.
"""

from __future__ import annotations

import argparse
import random
import statistics
import time
from pathlib import Path

from recording import record

from clarinav.planning import plan
from clarinav.world import World, grid_world, load_world

GRIDS = [(2, 5), (5, 5), (10, 10), (25, 40), (100, 100)]
GOALS = [1, 2, 3, 4]
GCS_MAX_PRODUCT = 200            # rooms x (goals + 1): larger product graphs take minutes per solve


def formula_for(world: World, goals: int, seed: int) -> str:
    """k distinct goal cells (not the start) in order, avoiding one other cell; seeded."""
    rng = random.Random(seed)
    cells = [r for r in world.ids if r != world.start_region]
    chosen = rng.sample(cells, goals + 1)
    avoid, targets = chosen[0], chosen[1:]
    body = targets[-1]
    for target in reversed(targets[:-1]):
        body = f"{target} & F({body})" if " " in body else f"{target} & F {body}"
    return f"F({body}) & G !{avoid}" if goals > 1 else f"F {body} & G !{avoid}"


def timed(world: World, formula: str, repeats: int, **options) -> tuple[float, object]:
    times, result = [], None
    for _ in range(repeats):
        began = time.perf_counter()
        result = plan(world, formula, **options)
        times.append((time.perf_counter() - began) * 1000.0)
    return statistics.median(times), result


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="fewer repeats, no 10,000-room grid, no GCS")
    parser.add_argument("--plot", default="benchmarks/results/planning.png", help="where to write the chart")
    parser.add_argument("--gaps", action="store_true",
                        help="instead: discrete + restriction vs the GCS lower bound on every map in worlds/")
    parser.add_argument("--patrol", action="store_true",
                        help="instead: patrols of 2-5 places and counted visits (N = 1..5) on the hospital map")
    args = parser.parse_args()
    if args.gaps:
        gaps()
        return
    if args.patrol:
        patrols(repeats=3 if args.quick else 11)
        return
    grids = GRIDS[:-1] if args.quick else GRIDS
    repeats = 3 if args.quick else 7
    rows = []
    print(f"{'rooms':>6} {'k':>2} {'DFA':>4} {'discrete ms':>11} {'cold ms':>8} {'+restr ms':>10} {'ratio':>6} "
          f"{'GCS ms':>9} {'ratio':>6} {'polyline m':>10} {'smooth m':>9} {'GCS m':>8} {'bound m':>8} {'gap':>6}")
    for r, c in grids:
        world = grid_world(r, c)
        for goals in GOALS:
            formula = formula_for(world, goals, seed=r * 1000 + c * 10 + goals)
            cold_began = time.perf_counter()
            plan(world, formula, smooth=False)
            cold = (time.perf_counter() - cold_began) * 1000.0
            discrete_ms, discrete = timed(world, formula, repeats, smooth=False)
            smooth_ms, smooth = timed(world, formula, max(1, repeats // 2))
            row = {"rooms": r * c, "goals": goals, "dfa": discrete.dfa_states, "discrete_ms": discrete_ms,
                   "cold_ms": cold, "smooth_ms": smooth_ms, "polyline_m": discrete.cost, "smooth_m": smooth.cost,
                   "gcs_ms": None, "gcs_m": None, "bound_m": None}
            if not args.quick and r * c * (goals + 1) <= GCS_MAX_PRODUCT:
                row["gcs_ms"], full = timed(world, formula, 1, method="gcs")
                row["gcs_m"], row["bound_m"] = full.cost, full.lower_bound
            rows.append(row)
            print(_line(row), flush=True)
            record(f"planning.grid_{r * c}.k{goals}.discrete_ms", discrete_ms, "ms",
                   f"discrete plan (DFA construction included), {r * c}-room grid, {goals} goals in order and "
                   "one region avoided", runs=repeats, state="warm")
    if any(row["gcs_ms"] is None for row in rows):
        print(f"GCS skipped where rooms x (goals + 1) > {GCS_MAX_PRODUCT} (a single solve takes minutes there)"
              if not args.quick else "GCS skipped (--quick)")
    solved = [row for row in rows if row["bound_m"] is not None]
    if solved:
        record("planning.grids.worst_gap_pct", max(100.0 * (row["smooth_m"] / row["bound_m"] - 1.0) for row in solved),
               "%", f"default plan's worst gap to the GCS lower bound on grids of {min(r['rooms'] for r in solved)} "
               f"to {max(r['rooms'] for r in solved)} rooms", statistic="max", runs=len(solved))
        record("planning.grids.gcs_min_s", min(row["gcs_ms"] for row in solved) / 1000, "s",
               "fastest full GCS solve on those grids", statistic="min", runs=len(solved))
        record("planning.grids.gcs_max_s", max(row["gcs_ms"] for row in solved) / 1000, "s",
               "slowest full GCS solve on those grids", statistic="max", runs=len(solved))
    _plot(rows, Path(args.plot))
    print(f"wrote {args.plot}")


def gaps(worlds: Path = Path("worlds")) -> None:
    """Per map: three seeded goals visited (1) alone, (2) in order, (3) in any order; cost against the bound."""
    print(f"{'world':<10} {'formula':<58} {'ours m':>8} {'GCS m':>8} {'bound m':>8} {'gap':>7} {'GCS s':>7}")
    worst, cases, equal = 0.0, 0, 0
    for path in sorted(worlds.glob("*.yaml")):
        world = load_world(path)
        allowed = sorted(r for r in world.reachable() if r not in world.forbidden and r != world.start_region)
        a, b, c = random.Random(world.name).sample(allowed, 3)
        for formula in (f"F {a}", f"F({a} & F {b})", f"F {a} & F {b} & F {c}"):
            ours = plan(world, formula)
            began = time.perf_counter()
            full = plan(world, formula, method="gcs")
            seconds = time.perf_counter() - began
            gap = 100.0 * (ours.cost / full.lower_bound - 1.0)
            print(f"{world.name:<10} {formula:<58} {ours.cost:>8.3f} {full.cost:>8.3f} {full.lower_bound:>8.3f} "
                  f"{gap:>6.2f}% {seconds:>7.2f}", flush=True)
            worst, cases = max(worst, gap), cases + 1
            equal += ours.cost <= full.cost * (1 + 1e-6)
    maps = len(list(worlds.glob("*.yaml")))
    record("planning.gaps.worst_pct", worst, "%", f"default plan's worst gap to the GCS lower bound, {cases} cases "
           f"on the {maps} example maps", statistic="max", runs=cases)
    record("planning.gaps.cases", cases, "", "cases of the gap table", statistic="count")
    record("planning.gaps.equal_to_gcs", equal, "", "cases where the default plan is no longer than GCS's best",
           statistic="count", runs=cases)


def patrols(repeats: int, path: Path = Path("worlds/hospital.yaml")) -> None:
    """Ongoing tasks and counting on the hospital map: cold, warm, fresh and polyline medians (ms)."""
    from clarinav.planning import planner

    world = load_world(path)
    rooms = sorted(r.id for r in world.rooms if r.id in world.reachable() and r.id not in world.forbidden
                   and r.id != world.start_region)
    rng = random.Random("patrol")
    places = rng.sample(rooms, 5)
    counted, other = places[0], places[1:3]

    def exactly(times: int) -> str:
        at_least = [counted]
        for _ in range(times):
            at_least.append(f"{counted} & F(!{counted} & F({at_least[-1]}))")
        return f"F({at_least[times - 1]}) & !F({at_least[times]})"

    def at_most(times: int) -> str:
        body = counted
        for _ in range(times):
            body = f"{counted} & F(!{counted} & F({body}))"
        return f"G F {other[0]} & G F {other[1]} & !F({body})"

    cases = [("one goal (baseline)", f"F {places[0]}")]
    cases += [(f"patrol {k}", " & ".join(f"G F {p}" for p in places[:k])) for k in range(2, 6)]
    cases += [(f"exactly {n} visits", exactly(n)) for n in range(1, 6)]
    cases += [(f"patrol 2, at most {n} of a third", at_most(n)) for n in range(1, 6)]

    def fresh() -> float:
        planner._smoothed.clear()
        return 0.0

    print(f"{'case':<34} {'kind':<7} {'cold ms':>8} {'warm ms':>8} {'fresh ms':>9} {'polyline ms':>11} "
          f"{'x base':>7} {'prefix m':>9} {'lap m':>7}")
    base = None
    for name, formula in cases:
        began = time.perf_counter()
        result = plan(world, formula)
        cold = (time.perf_counter() - began) * 1000.0
        warm, _ = timed(world, formula, repeats)
        fresh_times = []
        for _ in range(repeats):
            fresh()
            began = time.perf_counter()
            plan(world, formula)
            fresh_times.append((time.perf_counter() - began) * 1000.0)
        rough, _ = timed(world, formula, repeats, smooth=False)
        fresh_ms = statistics.median(fresh_times)
        base = base or fresh_ms
        kind = "lasso" if result.cycle else "ends"
        print(f"{name:<34} {kind:<7} {cold:>8.1f} {warm:>8.1f} {fresh_ms:>9.1f} {rough:>11.1f} "
              f"{fresh_ms / base:>7.2f} {result.cost:>9.2f} {result.cycle_cost:>7.2f}", flush=True)
        if name.startswith("patrol ") and name[7:].isdigit():
            key, what = f"planning.patrol_{name[7:]}", f"a patrol of {name[7:]} places on {world.name}"
            record(f"{key}.warm_ms", warm, "ms", f"{what}, smoothing cached", runs=repeats, state="warm")
            record(f"{key}.fresh_ms", fresh_ms, "ms", f"{what}, every smoothing solved afresh", runs=repeats)
            record(f"{key}.polyline_ms", rough, "ms", f"{what}, without smoothing", runs=repeats, state="warm")
    print(f"patrol places: {', '.join(places)}; medians of {repeats}; 'x base' = fresh / fresh of the baseline")


def _line(row: dict) -> str:
    def cell(value, width: int, digits: int = 1) -> str:
        return f"{'-':>{width}}" if value is None else f"{value:>{width}.{digits}f}"

    gcs_ratio = None if row["gcs_ms"] is None else row["gcs_ms"] / row["discrete_ms"]
    gap = None if row["bound_m"] is None else 100.0 * (row["smooth_m"] / row["bound_m"] - 1.0)
    return (f"{row['rooms']:>6} {row['goals']:>2} {row['dfa']:>4} {cell(row['discrete_ms'], 11)} "
            f"{cell(row['cold_ms'], 8)} {cell(row['smooth_ms'], 10)} {cell(row['smooth_ms'] / row['discrete_ms'], 6)} "
            f"{cell(row['gcs_ms'], 9, 0)} {cell(gcs_ratio, 6, 0)} {cell(row['polyline_m'], 10, 2)} "
            f"{cell(row['smooth_m'], 9, 2)} {cell(row['gcs_m'], 8, 2)} {cell(row['bound_m'], 8, 2)} "
            + (f"{gap:>5.1f}%" if gap is not None else f"{'-':>6}"))


def _plot(rows: list[dict], output: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (left, right) = plt.subplots(1, 2, figsize=(12, 4.5))
    for goals, marker in zip(GOALS, "osD^", strict=True):
        mine = [row for row in rows if row["goals"] == goals]
        rooms = [row["rooms"] for row in mine]
        left.plot(rooms, [row["discrete_ms"] for row in mine], marker=marker, color="#1f3b99",
                  label=f"discrete, k={goals}")
        left.plot(rooms, [row["smooth_ms"] for row in mine], marker=marker, color="#2a9d8f", linestyle="--",
                  label=f"+ convex restriction, k={goals}")
        solved = [row for row in mine if row["gcs_ms"] is not None]
        if solved:
            left.plot([row["rooms"] for row in solved], [row["gcs_ms"] for row in solved], marker=marker,
                      color="#b00020", linestyle=":", label=f"full GCS, k={goals}")
    left.axhline(100.0, color="grey", linewidth=0.8)
    left.set(xscale="log", yscale="log", xlabel="regions (grid cells)", ylabel="planning time, ms (median)",
             title="Planning time")
    left.legend(fontsize=6, ncol=2)
    labels, polyline, smooth, bound = [], [], [], []
    for row in rows:
        if row["bound_m"] is not None:
            labels.append(f"{row['rooms']}/k{row['goals']}")
            polyline.append(row["polyline_m"])
            smooth.append(row["smooth_m"])
            bound.append(row["bound_m"])
    xs = range(len(labels))
    right.bar([x - 0.27 for x in xs], polyline, width=0.27, label="door-midpoint polyline", color="#999999")
    right.bar(list(xs), smooth, width=0.27, label="convex restriction (ours)", color="#2a9d8f")
    right.bar([x + 0.27 for x in xs], bound, width=0.27, label="GCS lower bound", color="#b00020")
    right.set_xticks(list(xs), labels, rotation=45, fontsize=7)
    right.set(ylabel="path length, m", title="Path cost where GCS runs (rooms/goals)")
    right.legend(fontsize=7)
    fig.tight_layout()
    output.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(output, dpi=120)
    plt.close(fig)


if __name__ == "__main__":
    main()
