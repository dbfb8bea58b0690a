"""The LLM translator: the map's regions and the sentence in, a formula over those region ids out.

The answer is untrusted: decoding is constrained by a GBNF grammar over the world's ids where the backend
supports it (a JSON schema otherwise), then the formula is parsed and checked to name only regions of the
map, every place the grounding found in the instruction, and to keep out of every place named after an
avoid word. A bad answer gets one retry with the error; after that (or on a transport failure, when the user
asked for the fallback: `clarinav.llm.may_fall_back`) the embedded translator answers instead and the
translation carries a warning saying so.
"""

from __future__ import annotations

import json
from typing import TYPE_CHECKING

from clarinav.language.translate.types import Translation, Translator

if TYPE_CHECKING:
    from clarinav.llm import ChatModel
    from clarinav.ltl import Formula
    from clarinav.world import World

SYSTEM_PROMPT = (
    "You translate a robot navigation instruction into Linear Temporal Logic over finite traces, in Spot "
    "syntax (F eventually, G always, U until, X next, ! not, & and, | or). The atoms are region ids; the "
    "robot is in exactly one region at a time. Use only the region ids listed. Typical shapes: visit a: F a; "
    "a then b: F(a & F b); never enter c: G !c; do not enter c until b: !c U b; stay in d: G d. "
    'Answer with JSON {"ltl": "...", "english": "..."}.'
)


ANSWER_TOKENS = 200  # a formula and one English sentence; a model that rambles is cut off and retried


def regions_prompt(world: World) -> str:
    lines = [f"- {r.id}: {r.name}" + (f" (also: {', '.join(r.aliases)})" if r.aliases else "")
             for r in world.places]
    return "Regions of the map:\n" + "\n".join(lines)


def grounding_problem(formula: Formula, text: str, world: World) -> str | None:
    """Why the formula does not say what the instruction says about its places, or None: every place the
    grounding found must occur in it, and a place named right after an avoid word must be kept out of
    (an LLM that answers "F green_room" to "go to the green room, then the red room, and never enter the
    blue room" dropped two of three places). Instructions that do not ground are not checked here."""
    from clarinav.errors import ClarinavError
    from clarinav.language.translate.lifting import lift_instruction
    from clarinav.language.translate.parser import avoided_places
    from clarinav.language.translate.roles import roles

    try:
        lifted = lift_instruction(text, world)
    except ClarinavError:
        return None
    atoms = formula.atoms()
    missing = [slot.text for slot in lifted.slots if not set(slot.ids) & atoms]
    if missing:
        return f"the formula leaves out places the instruction names: {', '.join(missing)}"
    kept_out = {atom for atom, positive in roles(formula) if not positive}
    for atom in sorted(avoided_places(lifted.lifted)):
        slot = lifted.slots[int(atom[1:])]
        if not set(slot.ids) <= kept_out:
            return f"the instruction says to keep out of {slot.text}, but the formula does not"
    return None


def parse_answer(text: str, world: World, instruction: str | None = None) -> Formula:
    """The formula of a JSON answer; ValueError (fed back to the model) when it is not valid on this map,
    or, given the `instruction`, when it leaves out or enters a place against what the instruction says."""
    from clarinav.llm import parse_json_answer
    from clarinav.ltl import parse

    answer = parse_json_answer(text)
    if not isinstance(answer, dict) or not isinstance(answer.get("ltl"), str):
        raise TypeError('the answer must be a JSON object with a string field "ltl"')
    try:
        formula = parse(answer["ltl"])
    except Exception as error:  # the LTL parser's message is what the model needs to fix its answer
        raise ValueError(f"the formula does not parse: {error}") from error
    invented = sorted(formula.atoms() - set(world.atoms))
    if invented:
        raise ValueError(f"the formula names regions that are not on the map: {', '.join(invented)}; "
                         f"use only {', '.join(world.atoms)}")
    problem = grounding_problem(formula, instruction, world) if instruction is not None else None
    if problem:
        raise ValueError(problem)
    return formula


class LLMTranslator:
    def __init__(self, model: ChatModel, fallback: Translator | None = None) -> None:
        self.model = model
        self.name = f"llm:{model.name}"
        self._fallback = fallback

    @property
    def fallback(self) -> Translator:
        if self._fallback is None:
            from clarinav.language.translate import default_translator

            self._fallback = default_translator()
        return self._fallback

    def translate(self, text: str, world: World) -> Translation:
        from clarinav.language.verbalize import verbalize
        from clarinav.llm import (
            LLMError,
            Message,
            complete_validated,
            ltl_answer_gbnf,
            ltl_answer_schema,
            may_fall_back,
        )
        from clarinav.ltl import to_spot

        messages = [Message("system", SYSTEM_PROMPT),
                    Message("user", f"{regions_prompt(world)}\n\nInstruction: {json.dumps(text)}")]
        try:
            formula = complete_validated(self.model, messages, lambda answer: parse_answer(answer, world, text),
                                         retries=1, grammar=ltl_answer_gbnf(world.atoms),
                                         json_schema=ltl_answer_schema(), max_tokens=ANSWER_TOKENS)
        except LLMError as error:
            if not may_fall_back(error, self.model):
                raise
            fallback = self.fallback.translate(text, world)
            warning = f"{self.name} gave no usable answer ({error}); using the {fallback.translator} translator"
            return Translation(ltl=fallback.ltl, formula=fallback.formula, english=fallback.english,
                               translator=fallback.translator, warnings=(warning, *fallback.warnings))
        return Translation(ltl=to_spot(formula), formula=formula, english=verbalize(formula, world),
                           translator=self.name)
