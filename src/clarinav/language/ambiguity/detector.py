"""The map-aware ambiguity detector: the paper's embedding classifier, stacked with what the map says.

The text model (sentence embedding + calibrated random forest, as in the paper) judges how an
instruction is phrased; the grounding judges it against this map (a phrase with several candidate
regions, or none). A small logistic model, trained on out-of-fold text probabilities so it learns how far
to trust each, joins them into the final `ambiguity` in [0, 1]. Preference-dependent instructions are
not ambiguous but incomplete; a second stack of the same shape gives `needs_preference`.

Fitted models are stored in the user cache as NumPy arrays (see `compiled`), so answering needs neither
scikit-learn nor retraining; the cache key covers data, maps, embedder, settings and code.
"""

from __future__ import annotations

import pickle
import sys
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from clarinav.files import write_pickle
from clarinav.language.ambiguity.compiled import CompiledForest, CompiledLogistic
from clarinav.language.ambiguity.features import (
    FEATURE_NAMES,
    Span,
    grounding_features,
    preference_key,
    uncertain_spans,
)
from clarinav.language.ambiguity.inputs import clean_instruction, looks_english, map_words
from clarinav.language.embedders import Embedder, cache_dir, default_embedder, get_embedder
from clarinav.world import World

if TYPE_CHECKING:
    from clarinav.language.grounding import Grounding

Grounder = Callable[[str, World], "Grounding"]
TextModel = CompiledForest | CompiledLogistic
TEXT_MODELS = ("logistic", "forest")
TEXT_LOGISTIC_C = 4.0
FORMAT_VERSION = 1
MIN_PREFERENCE_EXAMPLES = 6
PREFERENCE_COLUMNS = tuple(FEATURE_NAMES.index(name)
                           for name in ("preference_mentions", "grounding_needs_preference"))
NOT_ENGLISH = "this does not look like English; clarinav understands English instructions only"


def default_grounder() -> Grounder:
    from clarinav.language import ground

    return ground


def _logit(p: np.ndarray) -> np.ndarray:
    """Log-odds of a forest vote share, clipped to +-4.6 so a unanimous vote cannot swamp the map evidence."""
    p = np.clip(np.asarray(p, dtype=np.float64), 0.01, 0.99)
    return np.log(p / (1 - p))


@dataclass(frozen=True)
class Analysis:
    """The verdict on one instruction on one map."""

    text: str
    ambiguous: bool
    ambiguity: float
    spans: tuple[Span, ...]
    needs_preference: bool
    preference_key: str | None
    text_ambiguity: float  # the text model's forest vote share for "ambiguous" (not calibrated)
    warnings: tuple[str, ...] = field(default=())

    def to_json(self) -> dict[str, Any]:
        return {"text": self.text, "ambiguous": self.ambiguous, "ambiguity": round(self.ambiguity, 4),
                "spans": [span.to_json() for span in self.spans], "needs_preference": self.needs_preference,
                "preference_key": self.preference_key}


