"""Training the template model: lifted public sets and project instructions, cached per training data.

The shipped model learns from the labels with the documented Drone noise corrected (corpus.corrected_template),
so "go to a while avoiding b" means G !b; the evaluation can also train on the raw labels to score the way
published results do.
"""

from __future__ import annotations

import hashlib
import pickle
from collections.abc import Iterable, Sequence
from functools import lru_cache
from pathlib import Path

from clarinav.language.translate.corpus import (
    PUBLIC_SETS,
    Example,
    LiftedExample,
    corrected_template,
    lift_example,
    project_examples,
    public_available,
    public_examples,
)
from clarinav.language.translate.model import TemplateModel

MODEL_VERSION = "templates-2"


def lifted_examples(examples: Iterable[Example]) -> list[LiftedExample]:
    return [lifted for lifted in map(lift_example, examples) if lifted is not None]


def train(examples: Sequence[LiftedExample], corrected: bool = True, seed: int = 0) -> TemplateModel:
    templates = [corrected_template(e.template) if corrected else e.template for e in examples]
    return TemplateModel(seed=seed).fit([e.lifted.lifted for e in examples], templates)


def available_examples() -> list[Example]:
    examples = project_examples()
    for name in PUBLIC_SETS:
        if public_available(name):
            examples.extend(public_examples(name))
    return examples


@lru_cache(maxsize=1)
def default_model() -> TemplateModel:
    """The model trained on every labelled sentence available, loaded from the user cache when it exists."""
    from platformdirs import user_cache_dir

    examples = available_examples()
    if not examples:
        raise RuntimeError("no training sentences: data/instructions.jsonl and the public sets are missing")
    digest = hashlib.sha256(MODEL_VERSION.encode())
    for example in examples:
        digest.update(f"{example.world}\t{example.text}\t{example.gold}\n".encode())
    path = Path(user_cache_dir("clarinav")) / f"translation-{digest.hexdigest()[:16]}.pkl"
    if path.is_file():
        with path.open("rb") as handle:
            return pickle.load(handle)
    model = train(lifted_examples(examples))
    path.parent.mkdir(parents=True, exist_ok=True)
    temporary = path.with_suffix(".tmp")
    with temporary.open("wb") as handle:
        pickle.dump(model, handle)
    temporary.replace(path)
    return model
