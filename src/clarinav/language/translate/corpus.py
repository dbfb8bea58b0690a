"""Training and evaluation sentences: the public CleanUp and Drone sets, and the project's own instructions.

Every file is read through `clarinav.datasets`, the one data layer: the public sets where `datasets_root`
finds them (CLARINAV_DATASETS, ``../shared/datasets``, or the user cache `clarinav data fetch` fills), line
by line as `read_pairs` aligns them, and data/instructions.jsonl validated by `load_instructions`. Each
dataset's atoms are the region ids of its map in worlds/, so its sentences are grounded and lifted like any
other instruction.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

from clarinav.datasets import DEFAULT_INSTRUCTIONS, load_cleanup, load_drone, load_instructions, set_files
from clarinav.errors import ClarinavError
from clarinav.language.translate.lifting import LiftedInstruction, Slot, lift_instruction, object_variants
from clarinav.ltl import Always, And, Atom, Eventually, Formula, Not, parse, rename_atoms
from clarinav.resources import worlds_dir
from clarinav.world import World, load_world

WORLDS = worlds_dir()
CLEANUP_ATOMS = {"B": "blue_room", "C": "green_room", "R": "red_room", "Y": "yellow_room",
                 "X": "chair_alcove_east", "Z": "chair_alcove_north"}
PUBLIC_SETS = ("cleanup", "drone")
RETURNING = re.compile(r"\b(?:back|return\w*|home|start\w*)\b")


@dataclass(frozen=True)
class Example:
    """One labelled sentence on one map; `group` ties together copies of one command (for grouped folds)."""

    text: str
    gold: Formula
    world: str
    group: str


@dataclass(frozen=True)
class LiftedExample:
    example: Example
    lifted: LiftedInstruction
    template: Formula  # the gold formula over the lifted atoms


def public_available(name: str) -> bool:
    """True when the public set `name` ('cleanup' or 'drone') is where `clarinav.datasets` looks for it."""
    return all(path.is_file() for path in set_files(name))


def source_files() -> list[Path]:
    """Every file the training sentences and their lifting come from (sentences, labels, maps), so a cache
    keyed by their bytes is rebuilt exactly when the data change."""
    files = [DEFAULT_INSTRUCTIONS, *sorted(WORLDS.glob("*.yaml"))]
    for name in PUBLIC_SETS:
        files += set_files(name)
    return [path for path in files if path.is_file()]


@lru_cache(maxsize=4)
def world_named(name: str) -> World:
    return load_world(WORLDS / f"{name}.yaml")


def public_examples(name: str) -> list[Example]:
    """The public set `name` ('cleanup' or 'drone') as examples on worlds/<name>.yaml."""
    if name == "cleanup":
        return [Example(text=pair.english, gold=parse(pair.formula, syntax="cleanup", atoms=CLEANUP_ATOMS),
                        world=name, group=f"{name}:{index}") for index, pair in enumerate(load_cleanup())]
    return [Example(text=pair.english, gold=parse(pair.formula, syntax="drone"), world=name, group=f"{name}:{index}")
            for index, pair in enumerate(load_drone())]


def project_examples(path: Path | None = None) -> list[Example]:
    """Labelled records of data/instructions.jsonl (those with an `ltl` field on a map in worlds/)."""
    path = path or DEFAULT_INSTRUCTIONS
    if not path.is_file():
        return []
    return [Example(text=record.text, gold=parse(record.ltl), world=record.world, group=f"project:{record.group}")
            for record in load_instructions(path)
            if record.ltl and record.world and (WORLDS / f"{record.world}.yaml").is_file()]


def lift_example(example: Example) -> LiftedExample | None:
    """The example with its gold formula over placeholders (words naming no region of the map kept as
    scenery, as the dataset evaluations translate them), or None when no place grounds
    or its formula names a region the sentence does not mention."""
    world = world_named(example.world)
    try:
        lifted = lift_instruction(example.text, world, skip_unknown=True)
    except ClarinavError:
        return None
    mapping = _lifting_map(example.gold.atoms(), lifted.slots, world, RETURNING.search(example.text.lower()))
    if mapping is None:
        return None
    return LiftedExample(example=example, lifted=lifted, template=rename_atoms(example.gold, mapping))


def _lifting_map(atoms: frozenset[str], slots: tuple[Slot, ...], world: World,
                 returning: object) -> dict[str, str] | None:
    """Gold atom -> lifted atom; an unmentioned start region is `home` only when the sentence says to return."""
    mapping: dict[str, str] = {}
    for atom in atoms:
        lifted = next((f"p{i}" for i, s in enumerate(slots) if s.mode == "one" and s.ids[0] == atom), None)
        if lifted is None:
            lifted = next((f"w{i}" for i, s in enumerate(slots)
                           if s.mode == "one" and object_variants(s.ids[0], world) == [atom]), None)
        if lifted is None and returning and atom == world.start_region:
            lifted = "home"
        if lifted is None:
            return None
        mapping[atom] = lifted
    return mapping


def corrected_template(formula: Formula) -> Formula:
    """The documented label-noise fix: Drone labels "go to a while avoiding b" as F(a & !b), which under
    one-region-at-a-time semantics only says F a; the sentence means F a & G !b."""
    if (isinstance(formula, Eventually) and isinstance(formula.arg, And) and len(formula.arg.args) == 2
            and isinstance(formula.arg.args[0], Atom) and isinstance(formula.arg.args[1], Not)
            and isinstance(formula.arg.args[1].arg, Atom)):
        visit, avoided = formula.arg.args[0], formula.arg.args[1].arg
        return And(Eventually(visit), Always(Not(avoided)))
    return formula