@dataclass
class _Stack:
    """Text model + logistic stacker for one yes/no question (ambiguous? needs a preference?).

    `preference_unless_flagged`: the stacker reads the preference features only where the map flags no phrase
    (see `stack_inputs`); set for the ambiguity question.
    """

    text_model: TextModel
    stacker: CompiledLogistic
    preference_unless_flagged: bool = False

    def predict(self, embeddings: np.ndarray, features: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        text = self.text_model.predict_positive(embeddings)
        inputs = stack_inputs(text, features, self.preference_unless_flagged)
        return text, self.stacker.predict_positive(inputs)


def stack_inputs(text_probability: np.ndarray, features: np.ndarray,
                 preference_unless_flagged: bool = False) -> np.ndarray:
    """The stacker's inputs: text log-odds, map features, and the log-odds split by the map's verdict.

    The split lets the stacker trust the text model differently when the map already flags a phrase
    than when it found every phrase (or none) on the map. With `preference_unless_flagged` the preference
    features are zero where the map flags a phrase: a phrase about a preference ("the room I like the most")
    says nothing about whether another phrase fits several regions. The labels are exclusive (an instruction
    is ambiguous, clear or a preference), so the data never shows both and a stacker given the raw counts
    weighs a preference against a flagged phrase by chance (the docs example "Go to the meeting room, then to
    the room I like the most" moved from 0.60 to 0.42 when 38 unrelated training rows changed).
    """
    text = _logit(text_probability)
    flagged = features[:, FEATURE_NAMES.index("grounding_ambiguous")]
    if preference_unless_flagged:
        features = features.copy()
        features[:, list(PREFERENCE_COLUMNS)] *= (1.0 - flagged)[:, None]
    return np.column_stack([text, features, text * flagged])


class AmbiguityDetector:
    """Decides whether an instruction is ambiguous on a map, and whether it hinges on a personal preference."""

    def __init__(self, embedder: Embedder | str = "minilm", grounder: Grounder | None = None,
                 text_model: str = "logistic", n_estimators: int = 100, inner_folds: int = 3,
                 random_state: int = 0, learn_preference: bool = True) -> None:
        if text_model not in TEXT_MODELS:
            raise ValueError(f"text_model must be one of {', '.join(TEXT_MODELS)}, not {text_model!r}")
        self.embedder_spec = embedder if isinstance(embedder, str) else embedder.name
        self._embedder = None if isinstance(embedder, str) else embedder
        self._named_embedder = isinstance(embedder, str)
        self._grounder = grounder
        self.text_model = text_model
        self.n_estimators = n_estimators
        self.inner_folds = inner_folds
        self.random_state = random_state
        self.learn_preference = learn_preference
        self.ambiguity_stack_: _Stack | None = None
        self.preference_stack_: _Stack | None = None

    @property
    def embedder(self) -> Embedder:
        if self._embedder is None:
            self._embedder = get_embedder(self.embedder_spec)
        return self._embedder

    @property
    def grounder(self) -> Grounder:
        if self._grounder is None:
            self._grounder = default_grounder()
        return self._grounder

    def settings(self) -> dict[str, Any]:
        return {"text_model": self.text_model, "n_estimators": self.n_estimators, "inner_folds": self.inner_folds,
                "random_state": self.random_state, "learn_preference": self.learn_preference,
                "format": FORMAT_VERSION}

    def with_embedder(self, embedder: Embedder) -> AmbiguityDetector:
        """A copy of this fitted detector that embeds with `embedder` (same model, e.g. without the cache)."""
        copy = AmbiguityDetector(embedder, self._grounder, **{k: v for k, v in self.settings().items()
                                                              if k != "format"})
        copy.ambiguity_stack_, copy.preference_stack_ = self.ambiguity_stack_, self.preference_stack_
        return copy

    # ---- training -------------------------------------------------------------------------------------
    def fit(self, texts: Sequence[str], worlds: Sequence[World], labels: Sequence[str], groups: Sequence[str],
            extra_clear: Sequence[str] = (), progress: bool = False) -> AmbiguityDetector:
        """Train on labelled instructions (label "ambiguous", "clear" or "preference") and their maps.

        `extra_clear` are clear sentences without a map (public datasets); they train the text models only.
        """
        from tqdm import tqdm

        texts, labels, groups = list(texts), np.asarray(labels), np.asarray(groups, dtype=object)
        extra = list(extra_clear)
        steps = tqdm(total=5, desc="training ambiguity detector", file=sys.stderr, disable=not progress,
                     leave=False)
        steps.set_postfix_str("grounding")
        features = np.stack([grounding_features(self.grounder(t, w)) for t, w in zip(texts, worlds)])
        steps.update()
        steps.set_postfix_str("embedding")
        if hasattr(self.embedder, "fit"):
            self.embedder.fit(texts + extra)
        embeddings = self.embedder.embed(texts + extra)
        steps.update()
        steps.set_postfix_str("ambiguity model")
        self.ambiguity_stack_ = self._fit_stack(embeddings, features, labels == "ambiguous", groups, len(extra),
                                                preference_unless_flagged=True)
        steps.update()
        steps.set_postfix_str("preference model")
        enough = int((labels == "preference").sum()) >= MIN_PREFERENCE_EXAMPLES
        self.preference_stack_ = None
        if self.learn_preference and enough:
            self.preference_stack_ = self._fit_stack(embeddings, features, labels == "preference", groups,
                                                    len(extra))
        steps.update(2)
        steps.close()
        return self

    def _fit_stack(self, embeddings: np.ndarray, features: np.ndarray, target: np.ndarray, groups: np.ndarray,
                   n_extra: int, preference_unless_flagged: bool = False) -> _Stack:
        """Out-of-fold text scores (grouped folds) train the stacker; the text model is then refit on everything.

        The text model's raw score is used, not a calibrated probability: the stacker is the calibration,
        and it sees scores of models trained on most of the data both in training and in use.
        """
        from sklearn.linear_model import LogisticRegression
        from sklearn.model_selection import StratifiedGroupKFold

        n = len(target)
        y_all = np.concatenate([target, np.zeros(n_extra, dtype=bool)]).astype(int)
        extra_rows = np.arange(n, n + n_extra)

        out_of_fold = np.zeros(n)
        splitter = StratifiedGroupKFold(self.inner_folds, shuffle=True, random_state=self.random_state)
        for train, test in splitter.split(np.zeros(n), target, groups):
            model = self._fit_text_model(embeddings, y_all, np.concatenate([train, extra_rows]))
            out_of_fold[test] = model.predict_positive(embeddings[test])
        final = self._fit_text_model(embeddings, y_all, np.arange(n + n_extra))
        inputs = stack_inputs(out_of_fold, features, preference_unless_flagged)
        mean = inputs.mean(axis=0)
        scale = inputs.std(axis=0)
        scale[scale < 1e-9] = 1.0
        logistic = LogisticRegression(C=1.0, max_iter=1000).fit((inputs - mean) / scale, target.astype(int))
        stacker = CompiledLogistic(mean, scale, logistic.coef_[0].astype(np.float64), float(logistic.intercept_[0]))
        return _Stack(final, stacker, preference_unless_flagged)

    def _fit_text_model(self, embeddings: np.ndarray, y: np.ndarray, rows: np.ndarray) -> TextModel:
        """The text model on balanced (upsampled) rows, copied out to NumPy."""
        from sklearn.ensemble import RandomForestClassifier
        from sklearn.linear_model import LogisticRegression

        from clarinav.language.ambiguity.classifiers import UpsampledClassifier

        if self.text_model == "forest":
            base = RandomForestClassifier(n_estimators=self.n_estimators, random_state=self.random_state)
        else:
            base = LogisticRegression(C=TEXT_LOGISTIC_C, max_iter=2000)
        fitted = UpsampledClassifier(base, self.random_state).fit(embeddings[rows], y[rows])
        positive = int(np.flatnonzero(fitted.classes_ == 1)[0])
        if self.text_model == "forest":
            return CompiledForest.from_sklearn(fitted.estimator_, positive)
        sign = 1.0 if positive == 1 else -1.0
        dim = embeddings.shape[1]
        return CompiledLogistic(np.zeros(dim), np.ones(dim), sign * fitted.estimator_.coef_[0].astype(np.float64),
                                sign * float(fitted.estimator_.intercept_[0]))

    # ---- answering ------------------------------------------------------------------------------------
    def analyze(self, text: str, world: World, grounding: Grounding | None = None) -> Analysis:
        """The verdict on one instruction; InputError for text that cannot be an instruction. `grounding`:
        the caller's grounding of the text (the dialog grounds each version once), read instead of grounding
        again when it is of the cleaned text."""
        return self.analyze_many([text], [world], None if grounding is None else [grounding])[0]

    def analyze_many(self, texts: Sequence[str], worlds: Sequence[World],
                     groundings: Sequence[Grounding] | None = None) -> list[Analysis]:
        if self.ambiguity_stack_ is None:
            raise RuntimeError("AmbiguityDetector.analyze called before fit or load")
        cleaned = [clean_instruction(text) for text in texts]
        if not cleaned:
            return []
        given = list(groundings) if groundings is not None else [None] * len(cleaned)
        groundings = [g if g is not None and getattr(g, "text", None) == text else self.grounder(text, world)
                      for text, world, g in zip(cleaned, worlds, given)]
        features = np.stack([grounding_features(g) for g in groundings])
        embeddings = self.embedder.embed(cleaned)
        text_ambiguity, ambiguity = self.ambiguity_stack_.predict(embeddings, features)
        if self.preference_stack_ is not None:
            _, preference = self.preference_stack_.predict(embeddings, features)
        else:
            preference = features[:, FEATURE_NAMES.index("grounding_needs_preference")]
        results = []
        for i, (text, grounding) in enumerate(zip(cleaned, groundings)):
            ambiguous = bool(ambiguity[i] >= 0.5)
            needs_preference = bool(preference[i] >= 0.5)
            warnings = () if looks_english(text, map_words(worlds[i])) else (NOT_ENGLISH,)
            results.append(Analysis(
                text=text, ambiguous=ambiguous, ambiguity=float(ambiguity[i]),
                spans=uncertain_spans(grounding) if ambiguous else (),
                needs_preference=needs_preference,
                preference_key=preference_key(grounding) if needs_preference else None,
                text_ambiguity=float(text_ambiguity[i]), warnings=warnings))
        return results

    # ---- persistence ----------------------------------------------------------------------------------
    def save(self, path: Path) -> None:
        """Write the fitted model atomically (temporary file + rename), safe with concurrent writers."""
        if not self._named_embedder and not hasattr(self._embedder, "fit"):
            raise ValueError("a detector can be saved only when its embedder is a spec (minilm, openai:MODEL) "
                             "or a fitted TF-IDF embedder")
        state = {"format": FORMAT_VERSION, "embedder_spec": self.embedder_spec, "settings": self.settings(),
                 "ambiguity": self.ambiguity_stack_, "preference": self.preference_stack_,
                 "fitted_embedder": self._embedder if hasattr(self._embedder, "fit") else None}
        path.parent.mkdir(parents=True, exist_ok=True)
        write_pickle(path, state)

    @classmethod
    def load(cls, path: Path, grounder: Grounder | None = None) -> AmbiguityDetector:
        """Read a model written by `save` (a file clarinav wrote in its own cache directory)."""
        with path.open("rb") as stream:
            state = pickle.load(stream)
        if not isinstance(state, dict) or state.get("format") != FORMAT_VERSION:
            raise ValueError(f"{path} is not an ambiguity model of format {FORMAT_VERSION}")
        settings = {k: v for k, v in state["settings"].items() if k != "format"}
        detector = cls(state["fitted_embedder"] or state["embedder_spec"], grounder, **settings)
        detector.ambiguity_stack_ = state["ambiguity"]
        detector.preference_stack_ = state["preference"]
        return detector

    @classmethod
    def default_path(cls, embedder: str | None = None) -> Path:
        """Where the default detector for `embedder` (None: `default_embedder()`) is cached; the name holds
        the fingerprint of its data, maps, settings and code, so a stale file is never loaded."""
        from clarinav.language.ambiguity.data import fingerprint

        embedder = embedder or default_embedder()
        key = fingerprint(embedder, cls(embedder).settings())
        return cache_dir() / "models" / f"ambiguity-{embedder.replace(':', '_')}-{key}.pkl"

    @classmethod
    def load_default(cls, embedder: str | None = None, progress: bool = True, retrain: bool = False
                     ) -> AmbiguityDetector:
        """The detector trained on the project's data; trained once, then loaded from the user cache.
        `embedder` None is `default_embedder()`: MiniLM when its package is installed, else TF-IDF."""
        from clarinav.language.ambiguity.data import load_examples, public_clear_texts, world_named
        from clarinav.language.training_notice import announce_training

        embedder = embedder or default_embedder()
        detector = cls(embedder)
        path = cls.default_path(embedder)
        if path.is_file() and not retrain:
            try:
                return cls.load(path)
            except (OSError, ValueError, EOFError, pickle.UnpicklingError, AttributeError, KeyError):
                pass  # an unreadable cache entry is rebuilt below
        detector.embedder  # noqa: B018 - fail now (no model, no API key), not after grounding the data
        if progress:
            announce_training(f"ambiguity detector ({embedder})", "about a minute")
        examples = load_examples()
        extra = public_clear_texts()
        detector.fit([e.text for e in examples], [world_named(e.world) for e in examples],
                     [e.label for e in examples], [e.group for e in examples], extra, progress=progress)
        detector.save(path)
        return detector
