"""The embedded translator: grounding, the lifted-English grammar, a learned template model, no network.

The grammar answers when it parses the lifted sentence with one meaning; the model answers otherwise, and
also overrides the grammar when it is very sure (SVM margin) of a different reading over the same places,
learned from data (the public sets' own conventions); a model answer that drops or adds a place never
overrides the grammar. Either way the lifted formula is filled with the grounded region ids.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

from clarinav.language.translate.lifting import LiftedInstruction, fill, lift_instruction, template_atoms
from clarinav.language.translate.parser import parse_lifted
from clarinav.language.translate.types import Translation, TranslationError

if TYPE_CHECKING:
    from clarinav.language.translate.model import TemplateModel
    from clarinav.world import World

OVERRIDE_MARGIN = 1.0


@dataclass(frozen=True)
class LiftedAnswer:
    template: str
    source: str  # "grammar" or "model"


class EmbeddedTranslator:
    """`model=None` trains (or loads from cache) the default template model on first use."""

    name = "embedded"

    def __init__(self, model: TemplateModel | None = None, use_model: bool = True,
                 override_margin: float = OVERRIDE_MARGIN) -> None:
        self._model = model
        self.use_model = use_model
        self.override_margin = override_margin

    @property
    def model(self) -> TemplateModel:
        if self._model is None:
            from clarinav.language.translate.training import default_model

            self._model = default_model()
        return self._model

    def answer(self, lifted: LiftedInstruction) -> LiftedAnswer:
        """The lifted formula of a lifted sentence, and which component produced it."""
        parsed = parse_lifted(lifted.lifted)
        prediction = self.model.predict(lifted.lifted, len(lifted.slots)) if self.use_model else None
        if parsed.confident and (prediction is None or prediction.margin < self.override_margin
                                 or template_atoms(prediction.template) != template_atoms(parsed.formula)):
            return LiftedAnswer(parsed.formula, "grammar")
        if prediction is not None:
            return LiftedAnswer(prediction.template, "model")
        if parsed.readings:
            return LiftedAnswer(parsed.readings[0], "grammar")
        raise TranslationError(f"could not understand the instruction '{lifted.text}'")

    def translate(self, text: str, world: World) -> Translation:
        from clarinav.language.verbalize import verbalize
        from clarinav.ltl import parse, to_spot

        lifted = lift_instruction(text, world)
        if not lifted.slots:
            raise TranslationError(f"the instruction '{text}' names no place on the map '{world.name}'")
        answer = self.answer(lifted)
        ltl, warnings = fill(answer.template, lifted.slots, world)
        formula = parse(ltl)
        return Translation(ltl=to_spot(formula), formula=formula, english=verbalize(formula, world),
                           translator=f"{self.name}:{answer.source}", warnings=warnings)
