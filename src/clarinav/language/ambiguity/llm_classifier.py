"""Zero- and few-shot ambiguity classification with a chat model (Table I's GPT rows), given the map.

The model's answer is untrusted: it must be JSON matching ANSWER_SCHEMA, checked by
`clarinav.llm.complete_validated`, which gives the model one chance to repair a bad answer.
"""

from __future__ import annotations

import json
from collections.abc import Sequence

from clarinav.world import World

ANSWER_SCHEMA = {
    "type": "object",
    "properties": {"ambiguous": {"type": "boolean"}},
    "required": ["ambiguous"],
}
SYSTEM_PROMPT = (
    "You check navigation instructions given to a mobile robot on a known map. An instruction is AMBIGUOUS "
    "on this map when it admits several equally likely readings: a phrase fits several regions with nothing "
    "to prefer one, it names a place the map does not have, or it depends on facts the robot cannot know "
    "(\"the room where I left my keys\"). An instruction that only depends on the user's personal preference "
    "(\"my favourite room\") is NOT ambiguous: it is incomplete, and counts as not ambiguous here. Answer "
    "with JSON only: {\"ambiguous\": true} or {\"ambiguous\": false}.")


def describe_map(world: World) -> str:
    """The map as the model sees it: one line per region with its names and attributes."""
    lines = []
    for region in world.places:
        names = ", ".join((region.name, *region.aliases))
        attributes = ", ".join(f"{k}={v}" for k, v in region.attributes.items())
        lines.append(f"- {region.id}: {names}" + (f" ({attributes})" if attributes else ""))
    return "\n".join(lines)


def _question(text: str, world: World) -> str:
    return f"Map regions:\n{describe_map(world)}\n\nInstruction: {text}"


def _parse(answer: str) -> bool:
    from clarinav.llm import parse_json_answer

    value = parse_json_answer(answer, ANSWER_SCHEMA)
    return bool(value["ambiguous"])


class LLMAmbiguityClassifier:
    """Asks a `clarinav.llm.ChatModel` whether an instruction is ambiguous; few-shot when given examples."""

    def __init__(self, model, shots: Sequence[tuple[str, World, bool]] = ()) -> None:  # model: ChatModel
        from clarinav.llm import Message

        self.model = model
        self._prefix = [Message("system", SYSTEM_PROMPT)]
        for text, world, ambiguous in shots:
            self._prefix.append(Message("user", _question(text, world)))
            self._prefix.append(Message("assistant", json.dumps({"ambiguous": ambiguous})))
        self.failures = 0

    def classify(self, text: str, world: World) -> bool:
        """True if the model says ambiguous; an answer that stays invalid after one repair counts as False."""
        from clarinav.llm import LLMOutputError, Message, complete_validated

        messages = [*self._prefix, Message("user", _question(text, world))]
        try:
            return complete_validated(self.model, messages, _parse, json_schema=ANSWER_SCHEMA, max_tokens=32)
        except LLMOutputError:
            self.failures += 1
            return False
