"""Training the mission-pattern model (mission_model.py) on the wordings of data/pattern_wordings.jsonl, cached.

The shipped model learns every wording whose split is not "test" (those are scored by benchmarks/patterns.py
and never learned), each rendered `PER_WORDING` times with different list lengths and counts, and, as the
class "other", the project's instructions that state several constraints at once ("visit ph0, but never
enter ph1"), which the grammar reads. The cache file's
name hashes the wordings, the code that renders and learns them and whether the MiniLM embedding is used, so
a change to any of them trains once (about 20 s; the first MiniLM training embeds ~6,000 sentences, a minute).
"""

from __future__ import annotations

from collections.abc import Iterable
from functools import lru_cache
from pathlib import Path

from clarinav.language.translate.mission_model import OTHER, MissionModel, label
from clarinav.language.translate.wordings import WORDINGS_FILE, Wording, load_wordings, rendered_examples

MODEL_VERSION = "mission-1"
PER_WORDING = 3
# What the training examples are made by: the text layer cuts the words, grounding lifts the project's
# instructions into the combination sentences, ltl/patterns.py builds the labels' formulas.
CODE_PACKAGES = ("language/text", "language/translate", "language/grounding", "ltl")


def train_mission_model(wordings: Iterable[Wording], embeddings: bool, seed: int = 0,
                        combinations: Iterable[str] = (), **options: object) -> MissionModel:
    """A model fitted on renderings of `wordings` (those whose places come in mention order or its reverse)
    and on `combinations`, lifted sentences that state no single pattern (class `OTHER`); `options` go to
    `MissionModel` (`factored`, `cues`, `C`)."""
    pairs = [(r.lifted, label(r.pattern, r.order)) for r in rendered_examples(wordings, PER_WORDING, seed)]
    pairs = [(text, gold) for text, gold in pairs if gold is not None] + [(text, OTHER) for text in combinations]
    model = MissionModel(embeddings=embeddings, seed=seed, **options)  # type: ignore[arg-type]
    return model.fit([t for t, _ in pairs], [g for _, g in pairs])


def combination_sentences() -> list[str]:
    """The project's instructions (data/instructions.jsonl) whose formula is no single pattern over their
    places in either order of mention ("go to ph0, then ph1, and avoid ph2"): what the model must leave to the
    grammar. Compared as Spot formulas, which are equal when they differ only in the order of & and |."""
    import spot

    from clarinav.language.translate.corpus import project_examples
    from clarinav.language.translate.training import lifted_examples
    from clarinav.ltl import Atom, patterns, to_spot

    sentences = []
    for example in lifted_examples(project_examples()):
        places = [Atom(f"p{i}") for i in range(len(example.lifted.slots))]
        if not places or not all(atom.startswith("p") for atom in example.template.atoms()):
            continue
        gold = spot.formula(to_spot(example.template))
        single = False
        for name, pattern in patterns.PATTERNS.items():
            for order in (places, places[::-1]):
                if pattern.kind == "pair" and len(order) != 2 or pattern.kind == "count":
                    continue
                if spot.formula(to_spot(patterns.build(name, order))) == gold:
                    single = True
        if not single:
            sentences.append(example.lifted.lifted)
    return sorted(set(sentences))


def uses_embeddings() -> bool:
    from clarinav.language.embedders import default_embedder

    return default_embedder() == "minilm"


def default_mission_model_path() -> Path:
    from clarinav.language.embedders import cache_dir
    from clarinav.resources import data_file, source_digest

    digest = source_digest(CODE_PACKAGES)
    digest.update(f"{MODEL_VERSION}:{uses_embeddings()}\n".encode())
    digest.update(data_file(WORDINGS_FILE).read_bytes())
    digest.update(data_file("instructions.jsonl").read_bytes())
    return cache_dir() / "models" / f"mission-{digest.hexdigest()[:16]}.pkl"


@lru_cache(maxsize=1)
def default_mission_model(progress: bool = True) -> MissionModel:
    """The model trained on the shipped wordings, loaded from the user cache when it is there."""
    from clarinav.language.model_cache import load_or_train

    def fitted() -> MissionModel:
        wordings = [w for w in load_wordings() if w.split != "test"]
        return train_mission_model(wordings, embeddings=uses_embeddings(), combinations=combination_sentences())

    return load_or_train(default_mission_model_path(), fitted, name="mission-pattern model",
                         duration="about half a minute", progress=progress)
