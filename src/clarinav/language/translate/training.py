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
    source_files,
)
from clarinav.language.translate.model import TemplateModel

MODEL_VERSION = "templates-7"


def lifted_examples(examples: Iterable[Example], progress: str | None = None) -> list[LiftedExample]:
    """Ground and lift each example (the slow part of training); `progress` labels a bar on stderr."""
    if progress is not None:
        import sys

        from tqdm import tqdm

        examples = tqdm(list(examples), desc=progress, unit="sentence", file=sys.stderr)
    return [lifted for lifted in map(lift_example, examples) if lifted is not None]


def train(examples: Sequence[LiftedExample], corrected: bool = True, seed: int = 0) -> TemplateModel:
    from clarinav.language.translate.parser import construction, parse_lifted

    templates = [corrected_template(e.template) if corrected else e.template for e in examples]
    lifted = [e.lifted.lifted for e in examples]
    model = TemplateModel(seed=seed).fit(lifted, templates)
    model.conventions.learn([e.example.world for e in examples], [construction(text) for text in lifted],
                            [parse_lifted(text).formula for text in lifted], templates)
    return model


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

    digest = hashlib.sha256(MODEL_VERSION.encode())
    for source in source_files():
        digest.update(f"{source.name}\n".encode() + source.read_bytes())
    path = Path(user_cache_dir("clarinav")) / f"translation-{digest.hexdigest()[:16]}.pkl"
    if path.is_file():
        with path.open("rb") as handle:
            return pickle.load(handle)
    examples = available_examples()
    if not examples:
        raise RuntimeError("no training sentences: data/instructions.jsonl and the public sets are missing")
    model = train(lifted_examples(examples, progress="training the translation model (once per data change)"))
    path.parent.mkdir(parents=True, exist_ok=True)
    temporary = path.with_suffix(".tmp")
    with temporary.open("wb") as handle:
        pickle.dump(model, handle)
    temporary.replace(path)
    return model
