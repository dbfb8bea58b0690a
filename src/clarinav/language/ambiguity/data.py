"""Training and evaluation data for ambiguity detection, and the fingerprint that keys the model cache.

Labelled examples come from data/instructions.jsonl (via `clarinav.datasets.load_instructions`), each on
one map of worlds/. The public NL-to-LTL sets (CleanUp, Drone) are clear by construction and have no map
here, so they only add clear sentences to the text classifier's training data, as the paper did.
"""

from __future__ import annotations

import hashlib
import json
import random
from collections.abc import Iterable
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path
from typing import Any

from clarinav.errors import InputError
from clarinav.world import World, load_world

LABELS = ("ambiguous", "clear", "preference")
PUBLIC_CLEAR_PER_SET = 300
CODE_PACKAGES = ("language/text", "language/grounding", "language/ambiguity", "language/embedders")


@dataclass(frozen=True)
class Example:
    """One labelled instruction on one map; `group` ties paraphrases together for grouped splits."""

    text: str
    world: str
    label: str
    group: str

    @property
    def ambiguous(self) -> bool:
        return self.label == "ambiguous"

    @property
    def preference(self) -> bool:
        return self.label == "preference"


def _field(record: Any, name: str) -> Any:
    return record[name] if isinstance(record, dict) else getattr(record, name)


def examples_from_records(records: Iterable[Any]) -> list[Example]:
    """Examples from instruction records (schema objects or decoded JSON objects)."""
    examples = []
    for record in records:
        label = str(_field(record, "label"))
        if label not in LABELS:
            raise InputError(f"unknown label '{label}' (expected one of {', '.join(LABELS)})")
        examples.append(Example(str(_field(record, "text")), str(_field(record, "world")), label,
                                str(_field(record, "group"))))
    return examples


def load_examples() -> list[Example]:
    """The project's labelled instructions (data/instructions.jsonl)."""
    from clarinav.datasets import load_instructions

    return examples_from_records(load_instructions())


def public_clear_texts(per_set: int = PUBLIC_CLEAR_PER_SET, seed: int = 0) -> list[str]:
    """A seeded sample of distinct commands from each public dataset; empty when they are not available."""
    from clarinav import datasets

    texts: list[str] = []
    for loader in (datasets.load_cleanup, datasets.load_drone):
        try:
            pairs = loader()
        except (OSError, InputError):
            continue
        distinct = sorted({" ".join(english.split()) for english, _ in pairs if english.strip()})
        texts.extend(random.Random(seed).sample(distinct, min(per_set, len(distinct))))
    return texts


def worlds_dir() -> Path:
    """The example worlds (clarinav.resources), where an example's `world` stem names a map."""
    from clarinav.resources import worlds_dir as example_worlds_dir

    return example_worlds_dir()


@lru_cache(maxsize=64)
def world_named(stem: str) -> World:
    path = worlds_dir() / f"{stem}.yaml"
    if not path.is_file():
        raise InputError(f"example refers to world '{stem}', but {path} does not exist")
    return load_world(path)


def _code_digest() -> str:
    """A hash of the grounding, embedding and ambiguity code: changing any of them retrains the model."""
    from clarinav.resources import source_digest

    return source_digest(CODE_PACKAGES).hexdigest()


def fingerprint(embedder: str, settings: dict[str, Any]) -> str:
    """Key of the default model: bytes of the data files and maps, the embedder, the settings and the code.

    Files are hashed rather than parsed so that a cache hit costs milliseconds, not a full data load.
    """
    from clarinav.datasets import DEFAULT_INSTRUCTIONS, SET_FOLDERS, set_files

    digest = hashlib.sha256(json.dumps({"embedder": embedder, "settings": settings, "code": _code_digest(),
                                        "public_per_set": PUBLIC_CLEAR_PER_SET}, sort_keys=True).encode())
    public = [set_files(name)[0] for name in SET_FOLDERS]
    for path in [Path(DEFAULT_INSTRUCTIONS), *public, *sorted(worlds_dir().glob("*.yaml"))]:
        digest.update(str(path.name).encode())
        digest.update(path.read_bytes() if path.is_file() else b"missing")
    return digest.hexdigest()[:24]
