"""Training the template model: lifted public sets and project instructions, cached per training data.

The shipped model learns from the labels with the documented Drone noise corrected (corpus.corrected_template),
so "go to a while avoiding b" means G !b; the evaluation can also train on the raw labels to score the way
published results do.
"""

from __future__ import annotations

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

MODEL_VERSION = "templates-9"  # 9: fitted attributes end in an underscore (scikit-learn contract)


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
    model.conventions_.learn([e.example.world for e in examples], [construction(text) for text in lifted],
                             [parse_lifted(text).formula for text in lifted], templates)
    return model


def available_examples() -> list[Example]:
    examples = project_examples()
    for name in PUBLIC_SETS:
        if public_available(name):
            examples.extend(public_examples(name))
    return examples


CODE_PACKAGES = ("language/text", "language/translate", "language/grounding", "ltl", "world", "datasets")


def default_model_path() -> Path:
    """Where the default model is cached: the name hashes the model version, the training files (sentences,
    labels, maps) and the code that lifts and learns them (clarinav.resources.source_digest), so a change to
    any of them trains once and a stale model is never loaded."""
    from clarinav.language.embedders import cache_dir
    from clarinav.resources import source_digest

    digest = source_digest(CODE_PACKAGES)
    digest.update(MODEL_VERSION.encode())
    for source in source_files():
        digest.update(f"{source.name}\n".encode() + source.read_bytes())
    return cache_dir() / "models" / f"translation-{digest.hexdigest()[:16]}.pkl"


@lru_cache(maxsize=1)
def default_model(progress: bool = True) -> TemplateModel:
    """The model trained on every labelled sentence available, loaded from the user cache when it exists."""
    from clarinav.language.model_cache import load_or_train

    def fitted() -> TemplateModel:
        examples = available_examples()
        if not examples:
            raise RuntimeError("no training sentences: data/instructions.jsonl and the public sets are missing")
        return train(lifted_examples(examples, progress="lifting the training sentences" if progress else None))

    return load_or_train(default_model_path(), fitted, name="translation model", duration="about half a minute",
                         progress=progress)
