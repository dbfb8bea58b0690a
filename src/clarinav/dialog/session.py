"""The whole pipeline of the paper's framework figure as one explicit state machine.

instruction -> ambiguity check -> (clarifying questions, rewrite, check again) -> preference check
(memory, else ask, rewrite, remember) -> translate -> say it back and confirm -> plan.

States are `State`; every allowed move is listed in `TRANSITIONS` and made by `_go`, so the diagram in
docs/dialog.md is the code. Waiting states wait for `reply`; the others run at once. The session keeps
only JSON-ready data, so `to_state()` / `from_state()` let a server store it between requests.
"""

from __future__ import annotations

import enum
from typing import Any

from clarinav.dialog.answers import Reading, read_region_answer, read_yes_no
from clarinav.dialog.clarifier import Clarifier, EmbeddedClarifier, LLMClarifier
from clarinav.dialog.events import Error, Event, Infeasible, PlanEvent, Question, Spec
from clarinav.dialog.issues import Issue, clarification_issues, preference_issues
from clarinav.dialog.wording import clarify_question, embedded_rewrite, head_phrase, preference_question
from clarinav.errors import InputError
from clarinav.memory import PreferenceStore
from clarinav.world import World

STATE_VERSION = 1
DEFAULT_MAX_QUESTIONS = 3


class State(enum.Enum):
    AWAIT_INSTRUCTION = "await_instruction"
    CHECK_AMBIGUITY = "check_ambiguity"
    AWAIT_CLARIFICATION = "await_clarification"
    CHECK_PREFERENCE = "check_preference"
    AWAIT_PREFERENCE = "await_preference"
    TRANSLATE = "translate"
    AWAIT_CONFIRMATION = "await_confirmation"
    PLAN = "plan"
    DONE = "done"
    FAILED = "failed"


TRANSITIONS: dict[State, frozenset[State]] = {
    State.AWAIT_INSTRUCTION: frozenset({State.CHECK_AMBIGUITY, State.AWAIT_INSTRUCTION}),
    State.CHECK_AMBIGUITY: frozenset({State.AWAIT_CLARIFICATION, State.CHECK_AMBIGUITY, State.CHECK_PREFERENCE,
                                      State.FAILED}),
    State.AWAIT_CLARIFICATION: frozenset({State.CHECK_AMBIGUITY, State.AWAIT_CLARIFICATION, State.FAILED}),
    State.CHECK_PREFERENCE: frozenset({State.AWAIT_PREFERENCE, State.CHECK_PREFERENCE, State.TRANSLATE,
                                       State.FAILED}),
    State.AWAIT_PREFERENCE: frozenset({State.CHECK_PREFERENCE, State.AWAIT_PREFERENCE, State.FAILED}),
    State.TRANSLATE: frozenset({State.AWAIT_CONFIRMATION, State.PLAN, State.AWAIT_INSTRUCTION, State.FAILED}),
    State.AWAIT_CONFIRMATION: frozenset({State.PLAN, State.AWAIT_INSTRUCTION, State.AWAIT_CONFIRMATION,
                                         State.FAILED}),
    State.PLAN: frozenset({State.DONE, State.FAILED}),
    State.DONE: frozenset(),
    State.FAILED: frozenset(),
}
WAITING = frozenset({State.AWAIT_INSTRUCTION, State.AWAIT_CLARIFICATION, State.AWAIT_PREFERENCE,
                     State.AWAIT_CONFIRMATION})
FINAL = frozenset({State.DONE, State.FAILED})
REPHRASE = "Please tell me again what I should do, in other words."

_DEFAULT_DETECTOR: list[Any] = []


def default_detector() -> Any:
    """The project's ambiguity detector, loaded (or trained, with a progress bar) once per process."""
    if not _DEFAULT_DETECTOR:
        from clarinav.language.ambiguity import AmbiguityDetector

        _DEFAULT_DETECTOR.append(AmbiguityDetector.load_default())
    return _DEFAULT_DETECTOR[0]


