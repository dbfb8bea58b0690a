"""Importing Nav2 maps: import time, load time of the imported world, cold `clarinav plan` on it.

For each map with a labels file in worlds/nav2 (the shared Nav2 maps, and the small drawn flat shipped in
worlds/nav2): the median over repeats of `import_map` (in this process), of `load_world` on the written
file (in this process), and of a cold `clarinav plan` (a fresh process, wall clock, so start-up and imports
count); the world cache, if the loader has one, is pointed at an empty directory for every load and every
plan, so each parses and validates the file. The baseline is reading the map alone (`load_map`, map_server's pixel rules), which
every import must do; the ratio says what the place segmentation and decomposition add. Targets (issue 11):
warehouse import <= 5 s, load <= 0.5 s, cold plan <= 3 s.

    .venv/bin/python benchmarks/nav2_import.py [--maps ../shared/maps] [--repeats 5]
"""

from __future__ import annotations

import argparse
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from recording import record

from clarinav.world import load_world
from clarinav.world.importer import import_map, world_yaml
from clarinav.world.occupancy import load_map

REPO = Path(__file__).resolve().parents[1]
LABELS = REPO / "worlds" / "nav2"
FORMULAS = {
    "flat": "F (kitchen & F bedroom) & G !bathroom",
    "depot": "F (charging_corner & F loading_bay)",
    "warehouse": "F (charging_area & F shipping_area)",
    "tb3_sandbox": "F (east_end & F north_side)",
}


def median_seconds(action, repeats: int) -> tuple[float, float]:
    """Median wall-clock and median CPU seconds (this process) of `action`."""
    walls, cpus = [], []
    for _ in range(repeats):
        began, cpu = time.perf_counter(), time.process_time()
        action()
        walls.append(time.perf_counter() - began)
        cpus.append(time.process_time() - cpu)
    return statistics.median(walls), statistics.median(cpus)


def child_cpu() -> float:
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


def cold_plan(world: Path, formula: str, cache: Path) -> tuple[float, float]:
    """Wall and CPU seconds of one fresh `clarinav plan` process (its world cache empty)."""
    env = {**os.environ, "CLARINAV_CACHE_DIR": str(cache)}
    began, cpu = time.perf_counter(), child_cpu()
    subprocess.run([sys.executable, "-m", "clarinav.cli.main", "plan", "-w", str(world), "--ltl", formula],
                   check=True, capture_output=True, env=env)
    return time.perf_counter() - began, child_cpu() - cpu


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--maps", default=str(REPO / ".." / "shared" / "maps"), help="directory of Nav2 maps")
    parser.add_argument("--repeats", type=int, default=5)
    args = parser.parse_args()
    maps = {"flat": LABELS / "flat.yaml"}
    for name in ("depot", "warehouse", "tb3_sandbox"):
        if (Path(args.maps) / f"{name}.yaml").exists():
            maps[name] = Path(args.maps) / f"{name}.yaml"
    print(f"load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores; medians of {args.repeats}; "
          "wall / CPU seconds")
    print(f"{'map':<12} {'cells':>11} {'parts':>6} {'read map':>9} {'import':>13} {'x read':>7} "
          f"{'load':>13} {'cold plan':>13}")
    with tempfile.TemporaryDirectory() as tmp:
        baseline = [cold_plan(REPO / "worlds" / "house.yaml", "F kitchen", Path(tmp) / f"house-{k}")
                    for k in range(args.repeats)]
        wall, cpu = (statistics.median(v) for v in zip(*baseline, strict=True))
        print(f"{'house.yaml':<12} {'(baseline)':>11} {10:>6} {'':>9} {'':>13} {'':>7} {'':>13} "
              f"{wall:>6.2f}/{cpu:<5.2f}")
        record("nav2_import.house.plan.wall_s", wall, "s", "cold clarinav plan on worlds/house.yaml, wall",
               runs=args.repeats, state="cold")
        record("nav2_import.house.plan.cpu_s", cpu, "s", "cold clarinav plan on worlds/house.yaml, CPU",
               runs=args.repeats, state="cold")
        for name, map_path in maps.items():
            keepout = map_path.with_name(f"{name}_keepout.yaml")
            keepout_path = keepout if keepout.exists() else None
            labels = LABELS / f"{name}.labels.yaml"
            out = Path(tmp) / f"{name}.yaml"
            grid = load_map(map_path)
            read, _ = median_seconds(lambda: load_map(map_path), args.repeats)
            imported = {}

            def run_import() -> None:
                imported["world"] = import_map(map_path, labels, keepout_path=keepout_path, out_path=out)

            seconds, import_cpu = median_seconds(run_import, args.repeats)
            out.write_text(world_yaml(imported["world"].data), encoding="utf-8")
            counter = iter(range(10_000))

            def run_load() -> None:
                os.environ["CLARINAV_CACHE_DIR"] = str(Path(tmp) / f"cache-{name}-{next(counter)}")
                imported["loaded"] = load_world(out)

            load, load_cpu = median_seconds(run_load, args.repeats)
            plans = [cold_plan(out, FORMULAS[name], Path(tmp) / f"plan-{name}-{k}") for k in range(args.repeats)]
            wall, cpu = (statistics.median(v) for v in zip(*plans, strict=True))
            print(f"{name:<12} {grid.width:>5}x{grid.height:<5} {len(imported['loaded'].regions):>6} {read:>8.2f}s "
                  f"{seconds:>6.2f}/{import_cpu:<5.2f} {seconds / read:>6.0f}x {load:>6.2f}/{load_cpu:<5.2f} "
                  f"{wall:>6.2f}/{cpu:<5.2f}")
            figures = {"import": (seconds, import_cpu), "load": (load, load_cpu), "plan": (wall, cpu)}
            for phase, (phase_wall, phase_cpu) in figures.items():
                for clock, value in (("wall", phase_wall), ("cpu", phase_cpu)):
                    record(f"nav2_import.{name}.{phase}.{clock}_s", value, "s", f"{phase} of the {name} map, {clock}",
                           runs=args.repeats, state="cold" if phase == "plan" else None)


if __name__ == "__main__":
    main()
