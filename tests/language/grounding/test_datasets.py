"""Grounding the public NL-to-LTL corpora: the regions named in each command are the formula's atoms.

The corpora live outside the repository (../shared/datasets); the tests skip without them. Both contain
label noise ("the pink room" labelled as the red room; augmentation typos such as "twond floor"), so the
bar is a rate, not every line.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from clarinav.language import ground
from clarinav.world import world_from_dict

DATASETS = Path(__file__).resolve().parents[4] / "shared" / "datasets"
SETTLED = ("resolved", "any", "collective")


def row_world(ids: list[str]):
    regions = [
        {"id": rid, "name": rid.replace("_", " "), "shape": {"box": [[4 * i, 4], [4 * i + 4, 8]]}}
        for i, rid in enumerate(ids)
    ]
    regions.append({"id": "hall", "name": "hall", "kind": "free", "shape": {"box": [[0, 0], [4 * len(ids), 4]]}})
    return world_from_dict(
        {
            "name": "corpus",
            "bounds": [[0, 0], [4 * len(ids), 8]],
            "start": "hall",
            "regions": regions,
            "connections": [["hall", rid] for rid in ids],
        }
    )


def agreement(eng: Path, ltl: Path, world, atoms: dict[str, str], skip: set[str]) -> float:
    commands = eng.read_text(encoding="latin-1").splitlines()
    formulas = ltl.read_text(encoding="latin-1").splitlines()
    agree = total = 0
    for command, formula in zip(commands, formulas):
        symbols = formula.replace("(", " ").replace(")", " ").split()
        if skip & set(symbols):
            continue
        gold = {atoms[s] for s in symbols if s in atoms}
        mentions = ground(command, world).mentions
        found = {r for m in mentions if m.status in SETTLED for r in m.candidates}
        total += 1
        agree += found == gold and all(m.status in SETTLED for m in mentions)
    return agree / total


@pytest.mark.skipif(not (DATASETS / "cleanup_gopalan2018").is_dir(), reason="CleanUp corpus not present")
def test_cleanup_commands_name_their_formula_atoms():
    colours = ["blue", "green", "red", "yellow"]
    world = row_world([f"{c}_room" for c in colours])
    atoms = {"B": "blue_room", "C": "green_room", "R": "red_room", "Y": "yellow_room"}
    folder = DATASETS / "cleanup_gopalan2018"
    assert agreement(folder / "eng.txt", folder / "ltl.txt", world, atoms, {"X", "Z"}) >= 0.85


@pytest.mark.skipif(not (DATASETS / "drone_oh2019").is_dir(), reason="Drone corpus not present")
def test_drone_commands_name_their_formula_atoms():
    ids = [f"{c}_room" for c in ("blue", "green", "orange", "purple", "red", "yellow")]
    ids += [f"{o}_floor" for o in ("first", "second", "third")] + [f"landmark_{i}" for i in (1, 2, 3)]
    folder = DATASETS / "drone_oh2019"
    assert agreement(folder / "eng.txt", folder / "ltl.txt", row_world(ids), {i: i for i in ids}, set()) >= 0.85