class DialogSession:
    """One user's conversation about one instruction on one world; see the module docstring."""

    def __init__(self, world: World, user: str, *, store: PreferenceStore, detector: Any = None,
                 translator: Any = None, llm: Any = None, max_questions: int = DEFAULT_MAX_QUESTIONS,
                 confirm: bool = True) -> None:
        if not isinstance(user, str) or not user.strip():
            raise InputError("a dialog needs a user name")
        if max_questions < 1:
            raise InputError(f"max_questions must be at least 1, got {max_questions}")
        self.world, self.user, self.store = world, user.strip(), store
        self._detector, self.translator = detector, translator
        self.clarifier: Clarifier = LLMClarifier(llm) if llm is not None else EmbeddedClarifier()
        self.max_questions, self.confirm = max_questions, confirm
        self.state = State.AWAIT_INSTRUCTION
        self.instruction = ""        # what the user first said (or said again after a "no")
        self.text = ""               # the instruction as rewritten so far
        self.pending: Issue | None = None
        self.options: tuple[str, ...] = ()
        self.asked = {"clarify": 0, "preference": 0, "confirm": 0}
        self.carried = ""            # later parts of the last answer, for the next unclear phrase
        self.spec: dict[str, str] | None = None
        self.ambiguity: list[float] = []   # detector likelihood of each version of the instruction
        self.rewrites: list[str] = []
        self.remembered: list[dict[str, Any]] = []
        self.warnings: list[str] = []
        self.plan: Any = None              # the last Plan (not part of the stored state)
        self._events: list[Event] = []

    # ---- public API ---------------------------------------------------------------------------------
    @property
    def finished(self) -> bool:
        return self.state in FINAL

    @property
    def detector(self) -> Any:
        if self._detector is None:
            self._detector = default_detector()
        return self._detector

    def start(self, instruction: str) -> list[Event]:
        """Take the instruction and run until the session needs the user (or ends)."""
        if self.state is not State.AWAIT_INSTRUCTION or self.instruction:
            raise InputError("this dialog has already started; send replies with reply()")
        return self.reply(instruction)

    def reply(self, text: str) -> list[Event]:
        """Take the user's next turn (an instruction, an answer, yes/no) and run until the next wait."""
        if self.finished:
            raise InputError("this dialog is finished; start a new one")
        self._events = []
        handler = {State.AWAIT_INSTRUCTION: self._on_instruction, State.AWAIT_CLARIFICATION: self._on_clarification,
                   State.AWAIT_PREFERENCE: self._on_preference,
                   State.AWAIT_CONFIRMATION: self._on_confirmation}[self.state]
        handler(" ".join(str(text).split()))
        self._run()
        return self._events

    # ---- the machine ----------------------------------------------------------------------------------
    def _go(self, state: State) -> None:
        if state not in TRANSITIONS[self.state]:
            raise RuntimeError(f"dialog transition {self.state.name} -> {state.name} is not allowed")
        self.state = state

    def _run(self) -> None:
        steps = {State.CHECK_AMBIGUITY: self._check_ambiguity, State.CHECK_PREFERENCE: self._check_preference,
                 State.TRANSLATE: self._translate, State.PLAN: self._plan}
        while self.state not in WAITING and self.state not in FINAL:
            steps[self.state]()

    def _say(self, event: Event) -> None:
        self._events.append(event)

    def _ask(self, question: Question, state: State, issue: Issue | None = None) -> None:
        self.asked[question.kind] += 1
        self.pending, self.options = issue, question.options
        self._say(question)
        self._go(state)

    def _fail(self, reason: str) -> None:
        self._say(Infeasible(reason))
        self.pending = None
        self._go(State.FAILED)

    def _out_of_questions(self, kind: str) -> bool:
        return self.asked[kind] >= self.max_questions

    # ---- waiting states ---------------------------------------------------------------------------------
    def _on_instruction(self, text: str) -> None:
        from clarinav.language.ambiguity import clean_instruction

        try:
            cleaned = clean_instruction(text)
        except InputError as error:
            self._say(Error(error.message))
            self._say(Question(REPHRASE, "clarify"))
            self._go(State.AWAIT_INSTRUCTION)
            return
        self.instruction = self.text = cleaned
        self.asked = {"clarify": 0, "preference": 0, "confirm": 0}
        self.carried, self.spec, self.pending, self.options = "", None, None, ()
        self._go(State.CHECK_AMBIGUITY)

    def _on_clarification(self, answer: str) -> None:
        issue = self.pending
        assert issue is not None
        reading = read_region_answer(answer, self.options, self.world, head_phrase(issue.text))
        insisted = [r for r in reading.outside if r in issue.avoided]
        if reading.chosen is None and not reading.narrowed and len(insisted) == 1:
            reading = Reading(insisted[0])
        if reading.chosen is None:
            if self._out_of_questions("clarify"):
                self._fail(f"I still do not know what '{issue.text}' means after {self.asked['clarify']} "
                           "questions")
                return
            question = clarify_question(issue, self.world, reading.narrowed or self.options, True,
                                        reading.outside)
            self._ask(question, State.AWAIT_CLARIFICATION, issue)
            return
        self._rewrite(issue, reading.chosen, answer)
        self.carried = reading.rest
        self._go(State.CHECK_AMBIGUITY)

    def _on_preference(self, answer: str) -> None:
        issue = self.pending
        assert issue is not None and issue.key is not None
        reading = read_region_answer(answer, self.options, self.world, head_phrase(issue.text))
        if reading.chosen is None:
            if self._out_of_questions("preference"):
                self._fail(f"I still do not know {issue.text} after {self.asked['preference']} questions")
                return
            question = preference_question(issue, self.world, reading.narrowed or self.options, True,
                                           reading.outside)
            self._ask(question, State.AWAIT_PREFERENCE, issue)
            return
        stored = self.store.set(self.user, issue.key, [reading.chosen], self.world.name, answer)
        self.remembered.append(stored.to_dict())
        self._rewrite(issue, reading.chosen, answer)
        self._go(State.CHECK_PREFERENCE)

    def _on_confirmation(self, answer: str) -> None:
        verdict = read_yes_no(answer)
        if verdict is True:
            self._go(State.PLAN)
        elif verdict is False:
            self.instruction = ""
            self._ask(Question(REPHRASE, "clarify"), State.AWAIT_INSTRUCTION)
        elif self._out_of_questions("confirm"):
            self._fail("I did not get a yes or a no to the specification")
        else:
            self._ask(Question("Sorry, please answer yes or no: shall I do this?", "confirm"),
                      State.AWAIT_CONFIRMATION)

    # ---- running states -------------------------------------------------------------------------------
    def _check_ambiguity(self) -> None:
        from clarinav.language import ground

        self.ambiguity.append(self.detector.analyze(self.text, self.world).ambiguity)
        issues = clarification_issues(ground(self.text, self.world), self.world)
        if not issues:
            self.carried = ""
            self._go(State.CHECK_PREFERENCE)
            return
        issue = issues[0]
        carried = read_region_answer(self.carried, issue.candidates, self.world, head_phrase(issue.text)) \
            if self.carried else None
        if carried is not None and carried.chosen is not None:
            self._rewrite(issue, carried.chosen, self.carried)
            self.carried = carried.rest
            self._go(State.CHECK_AMBIGUITY)
            return
        self.carried = ""
        if self._out_of_questions("clarify"):
            self._fail(f"'{issue.text}' is still unclear after {self.asked['clarify']} questions")
            return
        drafted = self.clarifier.question(self.text, issue, self.world)
        self.warnings.extend(drafted.warnings)
        self._ask(drafted.question, State.AWAIT_CLARIFICATION, issue)

    def _check_preference(self) -> None:
        from clarinav.language import ground

        issues = preference_issues(ground(self.text, self.world), self.world)
        if not issues:
            self._go(State.TRANSLATE)
            return
        issue = issues[0]
        known = self._remembered_region(issue)
        if known is not None:
            self.text = embedded_rewrite(self.text, issue, (known,), self.world)
            self.rewrites.append(self.text)
            self._go(State.CHECK_PREFERENCE)
            return
        if self._out_of_questions("preference"):
            self._fail(f"I still do not know {issue.text} after {self.asked['preference']} questions")
            return
        drafted = self.clarifier.question(self.text, issue, self.world)
        self.warnings.extend(drafted.warnings)
        self._ask(drafted.question, State.AWAIT_PREFERENCE, issue)

    def _remembered_region(self, issue: Issue) -> str | None:
        """The region this user's memory gives for the issue on this world; the map's only option needs none."""
        if len(issue.candidates) == 1:
            return issue.candidates[0]
        stored = self.store.get(self.user, issue.key or issue.text, self.world.name)
        if stored is None or len(stored.regions) != 1 or not self.world.has(stored.regions[0]):
            return None
        return stored.regions[0]

    def _rewrite(self, issue: Issue, region: str, answer: str) -> None:
        drafted = self.clarifier.rewrite(self.text, issue, region, answer, self.world)
        self.warnings.extend(drafted.warnings)
        self.text = drafted.rewrite
        self.rewrites.append(self.text)

    def _translate(self) -> None:
        from clarinav.language.translate import TranslationError, translate

        try:
            translation = translate(self.text, self.world, translator=self.translator)
        except TranslationError as error:
            self._say(Error(f"I could not turn '{self.text}' into a task: {error.message}"))
            if self._out_of_questions("clarify"):
                self._fail(f"I could not understand '{self.text}'")
                return
            self.instruction = ""
            self._ask(Question(REPHRASE, "clarify"), State.AWAIT_INSTRUCTION)
            return
        self.warnings.extend(translation.warnings)
        self.spec = {"ltl": translation.ltl, "english": translation.english}
        self._say(Spec(translation.ltl, translation.english))
        if self.confirm:
            self._ask(Question("Shall I do that? (yes/no)", "confirm"),
                      State.AWAIT_CONFIRMATION)
        else:
            self._go(State.PLAN)

    def _plan(self) -> None:
        from clarinav.planning import plan

        assert self.spec is not None
        self.plan = plan(self.world, self.spec["ltl"])
        self.warnings.extend(self.plan.warnings)
        if not self.plan.satisfiable:
            self._fail(f"no path satisfies {self.spec['ltl']}: {self.plan.reason}")
            return
        self._say(PlanEvent(self.plan.to_json()))
        self._go(State.DONE)

    # ---- persistence --------------------------------------------------------------------------------------
    def to_state(self) -> dict[str, Any]:
        """Everything needed to resume, as JSON-ready data (the detector, translator and LLM are not stored)."""
        return {"version": STATE_VERSION, "world": self.world.name, "user": self.user, "state": self.state.value,
                "instruction": self.instruction, "text": self.text,
                "pending": None if self.pending is None else self.pending.to_json(), "options": list(self.options),
                "asked": dict(self.asked), "carried": self.carried, "spec": self.spec,
                "max_questions": self.max_questions, "confirm": self.confirm, "ambiguity": list(self.ambiguity),
                "rewrites": list(self.rewrites), "remembered": list(self.remembered),
                "warnings": list(self.warnings)}

    @classmethod
    def from_state(cls, state: dict[str, Any], world: World, *, store: PreferenceStore, detector: Any = None,
                   translator: Any = None, llm: Any = None) -> DialogSession:
        """Resume a session saved by `to_state` (InputError when the state is not one, or for another world)."""
        try:
            if state["version"] != STATE_VERSION:
                raise InputError(f"dialog state version {state['version']} is not {STATE_VERSION}")
            if state["world"] != world.name:
                raise InputError(f"dialog state is for world '{state['world']}', not '{world.name}'")
            session = cls(world, state["user"], store=store, detector=detector, translator=translator, llm=llm,
                          max_questions=int(state["max_questions"]), confirm=bool(state["confirm"]))
            session.state = State(state["state"])
            session.instruction, session.text = str(state["instruction"]), str(state["text"])
            session.pending = None if state["pending"] is None else Issue.from_json(state["pending"])
            session.options = tuple(state["options"])
            session.asked = {kind: int(state["asked"][kind]) for kind in ("clarify", "preference", "confirm")}
            session.carried = str(state["carried"])
            session.spec = None if state["spec"] is None else {"ltl": state["spec"]["ltl"],
                                                               "english": state["spec"]["english"]}
            session.ambiguity = [float(x) for x in state["ambiguity"]]
            session.rewrites = [str(x) for x in state["rewrites"]]
            session.remembered = list(state["remembered"])
            session.warnings = [str(x) for x in state["warnings"]]
        except (KeyError, TypeError, ValueError) as error:
            raise InputError(f"not a dialog state: {error}") from error
        unknown = [r for r in session.options if not world.has(r)]
        if unknown:
            raise InputError(f"dialog state names regions not in '{world.name}': {', '.join(unknown)}")
        return session
