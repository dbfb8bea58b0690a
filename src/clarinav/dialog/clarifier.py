"""Who words the questions and rewrites: the embedded clarifier, or an LLM checked against the embedded one.

The LLM path follows the paper (question from the instruction and the map; rewrite from the answer), but
its output is untrusted: a question must be one short line that names the options, and a rewrite must
ground on the map exactly like the embedded rewrite (same regions, same negations, no unknown or still
ambiguous place the embedded rewrite settles) and keep every temporal and negation cue of the original.
Anything else is rejected and the embedded wording used, with a warning.
"""

from __future__ import annotations

import json
from collections import Counter
from dataclasses import dataclass
from collections.abc import Callable
from typing import TYPE_CHECKING, Protocol

from clarinav.dialog.events import Question
from clarinav.dialog.issues import Issue
from clarinav.dialog.wording import clarify_question, embedded_rewrite, preference_question
from clarinav.language.text import negation_at, normalise_text
from clarinav.llm import ChatModel, LLMError, Message, complete_validated, may_fall_back, parse_json_answer
from clarinav.world import World

if TYPE_CHECKING:
    from clarinav.dialog.understanding import Understanding
    from clarinav.language import Grounding

Grounder = Callable[[str], "Grounding"]

MAX_QUESTION_CHARACTERS = 240
TEMPORAL_CUES = frozenset({"then", "before", "after", "until", "unless", "or", "first", "finally", "always", "only",
                           "back", "return", "stay", "while"})
"""Words that carry an order or a condition; a rewrite must keep each of them, and each negation."""
_QUESTION_SCHEMA = {"type": "object", "properties": {"question": {"type": "string"}}, "required": ["question"],
                    "additionalProperties": False}
_REWRITE_SCHEMA = {"type": "object", "properties": {"rewrite": {"type": "string"}}, "required": ["rewrite"],
                   "additionalProperties": False}


@dataclass(frozen=True)
class DraftedQuestion:
    """A question, with what was replaced on the way (shown to the user as warnings)."""

    question: Question
    warnings: tuple[str, ...] = ()


@dataclass(frozen=True)
class DraftedRewrite:
    """A rewritten instruction, with what was replaced on the way."""

    rewrite: str
    warnings: tuple[str, ...] = ()


class Clarifier(Protocol):
    """Words the question about an issue of `understood` (one version of the instruction), and the rewrite
    once the user chose `region`."""

    name: str

    def question(self, understood: Understanding, issue: Issue, world: World) -> DraftedQuestion: ...

    def rewrite(self, understood: Understanding, issue: Issue, region: str, answer: str, world: World
                ) -> DraftedRewrite: ...


def embedded_question(issue: Issue, world: World) -> Question:
    ask = preference_question if issue.kind == "preference" else clarify_question
    return ask(issue, world)


class EmbeddedClarifier:
    """Questions from the span's words and the map's names; rewrites by replacing the span."""

    name = "embedded"

    def question(self, understood: Understanding, issue: Issue, world: World) -> DraftedQuestion:
        return DraftedQuestion(embedded_question(issue, world))

    def rewrite(self, understood: Understanding, issue: Issue, region: str, answer: str, world: World
                ) -> DraftedRewrite:
        return DraftedRewrite(embedded_rewrite(understood.text, issue, (region,), world))


def _map_description(world: World) -> str:
    lines = []
    for region in world.places:
        aliases = f" (also: {', '.join(region.aliases)})" if region.aliases else ""
        attributes = f" {json.dumps(region.attributes)}" if region.attributes else ""
        lines.append(f"- {region.id}: {region.name}{aliases}{attributes}")
    return "\n".join(lines)


def _cue_counts(text: str) -> Counter[str]:
    """How often each temporal cue occurs, and (as "a negation") how many negation cues the text layer reads."""
    words = normalise_text(text).split()
    counts = Counter(word for word in words if word in TEMPORAL_CUES)
    negations = sum(negation_at(words, i) for i in range(len(words)))
    if negations:
        counts["a negation"] = negations
    return counts


def _signature(grounding: Grounding) -> Counter[tuple[str, tuple[str, ...], bool]]:
    return Counter((m.status, tuple(sorted(m.candidates)), m.negated) for m in grounding.mentions)


def _grounder(world: World) -> Grounder:
    from clarinav.language import ground

    return lambda text: ground(text, world)


