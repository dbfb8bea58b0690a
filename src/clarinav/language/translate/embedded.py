"""The embedded translator: grounding, the mission-pattern recogniser, the lifted-English grammar, a learned
template model, no network.

Candidates are tried in this order, and the first one that passes the final check (validation.py: every
grounded place kept, every negated place kept out of) answers: a mission pattern stated with its cues
("keep visiting", "at most twice", "whenever", "only then"); the grammar, when it parses the lifted
sentence with one meaning; a pattern read from cues the grammar reads too ("until", "before"); the model,
only when its margin reaches the threshold calibrated on held-out folds (`MODEL_MIN_MARGIN`,
docs/translation.md); last, a plain list or sequence read by the recogniser, only when it explained every
word of the sentence (a list of places with no order word comes before the model: it is visited in any
order). When none is left the translator refuses with the reasons, rather than guess. The grammar, which
encodes the project's conventions (issue 4: "reach Y without passing through X" is `!X U Y`), always wins
when it is confident.

Every candidate is a `clarinav.ltl` formula over the lifted atoms, which `lifting.fill` instantiates on the
map. The dataset evaluations run a variant that learns each set's labelling conventions
(`evaluation.DatasetTranslator`); this class has the one behaviour the product ships.
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass, replace
from typing import TYPE_CHECKING

from clarinav.language.translate.combination_decision import separate_patterns, visit_beside_rule
from clarinav.language.translate.framing import reframe
from clarinav.language.translate.lifting import LiftedInstruction, fill, lift_instruction
from clarinav.language.translate.negation import as_avoidance, counted_negations, negated_slots, unread_negations
from clarinav.language.translate.parser import avoided_places, parse_lifted
from clarinav.language.translate.recognise import counts_one_place, negated_places, recognise, without_permissions
from clarinav.language.translate.types import Translation, TranslationError
from clarinav.language.translate.validation import problem

if TYPE_CHECKING:
    from clarinav.language.grounding import Grounding
    from clarinav.language.translate.combination_decision import CombinationClassifier
    from clarinav.language.translate.mission_model import MissionModel
    from clarinav.language.translate.model import TemplateModel
    from clarinav.ltl import Formula
    from clarinav.world import World

MODEL_MIN_MARGIN = 0.2  # calibrated on held-out folds: see docs/translation.md, "No confident guesses"
MISSION_MIN_PROBABILITY = 0.4  # calibrated on held-out writers: see docs/translation.md
MISSION_OVER_CUES = 0.4  # from this probability the mission model is preferred to the cue rules' reading
ANY_CLAUSE = ("visit", "patrolling", "global_avoidance")  # "go to ph0, but a detour to ph1 should be excluded"
MISSION_NO_REWRITE = 0.5  # from this probability of one pattern, negated clauses are not rewritten as "avoid"
MISSION_RULE_AGREEMENT = 0.3  # a cue rule's reading is offered only when the mission model gives it this much
COMBINATION_MARGIN = 0.2  # parts read this much surer than the whole sentence's one pattern go first: docs/translation.md
COMBINATION_FROM = 0.9  # from this probability of several patterns, no one-pattern reading is offered: docs/translation.md


@dataclass(frozen=True)
class LiftedAnswer:
    """A reading of a lifted sentence: a formula over the lifted atoms and who read it."""

    formula: Formula
    source: str  # "pattern:...", "mission:...", "grammar", "convention" (as training labelled it), "model",
    # "combination:..." (several parts, combinations.py)
    parts: tuple[tuple[Formula, bool], ...] = ()  # a combination's parts, and whether each follows the last
    confidence: float = 1.0  # a combination's: that of its least sure part
    unnegated: frozenset[str] = frozenset()  # places a combination's parts name with no negation word at all


class EmbeddedTranslator:
    """`model=None` trains (or loads from cache) the default template model on first use; `use_model` False
    reads with the grammar and the cue rules alone; `min_margin` is the model's SVM margin below which it
    does not answer."""

    name = "embedded"

    def __init__(self, model: TemplateModel | None = None, use_model: bool = True,
                 min_margin: float = MODEL_MIN_MARGIN, mission: MissionModel | None = None,
                 mission_min_probability: float = MISSION_MIN_PROBABILITY,
                 mission_over_cues: float = MISSION_OVER_CUES,
                 mission_rule_agreement: float = MISSION_RULE_AGREEMENT,
                 decider: CombinationClassifier | None = None, combination_from: float = COMBINATION_FROM) -> None:
        self._model = model
        self._mission = mission
        self._decider = decider
        self.combination_from = combination_from
        self.mission_min_probability = mission_min_probability
        self.mission_over_cues = mission_over_cues
        self.mission_rule_agreement = mission_rule_agreement
        self.use_model = use_model
        self.min_margin = min_margin
        self._read: dict[str, dict[str, float]] = {}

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

    @property
    def decider(self) -> CombinationClassifier:
        if self._decider is None:
            from clarinav.language.translate.combination_decision import default_classifier

            self._decider = default_classifier()
        return self._decider

    def several(self, lifted: str) -> bool:
        """Whether the one-pattern-or-several decision (combination_decision.py) calls the lifted sentence a
        combination, with at least `combination_from`, or the sentence counts the visits of one of several places
        (`recognise.counts_one_place`), or two of its clauses state patterns of different kinds over places of
        their own (`combination_decision.separate_patterns`), or one clause only asks for a visit beside a rule that
        asks for none (`combination_decision.visit_beside_rule`): then no reading of one pattern is offered."""
        return (counts_one_place(lifted) or separate_patterns(lifted) or visit_beside_rule(lifted)
                or self.use_model and self.decider.probability(lifted) >= self.combination_from)

    def load(self) -> EmbeddedTranslator:
        """Train or load the models now rather than on the first sentences (about a second from the cache;
        reading one sentence also loads the MiniLM weights the mission model embeds with): servers call this
        at start, before threads share the translator."""
        if self.use_model:
            _ = self.model
            self.mission.read("go to ph0 and then ph1")
            self.several("go to ph0 and then ph1")
        return self

    def candidates(self, lifted: LiftedInstruction, world: str = "") -> Iterator[LiftedAnswer]:
        """The readings of a lifted sentence on the map named `world`, best first (see the module doc)."""
        from clarinav.language.translate.mission_model import OTHER, reading_label

        if self.several(lifted.lifted):  # several patterns: no one-pattern reading explains every clause
            parsed = parse_lifted(lifted.lifted)
            if parsed.confident:
                yield LiftedAnswer(parsed.formula, "grammar")
            combined = self._combination(lifted.lifted)
            if combined is not None:
                yield combined
            return
        reading = recognise(lifted.lifted)
        probabilities = self._probabilities(lifted.lifted)
        mission = self.mission.read(lifted.lifted, probabilities) if probabilities else None
        # When the mission model reads one pattern, a cue rule's reading it finds unlikely is not offered, nor
        # the template model's (on mission commands by other writers both were wrong more often than right).
        single = bool(probabilities) and max(probabilities, key=probabilities.__getitem__) != OTHER
        if reading is not None and single and probabilities.get(
                reading_label(reading.pattern, reading.places) or "", 0.0) < self.mission_rule_agreement:
            reading = None
        pattern = LiftedAnswer(reading.formula, f"pattern:{reading.pattern}") if reading else None
        sure = mission is not None and mission.probability >= self.mission_min_probability
        learned = LiftedAnswer(mission.formula, f"mission:{mission.pattern}") if sure else None
        first = learned is not None and mission.probability >= self.mission_over_cues
        parsed = parse_lifted(lifted.lifted)
        # Several patterns at once, read part by part, unless the grammar reads the sentence, or the mission model
        # reads it as one pattern and is surer of that than of every part (combinations.py)
        # A part is never surer than 1, so a whole read this surely cannot be beaten: the parts wait until needed.
        unbeatable = first and mission.probability + COMBINATION_MARGIN >= 1.0
        combined = self._combination(lifted.lifted) if not parsed.confident and not unbeatable else None
        if combined is not None and (not first or combined.confidence > mission.probability + COMBINATION_MARGIN):
            yield combined
            combined = None
        if first:
            yield learned
        if reading is not None and not reading.generic and not reading.weak:
            yield pattern
        if learned is not None and not first:
            yield learned
        if parsed.confident:
            yield LiftedAnswer(parsed.formula, "grammar")
        combined = self._combination(lifted.lifted) if parsed.confident or unbeatable else combined
        if combined is not None:
            yield combined
        if reading is not None and (reading.weak or reading.listed):
            yield pattern
        prediction = (self.model.predict(lifted.lifted, len(lifted.slots), avoided_places(lifted.lifted))
                      if self.use_model and not single else None)
        if prediction is not None and prediction.margin >= self.min_margin:
            yield LiftedAnswer(prediction.template, "model")
        if reading is not None and (reading.weak or reading.explained) and not reading.listed:
            yield pattern

    def _combination(self, lifted: str) -> LiftedAnswer | None:
        """The sentence read as several patterns at once (combinations.py), or None."""
        from clarinav.language.translate.combinations import read_combination, unnegated

        read = read_combination(lifted, self.mission if self.use_model else None)
        if read is None:
            return None
        formula, parts = read
        names = "+".join(part.source.split(":")[-1] for part in parts)
        return LiftedAnswer(formula, f"combination:{names}",
                            parts=tuple((part.formula, part.part.then) for part in parts),
                            confidence=min(part.confidence for part in parts), unnegated=unnegated(parts))

    def translate(self, text: str, world: World, grounding: Grounding | None = None) -> Translation:
        """`grounding`: the caller's grounding of `text`, read instead of grounding it again."""
        lifted = self._lift(text, world, grounding)
        if not lifted.slots:
            raise TranslationError(f"the instruction '{text}' names no place on the map '{world.name}'")
        rejected: list[str] = []
        for answer in (answer for reading in self._readings(lifted) for answer in self.candidates(reading, world.name)):
            translation, reason = self._checked(answer, lifted, world)
            if translation is not None:
                return translation
            rejected.append(reason)
        why = f" ({rejected[0]})" if rejected else " (no reading is sure enough)"
        raise TranslationError(f"could not understand the instruction '{text}'{why}", self._best_guess(lifted, world))

    def _lift(self, text: str, world: World, grounding: Grounding | None) -> LiftedInstruction:
        """The lifted sentence with its framing said plainly (framing.py: "if you haven't been to ph0, don't
        go into ph1" is read, and checked, as "don't go into ph1 until you have been to ph0")."""
        lifted = lift_instruction(text, world, grounding=grounding)
        return replace(lifted, lifted=reframe(lifted.lifted))

    def _probabilities(self, lifted: str) -> dict[str, float]:
        """The mission model's reading probabilities of a lifted sentence ({} without the model, or when the
        sentence grants a permission: its task is read without it), kept for the last sentences read, as
        the readings and the candidates both ask."""
        if not self.use_model or without_permissions(lifted) is not None:
            return {}
        known = self._read.get(lifted)
        if known is None:
            if len(self._read) >= 64:
                self._read.clear()
            known = self._read[lifted] = self.mission.probabilities(lifted)
        return known

    def _one_pattern(self, lifted: str) -> bool:
        """Whether the mission model reads the sentence as one pattern, not a list (visit, patrol) nor a bare
        prohibition, which take other clauses beside them, with at least `MISSION_NO_REWRITE` ("don't bother
        with ph0 , just hit ph1" is read as a bound reaction at 0.48: a guess the rewrite "avoid ph0" corrects)."""
        from clarinav.language.translate.mission_model import OTHER

        probabilities = self._probabilities(lifted)
        if not probabilities:
            return False
        best = max(probabilities, key=probabilities.__getitem__)
        return best not in (OTHER, *ANY_CLAUSE) and probabilities[best] >= MISSION_NO_REWRITE

    def _readings(self, lifted: LiftedInstruction) -> list[LiftedInstruction]:
        """The sentence, then, when it grants a permission ("once there you may enter ph1"), the task without
        it; first, when grounding put a place under a negation that the translator's phrasebook does not read
        ("avoid any interaction with ph1"), the sentence with that clause said plainly ("avoid ph1"), and
        last, the same for every negated place ("make no detour through ph1": `negation.as_avoidance`).
        When the mission model reads the sentence as one pattern ("no more than 2 trips to ph0", "never be
        at ph0 without being at ph1 at the same time"), no clause is rewritten: "avoid ph0" would drop what
        the pattern says (on other writers' mission commands, 72 of the 416 wrong answers were such rewrites,
        benchmarks/mission_writers.py)."""
        task = without_permissions(lifted.lifted)
        readings = [lifted] if task is None else [lifted, replace(lifted, lifted=task)]
        if self._one_pattern(lifted.lifted):
            return readings
        counted = counted_negations(lifted)  # "do not go to ph2 more than once" is a count, never "avoid ph2"
        unread = unread_negations(lifted, avoided_places(lifted.lifted) | negated_places(lifted.lifted)) - counted
        plain = as_avoidance(lifted, unread) if unread else None
        if plain is not None:
            readings.insert(0, replace(lifted, lifted=plain))
        plain = as_avoidance(lifted, negated_slots(lifted) - counted)
        if plain is not None and plain not in (r.lifted for r in readings):
            readings.append(replace(lifted, lifted=plain))
        return readings

    def _problem(self, formula: Formula, lifted: LiftedInstruction, world: World) -> str | None:
        return problem(formula, lifted, world)

    def _checked(self, answer: LiftedAnswer, lifted: LiftedInstruction, world: World) -> tuple[Translation | None, str]:
        """The answer as a translation over the map when it passes the final check, else why it does not."""
        from clarinav.language.verbalize import verbalize, verbalize_parts
        from clarinav.ltl import to_spot

        formula, warnings = fill(answer.formula, lifted.slots, world)
        if answer.unnegated:  # a negation cue of one clause does not reach into a clause without any
            lifted = replace(lifted, slots=tuple(replace(slot, negated=False) if f"p{n}" in answer.unnegated
                                                 else slot for n, slot in enumerate(lifted.slots)))
        reason = self._problem(formula, lifted, world)
        if reason is not None:
            return None, reason
        english = (verbalize_parts([(fill(part, lifted.slots, world)[0], then) for part, then in answer.parts], world)
                   if answer.parts else verbalize(formula, world))
        return Translation(ltl=to_spot(formula), formula=formula, english=english,
                           translator=f"{self.name}:{answer.source}", warnings=warnings), ""

    def _best_guess(self, lifted: LiftedInstruction, world: World) -> Translation | None:
        """The mission model's reading below its threshold, when it passes the final check: what a dialog
        asks the user to confirm."""
        if not self.use_model or self.several(lifted.lifted):
            return None
        reading = self.mission.read(lifted.lifted)
        if reading is None:
            return None
        answer = LiftedAnswer(reading.formula, f"mission:{reading.pattern} (unsure, p={reading.probability:.2f})")
        return self._checked(answer, lifted, world)[0]
