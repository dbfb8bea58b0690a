"""The embedded translator: grounding, the mission-pattern recogniser, the lifted-English grammar, a learned
template model, no network.

Candidates are tried in this order, and the first one that passes the final check (validation.py: every
grounded place kept, every negated place kept out of) answers: a mission pattern stated with its cues
("keep visiting", "at most twice", "whenever", "only then"); the grammar, when it parses the lifted
sentence with one meaning; a pattern read from cues the grammar reads too ("until", "before"); the model,
only when its margin reaches the threshold calibrated on held-out folds (`MODEL_MIN_MARGIN`,
docs/translation.md); last, a plain list or sequence read by the recogniser, only when it explained every
word of the sentence (a list of places with no order word comes before the model: it is visited in any
order). In the dataset evaluations, which learn each set's labelling conventions from its training folds,
the model comes before the weak and plain readings, answers at any margin, and may leave a place out
as the set's labels do ("go from a to b" is `F b` in CleanUp); negations are checked there too. When none is left the translator refuses with the
reasons, rather than guess.

With `override_margin` set (the dataset evaluations, where each set's conventions are learned from its
training data), a confident grammar reading may be replaced by the training set's convention for that
grammar construction (`conventions.py`), or, on a map seen in training, by the model when it is that sure
(SVM margin) of a different reading or gives the labels' usual answer for the reading; always with a
reading that keeps every place's role (`roles`): a learned template can change how a constraint is
phrased in LTL, never which place is the goal and which is avoided. The shipped translator leaves
`override_margin` unset, so the grammar, which encodes the project's conventions (issue 4: "reach Y
without passing through X" is `!X U Y`), always wins when it is confident.
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass, replace
from typing import TYPE_CHECKING

from clarinav.language.translate.lifting import LiftedInstruction, fill, fits, instantiate, lift_instruction
from clarinav.language.translate.parser import avoided_places, construction, parse_lifted
from clarinav.language.translate.recognise import recognise, without_permissions
from clarinav.language.translate.roles import canonical, roles
from clarinav.language.translate.types import Translation, TranslationError
from clarinav.language.translate.validation import problem

if TYPE_CHECKING:
    from clarinav.language.grounding import Grounding
    from clarinav.language.translate.mission_model import MissionModel
    from clarinav.language.translate.model import TemplateModel
    from clarinav.ltl import Formula
    from clarinav.world import World

DATASET_OVERRIDE_MARGIN = 1.0
SEEN_MAP_CONVENTION_SHARE = 0.9
MODEL_MIN_MARGIN = 0.2  # calibrated on held-out folds: see docs/translation.md, "No confident guesses"
MISSION_MIN_PROBABILITY = 0.4  # calibrated on held-out writers: see docs/translation.md
MISSION_OVER_CUES = 0.4  # from this probability the mission model is preferred to the cue rules' reading
MISSION_RULE_AGREEMENT = 0.3  # a cue rule's reading is offered only when the mission model gives it this much


@dataclass(frozen=True)
class LiftedAnswer:
    """A lifted formula as a template string (grammar, model) or as an object (mission patterns)."""

    template: str
    source: str  # "pattern", "grammar", "convention" (as training labelled the construction), "model"
    formula: Formula | None = None


class EmbeddedTranslator:
    """`model=None` trains (or loads from cache) the default template model on first use; `override_margin`
    None never lets the model replace a confident grammar reading; `skip_unknown_places` (dataset
    evaluations only) keeps words that name no region of the map as scenery instead of refusing."""

    name = "embedded"

    def __init__(self, model: TemplateModel | None = None, use_model: bool = True,
                 override_margin: float | None = None, skip_unknown_places: bool = False,
                 min_margin: float = MODEL_MIN_MARGIN, mission: MissionModel | None = None,
                 mission_min_probability: float = MISSION_MIN_PROBABILITY,
                 mission_over_cues: float = MISSION_OVER_CUES,
                 mission_rule_agreement: float = MISSION_RULE_AGREEMENT) -> None:
        self._model = model
        self._mission = mission
        self.mission_min_probability = mission_min_probability
        self.mission_over_cues = mission_over_cues
        self.mission_rule_agreement = mission_rule_agreement
        self.skip_unknown_places = skip_unknown_places
        self.use_model = use_model
        self.override_margin = override_margin
        self.min_margin = min_margin

    @property
    def model(self) -> TemplateModel:
        if self._model is None:
            from clarinav.language.translate.training import default_model

            self._model = default_model()
        return self._model

    @property
    def mission(self) -> MissionModel:
        if self._mission is None:
            from clarinav.language.translate.mission_training import default_mission_model

            self._mission = default_mission_model()
        return self._mission

    def load(self) -> EmbeddedTranslator:
        """Train or load the models now rather than on the first sentences (about a second from the cache;
        reading one sentence also loads the MiniLM weights the mission model embeds with): servers call this
        at start, before threads share the translator."""
        if self.use_model:
            _ = self.model
            self.mission.read("go to ph0 and then ph1")
        return self

    def candidates(self, lifted: LiftedInstruction, world: str = "") -> Iterator[LiftedAnswer]:
        """The readings of a lifted sentence on the map named `world`, best first (see the module doc)."""
        from clarinav.language.translate.mission_model import OTHER, reading_label

        reading = recognise(lifted.lifted)
        probabilities = (self.mission.probabilities(lifted.lifted) if self.use_model and self.override_margin is None
                         and without_permissions(lifted.lifted) is None else {})  # read without the permission
        mission = self.mission.read(lifted.lifted, probabilities) if probabilities else None
        # When the mission model reads one pattern, a cue rule's reading it finds unlikely is not offered, nor
        # the template model's (on mission commands by other writers both were wrong more often than right).
        single = bool(probabilities) and max(probabilities, key=probabilities.__getitem__) != OTHER
        if reading is not None and single and probabilities.get(
                reading_label(reading.pattern, reading.places) or "", 0.0) < self.mission_rule_agreement:
            reading = None
        pattern = LiftedAnswer("", f"pattern:{reading.pattern}", reading.formula) if reading else None
        sure = mission is not None and mission.probability >= self.mission_min_probability
        learned = LiftedAnswer("", f"mission:{mission.pattern}", mission.formula) if sure else None
        first = learned is not None and mission.probability >= self.mission_over_cues
        if first:
            yield learned
        if reading is not None and not reading.generic and not reading.weak:
            yield pattern
        if learned is not None and not first:
            yield learned
        parsed = parse_lifted(lifted.lifted)
        if parsed.confident:
            if self.override_margin is None or not self.use_model:
                yield LiftedAnswer(parsed.formula, "grammar")
            else:
                yield self._reconsider(lifted, parsed.formula, world)
        learned_first = self.override_margin is not None  # a data set's conventions, learned from its folds
        if reading is not None and (reading.weak or reading.listed) and not learned_first:
            yield pattern
        prediction = (self.model.predict(lifted.lifted, len(lifted.slots), avoided_places(lifted.lifted))
                      if self.use_model and not single else None)
        if prediction is not None and (prediction.margin >= self.min_margin or learned_first):
            yield LiftedAnswer(prediction.template, "model")
        if reading is not None and (reading.weak or reading.explained) and (learned_first or not reading.listed):
            yield pattern

    def answer(self, lifted: LiftedInstruction, world: str = "") -> LiftedAnswer:
        """The best reading of a lifted sentence, before the final check."""
        for candidate in self.candidates(lifted, world):
            return candidate
        raise TranslationError(f"could not understand the instruction '{lifted.text}'")

    def _reconsider(self, lifted: LiftedInstruction, reading: str, world: str) -> LiftedAnswer:
        """A confident grammar reading in a dataset evaluation, replaced by the training set's convention
        when one is known: the label sentences of this grammar construction were given (by a majority on a
        new map, by nearly all of them on a map seen in training, where the model's reading of the wording
        itself decides otherwise, when sure or when it is the labels' usual answer for this reading; wording
        learned on another set does not carry over: model overrides lost 3 points across sets). A
        convention may leave a place out ("go from a to b" is F b in CleanUp) but never flip its role."""
        conventions = self.model.conventions
        share = SEEN_MAP_CONVENTION_SHARE if conventions.knows(world) else 0.5
        usual = conventions.usual(world, construction(lifted.lifted), reading, share)
        if usual is not None and fits(usual, len(lifted.slots)) and roles(usual) <= roles(reading):
            return LiftedAnswer(usual, "convention")
        prediction = self.model.predict(lifted.lifted, len(lifted.slots))
        if (prediction is not None and canonical(prediction.template) != canonical(reading)
                and roles(prediction.template) == roles(reading)
                and ((conventions.knows(world) and prediction.margin >= self.override_margin)
                     or conventions.prefers(world, reading, prediction.template))):
            return LiftedAnswer(prediction.template, "model")
        return LiftedAnswer(reading, "grammar")

    def translate(self, text: str, world: World, grounding: Grounding | None = None) -> Translation:
        """`grounding`: the caller's grounding of `text`, read instead of grounding it again."""
        lifted = lift_instruction(text, world, skip_unknown=self.skip_unknown_places, grounding=grounding)
        if not lifted.slots:
            raise TranslationError(f"the instruction '{text}' names no place on the map '{world.name}'")
        rejected: list[str] = []
        task = without_permissions(lifted.lifted) if self.override_margin is None else None
        readings = [lifted] if task is None else [lifted, replace(lifted, lifted=task)]
        for answer in (answer for reading in readings for answer in self.candidates(reading, world.name)):
            translation, reason = self._checked(answer, lifted, world)
            if translation is not None:
                return translation
            rejected.append(reason)
        why = f" ({rejected[0]})" if rejected else " (no reading is sure enough)"
        raise TranslationError(f"could not understand the instruction '{text}'{why}", self._best_guess(lifted, world))

    def _checked(self, answer: LiftedAnswer, lifted: LiftedInstruction, world: World) -> tuple[Translation | None, str]:
        """The answer as a translation over the map when it passes the final check, else why it does not."""
        from clarinav.language.verbalize import verbalize
        from clarinav.ltl import parse, to_spot

        if answer.formula is not None:
            formula, warnings = instantiate(answer.formula, lifted.slots, world), ()
        else:
            ltl, warnings = fill(answer.template, lifted.slots, world)
            formula = parse(ltl)
        reason = problem(formula, lifted, world, keep_every_place=self.override_margin is None)
        if reason is not None:
            return None, reason
        return Translation(ltl=to_spot(formula), formula=formula, english=verbalize(formula, world),
                           translator=f"{self.name}:{answer.source}", warnings=warnings), ""

    def _best_guess(self, lifted: LiftedInstruction, world: World) -> Translation | None:
        """The mission model's reading below its threshold, when it passes the final check: what a dialog
        asks the user to confirm."""
        if not self.use_model or self.override_margin is not None:
            return None
        reading = self.mission.read(lifted.lifted)
        if reading is None:
            return None
        answer = LiftedAnswer("", f"mission:{reading.pattern} (unsure, p={reading.probability:.2f})",
                              reading.formula)
        return self._checked(answer, lifted, world)[0]