def rewrite_problem(original: str, embedded: str, rewrite: str, world: World, ground: Grounder | None = None
                    ) -> str | None:
    """Why an LLM rewrite cannot replace the embedded one, or None when it says the same on this map.
    `ground` grounds a text on `world` (the session passes its own, so no text is grounded twice)."""
    if not rewrite.strip() or "\n" in rewrite.strip():
        return "the rewrite must be one non-empty line"
    ground = ground or _grounder(world)
    found = ground(rewrite)
    expected, got = _signature(ground(embedded)), _signature(found)
    if got != expected:
        unknown = [m.text for m in found.mentions if m.status == "unknown"]
        if unknown:
            return f"the rewrite names places that are not on the map: {', '.join(unknown)}"
        return "the rewrite does not name the same regions (with the same negations) as the instruction"
    dropped = [cue for cue, n in _cue_counts(original).items() if _cue_counts(rewrite)[cue] < n]
    if dropped:
        return f"the rewrite drops words that carry constraints: {', '.join(dropped)}"
    return None


def question_problem(text: str, issue: Issue, world: World) -> str | None:
    """Why an LLM question is unusable: too long, not a question, or not naming the options."""
    text = text.strip()
    if not text or "\n" in text or len(text) > MAX_QUESTION_CHARACTERS or not text.endswith("?"):
        return f"the question must be one line of at most {MAX_QUESTION_CHARACTERS} characters ending in '?'"
    if len(issue.candidates) <= 6:
        missing = [world.region(c).name for c in issue.candidates if world.region(c).name.lower() not in text.lower()]
        if missing:
            return f"the question does not name the options: {', '.join(missing)}"
    return None


class LLMClarifier:
    """The paper's GPT-4 step through `clarinav.llm`, with the embedded clarifier as the checked fallback."""

    def __init__(self, model: ChatModel, ground: Grounder | None = None) -> None:
        self.model = model
        self.name = f"llm:{model.name}"
        self.ground = ground

    def _ask(self, system: str, user: str, schema: dict, field: str, check) -> str:
        messages = [Message("system", system), Message("user", user)]

        def parse(answer: str) -> str:
            value = str(parse_json_answer(answer, schema)[field]).strip()
            problem = check(value)
            if problem:
                raise ValueError(problem)
            return value

        return complete_validated(self.model, messages, parse, json_schema=schema, temperature=0.0, max_tokens=200)

    def question(self, understood: Understanding, issue: Issue, world: World) -> DraftedQuestion:
        instruction = understood.text
        fallback = embedded_question(issue, world)
        purpose = ("which of the options the user personally means" if issue.kind == "preference"
                   else "which of the options the phrase refers to")
        system = ("You help a mobile robot clarify a navigation instruction. Write ONE short question asking "
                  f"{purpose}. Name every option by its name. Answer as JSON: {{\"question\": \"...\"}}.")
        user = (f"Map regions:\n{_map_description(world)}\n\nInstruction: {instruction}\n"
                f"Unclear phrase: \"{issue.text}\"\nOptions: "
                + ", ".join(world.region(c).name for c in issue.candidates))
        try:
            text = self._ask(system, user, _QUESTION_SCHEMA, "question",
                             lambda value: question_problem(value, issue, world))
        except LLMError as error:
            if not may_fall_back(error, self.model):
                raise
            return DraftedQuestion(fallback, warnings=((f"LLM question rejected ({error}); asked the embedded "
                                                        "question instead"),))
        return DraftedQuestion(Question(text, fallback.kind, fallback.options))

    def rewrite(self, understood: Understanding, issue: Issue, region: str, answer: str, world: World
                ) -> DraftedRewrite:
        instruction = understood.text
        embedded = embedded_rewrite(instruction, issue, (region,), world)
        name = world.region(region).name
        system = ("You rewrite a robot navigation instruction after the user answered a clarifying question. "
                  "Replace the unclear phrase by the chosen place's name; keep every other word and constraint. "
                  "Answer as JSON: {\"rewrite\": \"...\"}.")
        user = (f"Map regions:\n{_map_description(world)}\n\nInstruction: {instruction}\n"
                f"Unclear phrase: \"{issue.text}\"\nUser's answer: {answer}\nChosen place: {name} ({region})")
        try:
            text = self._ask(system, user, _REWRITE_SCHEMA, "rewrite",
                             lambda value: rewrite_problem(instruction, embedded, value, world, self.ground))
        except LLMError as error:
            if not may_fall_back(error, self.model):
                raise
            return DraftedRewrite(embedded, warnings=(f"LLM rewrite rejected ({error}); used '{embedded}'",))
        return DraftedRewrite(text)
