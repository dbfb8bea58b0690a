"""A conversation with the robot as one explicit state machine: errand after errand, from where it stands.

One errand follows the paper's framework figure: instruction -> ambiguity check -> (clarifying questions,
rewrite, check again) -> preference check (memory, else ask, rewrite, remember) -> translate -> say it
back and confirm -> plan from where the robot is. After a plan, an infeasible answer or a cancelled
request the session waits for the next instruction; it ends only when told to (`end()`, or "exit",
"quit", "bye"), so `finished` means the conversation is over.

States are `State`; every allowed move is listed in `TRANSITIONS` and made by `_go`, so the table in
docs/dialog.md is the code. Waiting states wait for `reply`; the others run at once. The session keeps
only JSON-ready data (the robot's trail and the errands included), so `to_state()` / `from_state()` let a
server store it between requests.
"""

from __future__ import annotations

import enum
from dataclasses import replace
from typing import TYPE_CHECKING, Any

from clarinav.dialog.answers import Reading, read_region_answer, read_yes_no
from clarinav.dialog.clarifier import Clarifier, EmbeddedClarifier, LLMClarifier
from clarinav.dialog.control import EVERYTHING, Command, read_command, read_correction
from clarinav.dialog.conversation import Choice, Errand, Place, plan_end
from clarinav.dialog.events import Error, Event, Infeasible, Info, PlanEvent, Question, Spec
from clarinav.dialog.issues import Issue
from clarinav.dialog.references import follow_up, name_of, places_in_words, recall
from clarinav.dialog.understanding import Detector, Reader, Understanding
from clarinav.dialog.wording import clarify_question, embedded_rewrite, preference_question
from clarinav.errors import InputError
from clarinav.language.text import clean_instruction, tokenize
from clarinav.memory import PreferenceStore
from clarinav.timing import phase
from clarinav.world import World

if TYPE_CHECKING:
    from clarinav.language import Mention
    from clarinav.language.translate import Translation, Translator
    from clarinav.llm import ChatModel
    from clarinav.ltl import Formula
    from clarinav.planning import Plan

STATE_VERSION = 2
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
    ENDED = "ended"


S = State
TRANSITIONS: dict[State, frozenset[State]] = {
    # instruction, correction -> check; info, bad text -> wait again; ambiguous position or correction -> ask;
    # "exit" / end() -> over (an errand in progress is first dropped, through the cancel move to this state)
    S.AWAIT_INSTRUCTION: frozenset({S.CHECK_AMBIGUITY, S.AWAIT_INSTRUCTION, S.AWAIT_CLARIFICATION, S.ENDED}),
    # unclear phrase -> ask; settled by memory of the answer or the conversation -> check again; budget out
    S.CHECK_AMBIGUITY: frozenset({S.AWAIT_CLARIFICATION, S.CHECK_AMBIGUITY, S.CHECK_PREFERENCE,
                                  S.AWAIT_INSTRUCTION}),
    # usable answer -> check again; unusable -> follow-up; position answered, cancel, budget out -> wait
    S.AWAIT_CLARIFICATION: frozenset({S.CHECK_AMBIGUITY, S.AWAIT_CLARIFICATION, S.AWAIT_INSTRUCTION}),
    S.CHECK_PREFERENCE: frozenset({S.AWAIT_PREFERENCE, S.CHECK_PREFERENCE, S.TRANSLATE, S.AWAIT_INSTRUCTION}),
    S.AWAIT_PREFERENCE: frozenset({S.CHECK_PREFERENCE, S.AWAIT_PREFERENCE, S.AWAIT_INSTRUCTION}),
    # spec -> confirm or plan; untranslatable -> "tell me again" or give up
    S.TRANSLATE: frozenset({S.AWAIT_CONFIRMATION, S.PLAN, S.AWAIT_INSTRUCTION}),
    # yes -> plan; no, cancel -> wait; a correction of the spec -> check the corrected text (or ask which)
    S.AWAIT_CONFIRMATION: frozenset({S.PLAN, S.AWAIT_INSTRUCTION, S.AWAIT_CONFIRMATION, S.CHECK_AMBIGUITY,
                                     S.AWAIT_CLARIFICATION}),
    # plan or no path: the errand is over, the conversation goes on
    S.PLAN: frozenset({S.AWAIT_INSTRUCTION}),
    S.ENDED: frozenset(),
}
del S
WAITING = frozenset({State.AWAIT_INSTRUCTION, State.AWAIT_CLARIFICATION, State.AWAIT_PREFERENCE,
                     State.AWAIT_CONFIRMATION})
MAX_LISTED = 6
REPHRASE = "Please tell me again what I should do, in other words."
NEXT = "What shall I do next?"
UNSURE = "I am not sure I understood. Is this what you mean? (yes/no)"

_DEFAULT_DETECTOR: list[Detector] = []


def default_detector() -> Detector:
    """The project's ambiguity detector, loaded (or trained, with a progress bar) once per process."""
    if not _DEFAULT_DETECTOR:
        from clarinav.language.ambiguity import AmbiguityDetector

        _DEFAULT_DETECTOR.append(AmbiguityDetector.load_default())
    return _DEFAULT_DETECTOR[0]


def plan_from(world: World, formula: Formula, place: Place) -> Plan:
    """Plan `formula` with the robot at `place` instead of the map's start."""
    from clarinav.planning import plan

    return plan(world, formula, start_region=place.region, start_point=place.point)


class DialogSession:
    """One user's conversation with the robot on one world; see the module docstring."""

    def __init__(self, world: World, user: str, *, store: PreferenceStore, detector: Detector | None = None,
                 translator: Translator | None = None, llm: ChatModel | None = None,
                 max_questions: int = DEFAULT_MAX_QUESTIONS, confirm: bool = True,
                 position: str | None = None) -> None:
        if not isinstance(user, str) or not user.strip():
            raise InputError("a dialog needs a user name")
        if max_questions < 1:
            raise InputError(f"max_questions must be at least 1, got {max_questions}")
        self.world, self.user, self.store = world, user.strip(), store
        self._detector, self.translator = detector, translator
        self.reader = Reader(world)
        self.clarifier: Clarifier = LLMClarifier(llm, self.reader.ground) if llm is not None else EmbeddedClarifier()
        self.max_questions, self.confirm = max_questions, confirm
        self.state = State.AWAIT_INSTRUCTION
        self.instruction = ""        # what the user said for the errand in progress (or the last one)
        self.text = ""               # the instruction as rewritten so far
        self.pending: Issue | None = None
        self.options: tuple[str, ...] = ()
        self.question: Question | None = None   # the question the session waits on, said again after an info
        self.asked = {"clarify": 0, "preference": 0, "confirm": 0}
        self.carried = ""            # later parts of the last answer, for the next unclear phrase
        self.spec: dict[str, str] | None = None   # the settled task as said back: its LTL text and English
        self.task: Formula | None = None          # the same task as a formula, what the planner reads
        self.versions: list[str] = []      # each version of an instruction checked for ambiguity, in order
        self.rewrites: list[str] = []
        self.remembered: list[dict[str, Any]] = []
        self.warnings: list[str] = []
        self.trail: list[Place] = [Place.start_of(world) if position is None else Place.centre_of(world, position)]
        self.errands: list[Errand] = []
        self.choices: list[Choice] = []    # phrases settled in the errand in progress
        self.errand_start: Place = self.trail[-1]
        self.fresh = False                 # the last turn ended an errand: a correction may replace it
        self.plan: Plan | None = None      # the last Plan (not part of the stored state)
        self.plans: list[dict[str, Any]] = []   # this object's plans, in order (not stored: the server keeps them)
        self._events: list[Event] = []

    # ---- public API ---------------------------------------------------------------------------------
    @property
    def finished(self) -> bool:
        """True once the conversation ended (`end()`, "exit", "quit", "bye"); errands do not end it."""
        return self.state is State.ENDED

    @property
    def position(self) -> Place:
        """Where the robot is: the end of the last plan, or where the user said it is."""
        return self.trail[-1]

    @property
    def outcome(self) -> str | None:
        """How the last errand ended: "plan", "infeasible", "cancelled", "corrected", or None (none did)."""
        return self.errands[-1].outcome if self.errands else None

    @property
    def busy(self) -> bool:
        """An errand is in progress (the session waits on a question about it)."""
        return self.state is not State.AWAIT_INSTRUCTION and not self.finished

    @property
    def detector(self) -> Detector:
        if self._detector is None:
            self._detector = default_detector()
        return self._detector

    @property
    def ambiguity(self) -> list[float]:
        """The detector's ambiguity likelihood of each version in `versions` (the paper's before/after
        measure), computed when read: the map, not the likelihood, decides what the session asks."""
        return [self.reader.likelihood(self.detector, text) for text in self.versions]

    def start(self, instruction: str) -> list[Event]:
        """Take the first instruction and run until the session needs the user."""
        if self.state is not State.AWAIT_INSTRUCTION or self.instruction or self.errands:
            raise InputError("this dialog has already started; send replies with reply()")
        return self.reply(instruction)

    def reply(self, text: str) -> list[Event]:
        """Take the user's next turn (an instruction, an answer, yes/no, a control word) and run until the
        next wait."""
        if self.finished:
            raise InputError("this conversation has ended; start a new one")
        self._events = []
        said = " ".join(str(text).split())
        fresh, self.fresh = self.fresh, False
        command = read_command(said)
        correction = read_correction(said) if fresh or self.state is State.AWAIT_CONFIRMATION else None
        if command is not None:
            self._on_command(command)
        elif correction is not None:
            self._on_correction(correction)
        else:
            {State.AWAIT_INSTRUCTION: self._on_instruction, State.AWAIT_CLARIFICATION: self._on_clarification,
             State.AWAIT_PREFERENCE: self._on_preference,
             State.AWAIT_CONFIRMATION: self._on_confirmation}[self.state](said)
        self._run()
        return self._events

    def end(self) -> list[Event]:
        """End the conversation (an errand in progress is dropped); later replies raise InputError."""
        if self.finished:
            return []
        self._events = []
        self._on_command(Command("end"))
        return self._events

    # ---- the machine ----------------------------------------------------------------------------------
    def _go(self, state: State) -> None:
        if state not in TRANSITIONS[self.state]:
            raise RuntimeError(f"dialog transition {self.state.name} -> {state.name} is not allowed")
        self.state = state

    def _run(self) -> None:
        steps = {State.CHECK_AMBIGUITY: self._check_ambiguity, State.CHECK_PREFERENCE: self._check_preference,
                 State.TRANSLATE: self._translate, State.PLAN: self._plan}
        while self.state not in WAITING and not self.finished:
            steps[self.state]()

    def _say(self, event: Event) -> None:
        self._events.append(event)

    def _ask(self, question: Question, state: State, issue: Issue | None = None) -> None:
        self.asked[question.kind] += 1
        self.pending, self.options, self.question = issue, question.options, question
        self._say(question)
        self._go(state)

    def _close(self, outcome: str, end: Place | None = None, ongoing: bool = False) -> None:
        """The errand in progress is over: record it and wait for the next instruction."""
        self.errands.append(Errand(self.instruction, self.text, self.errand_start, outcome,  # type: ignore[arg-type]
                                   self.spec["ltl"] if self.spec else None, end, self._goals(),
                                   tuple(self.choices), ongoing))
        self.pending, self.options, self.question, self.carried = None, (), None, ""
        self._go(State.AWAIT_INSTRUCTION)

    def _goals(self) -> tuple[str, ...]:
        return self.reader.understand(self.text, self.errand_start.region).goals if self.text else ()

    def _fail(self, reason: str) -> None:
        self._say(Infeasible(reason))
        self._close("infeasible")

    def _out_of_questions(self, kind: str) -> bool:
        return self.asked[kind] >= self.max_questions

    def _begin(self, instruction: str, text: str, start: Place, choices: tuple[Choice, ...] = ()) -> None:
        """Start an errand from `start` with `text` (the instruction with the conversation's references
        named); the question budget is per errand."""
        self.instruction, self.text, self.errand_start = instruction, text, start
        if text != instruction:
            self.rewrites.append(text)
        self.asked = {"clarify": 0, "preference": 0, "confirm": 0}
        self.carried, self.spec, self.task, self.pending, self.options, self.question = "", None, None, None, (), None
        self.choices = list(choices)
        self._go(State.CHECK_AMBIGUITY)

    # ---- control words ----------------------------------------------------------------------------------
    def _on_command(self, command: Command) -> None:
        handler = {"cancel": self._cancel, "end": self._end, "where": self._where, "memory": self._memory,
                   "forget": self._forget, "set_position": self._set_position}[command.kind]
        handler(command.phrase)

    def _again(self) -> None:
        """After an answer to a side question, the pending question is asked again (not counted)."""
        if self.question is not None:
            self._say(self.question)
        self._go(self.state)

    def _cancel(self, _: str) -> None:
        if self.pending is not None and self.pending.kind == "position":
            self.pending, self.options, self.question = None, (), None
            self._say(Info("cancelled", f"OK, I stay in {name_of(self.position.region, self.world)}.",
                           {"region": self.position.region}))
            self._go(State.AWAIT_INSTRUCTION)
            return
        if self.busy:
            self._say(Info("cancelled", f"OK, I dropped '{self.instruction}'. {NEXT}",
                           {"instruction": self.instruction}))
            self._close("cancelled")
            return
        last = self.errands[-1] if self.errands else None
        if last is not None and last.outcome == "plan" and last.ongoing:
            self._say(Info("cancelled", f"OK, I stopped '{last.instruction}'; I am in "
                                        f"{name_of(self.position.region, self.world)}.",
                           {"instruction": last.instruction, "region": self.position.region}))
        else:
            self._say(Info("cancelled", "There is nothing to cancel.", {}))
        self._go(State.AWAIT_INSTRUCTION)

    def _end(self, _: str) -> None:
        if self.busy:
            self._close("cancelled")
        self._say(Info("ended", "Goodbye.", {"errands": len(self.errands), "region": self.position.region}))
        self._go(State.ENDED)

    def _where(self, _: str) -> None:
        place = self.position
        self._say(Info("position", f"I am in {name_of(place.region, self.world)}.",
                       {"region": place.region, "point": list(place.point)}))
        self._again()

    def _memory(self, _: str) -> None:
        remembered = self.store.list(self.user, self.world.name)
        if not remembered:
            text = f"I remember nothing about you on the map '{self.world.name}' yet."
        else:
            text = "I remember: " + "; ".join(
                f"your {p.key} is {' or '.join(name_of(r, self.world) for r in p.regions if self.world.has(r))}"
                for p in remembered) + "."
        self._say(Info("memory", text, {"preferences": [{"key": p.key, "regions": list(p.regions)}
                                                        for p in remembered]}))
        self._again()

    def _forget(self, phrase: str) -> None:
        from clarinav.memory import normalise_key

        if phrase.lower() in EVERYTHING:
            removed = self.store.forget(self.user, world=self.world.name)
            self._say(Info("forgotten", f"I forgot everything you told me on this map ({removed} preferences).",
                           {"keys": [], "removed": removed}))
            self._again()
            return
        mentions = self.reader.ground(phrase).preferences
        try:
            key = normalise_key(mentions[0].preference_key or mentions[0].text) if mentions \
                else normalise_key(phrase)
        except InputError:
            key = ""
        removed = self.store.forget(self.user, key, self.world.name) if key else 0
        said = phrase.replace("my ", "your ", 1)
        text = f"I forgot {said}." if removed else f"I did not remember {said}."
        self._say(Info("forgotten", text, {"keys": [key] if key else [], "removed": removed}))
        self._again()

    def _set_position(self, phrase: str) -> None:
        if self.busy:
            self._say(Error("I am in the middle of an errand; say 'cancel' first to move me."))
            self._again()
            return
        mentions = [m for m in self.reader.ground(phrase).mentions if m.status in ("resolved", "ambiguous", "preference")]
        if len(mentions) == 1 and mentions[0].status == "resolved":
            region = mentions[0].candidates[0]
            if region in self.world.forbidden:
                self._say(Error(f"I cannot be in {name_of(region, self.world)}: it is forbidden on this map."))
            else:
                self._moved_to(region)
            self._go(State.AWAIT_INSTRUCTION)
            return
        if mentions and mentions[0].candidates:
            m = mentions[0]
            allowed = tuple(r for r in m.candidates if r not in self.world.forbidden) or m.candidates
            issue = Issue("position", m.text, 0, len(m.text), allowed, "ambiguous", head=m.text)
            self._ask(clarify_question(issue, self.world), State.AWAIT_CLARIFICATION, issue)
            return
        self._say(Error(f"I don't know a place called '{phrase}' on this map."))
        self._go(State.AWAIT_INSTRUCTION)

    def _moved_to(self, region: str) -> None:
        self.trail.append(Place.centre_of(self.world, region))
        self._say(Info("position", f"OK, I am in {name_of(region, self.world)} now.",
                       {"region": region, "point": list(self.position.point)}))

    # ---- corrections ---------------------------------------------------------------------------------------
    def _on_correction(self, correction: Command) -> None:
        """Replace what was just specified or planned: re-planned from the same place."""
        if self.state is State.AWAIT_CONFIRMATION:
            self.pending, self.options, self.question = None, (), None
            target = Errand(self.instruction, self.text, self.errand_start, "corrected", None, None,
                            self._goals(), tuple(self.choices))
        else:
            target = self.errands[-1]
            if target.outcome == "plan":
                self.trail.pop()
            self.errands[-1] = target.superseded()
        if correction.phrase and not _names_a_place(correction.phrase):
            self._say(Info("correction", f"OK, instead: {correction.phrase}", {"instruction": correction.phrase}))
            self._begin_from(correction.phrase, target.start)
            return
        choice = target.choices[-1] if target.choices else _goal_choice(target, self.world)
        mention = self._mention_of(target.text, choice.chosen) if choice else None
        if choice is None or mention is None:
            self._say(Error("I do not know which place to change; please say the whole instruction again."))
            self._go(State.AWAIT_INSTRUCTION)
            return
        others = tuple(r for r in choice.options if r != choice.chosen)
        issue = Issue("clarify", mention.text, mention.start, mention.end, choice.options, "ambiguous",
                      head=choice.head, key=choice.key)
        region = None
        if correction.phrase and not _asks_for_other(correction.phrase):
            reading = read_region_answer(correction.phrase, choice.options, self.world, choice.head)
            region = reading.chosen
            others = reading.narrowed or others
            if region is None and not reading.narrowed:
                named = [m for m in self.reader.ground(correction.phrase).mentions if m.candidates]
                if named and named[0].status == "resolved":
                    region = named[0].candidates[0]
                elif named:
                    others = tuple(r for r in named[0].candidates if r != choice.chosen) or others
        elif len(others) == 1:
            region = others[0]
        kept = tuple(c for c in target.choices if c != choice)
        self.instruction, self.text, self.errand_start, self.choices = target.instruction, target.text, \
            target.start, list(kept)
        self.asked = {"clarify": 0, "preference": 0, "confirm": 0}
        self.spec, self.task, self.carried = None, None, ""
        if region is None:
            if not others:
                self._say(Error(f"There is no other place for '{choice.phrase}' on this map."))
                self._close("infeasible")
                return
            issue = replace(issue, candidates=others)
            listed = " or ".join(name_of(r, self.world) for r in others[:MAX_LISTED])
            more = f" or one of the other {len(others) - MAX_LISTED} places" if len(others) > MAX_LISTED else ""
            self._ask(Question(f"Which one do you mean instead of {name_of(choice.chosen, self.world)}: "
                               f"{listed}{more}?", "clarify", others), State.AWAIT_CLARIFICATION, issue)
            return
        if choice.kind == "preference" and choice.key:
            self.store.set(self.user, choice.key, [region], self.world.name, correction.phrase)
        self._say(Info("correction", f"OK, {name_of(region, self.world)} instead of "
                                     f"{name_of(choice.chosen, self.world)}.",
                       {"replaced": choice.chosen, "region": region}))
        self.choices.append(replace(choice, chosen=region))
        self._embedded_rewrite(issue, region)
        self._go(State.CHECK_AMBIGUITY)

    def _mention_of(self, text: str, region: str) -> Mention | None:
        found = [m for m in self.reader.ground(text).mentions
                 if m.status == "resolved" and not m.negated and m.candidates == (region,)]
        return found[-1] if found else None

    # ---- waiting states ---------------------------------------------------------------------------------
    def _on_instruction(self, text: str) -> None:
        try:
            cleaned = clean_instruction(text)
        except InputError as error:
            self._say(Error(error.message))
            self._say(Question(REPHRASE, "clarify"))
            self._go(State.AWAIT_INSTRUCTION)
            return
        self._begin_from(cleaned, self.position)

    def _begin_from(self, instruction: str, start: Place) -> None:
        trail = [*self.trail[:-1], start] if start != self.position else self.trail
        text = places_in_words(follow_up(instruction, self.errands, self.world, self.reader.ground), trail,
                               self.world)
        self._begin(instruction, text, start)

    def _on_clarification(self, answer: str) -> None:
        issue = self.pending
        assert issue is not None
        reading = self._read_answer(answer, issue)
        if reading.chosen is None:
            if self._out_of_questions("clarify"):
                self._fail(f"I still do not know what '{issue.text}' means after {self.asked['clarify']} "
                           "questions")
                return
            question = clarify_question(issue, self.world, reading.narrowed or self.options, True,
                                        reading.outside)
            self._ask(question, State.AWAIT_CLARIFICATION, issue)
            return
        if issue.kind == "position":
            self.pending, self.options, self.question = None, (), None
            self._moved_to(reading.chosen)
            self._go(State.AWAIT_INSTRUCTION)
            return
        self.choices.append(Choice("clarify", issue.text, issue.head, issue.candidates, reading.chosen, issue.key))
        self._rewrite(issue, reading.chosen, answer)
        self.carried = reading.rest
        self._go(State.CHECK_AMBIGUITY)

    def _on_preference(self, answer: str) -> None:
        issue = self.pending
        assert issue is not None and issue.key is not None
        reading = self._read_answer(answer, issue)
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
        self.choices.append(Choice("preference", issue.text, issue.head, (*issue.candidates, *issue.avoided),
                                   reading.chosen, issue.key))
        self._rewrite(issue, reading.chosen, answer)
        self._go(State.CHECK_PREFERENCE)

    def _on_confirmation(self, answer: str) -> None:
        verdict = read_yes_no(answer)
        if verdict is True:
            self._go(State.PLAN)
        elif verdict is False:
            self.pending, self.options, self.question = None, (), None
            self._say(Question(REPHRASE, "clarify"))
            self._close("cancelled")
        elif self._out_of_questions("confirm"):
            self._fail("I did not get a yes or a no to the specification")
        else:
            self._ask(Question("Sorry, please answer yes or no: shall I do this?", "confirm"),
                      State.AWAIT_CONFIRMATION)

    # ---- running states -------------------------------------------------------------------------------
    def _understood(self) -> Understanding:
        return self.reader.understand(self.text, self.errand_start.region)

    def _check_ambiguity(self) -> None:
        understood = self._understood()
        self.versions.append(understood.text)
        if not understood.clarifications:
            self.carried = ""
            self._go(State.CHECK_PREFERENCE)
            return
        issue = understood.clarifications[0]
        carried = read_region_answer(self.carried, issue.candidates, self.world, issue.head) \
            if self.carried else None
        if carried is not None and carried.chosen is not None:
            self.choices.append(Choice("clarify", issue.text, issue.head, issue.candidates, carried.chosen))
            self._rewrite(issue, carried.chosen, self.carried, understood)
            self.carried = carried.rest
            self._go(State.CHECK_AMBIGUITY)
            return
        self.carried = ""
        recalled = recall(issue, self.errands, self.world)
        if recalled is not None:
            self.choices.append(recalled)
            self._embedded_rewrite(issue, recalled.chosen)
            self._go(State.CHECK_AMBIGUITY)
            return
        if self._out_of_questions("clarify"):
            self._fail(f"'{issue.text}' is still unclear after {self.asked['clarify']} questions")
            return
        self._draft_question(understood, issue, State.AWAIT_CLARIFICATION)

    def _check_preference(self) -> None:
        understood = self._understood()
        if not understood.preferences:
            self._go(State.TRANSLATE)
            return
        issue = understood.preferences[0]
        known = self._remembered_region(issue)
        if known is not None:
            if known in understood.avoided and not issue.negated:
                self._fail(f"{issue.text.replace('my ', 'your ', 1)} is {name_of(known, self.world)}, which this "
                           "instruction says to avoid")
                return
            self.choices.append(Choice("preference", issue.text, issue.head, (*issue.candidates, *issue.avoided),
                                       known, issue.key))
            self._embedded_rewrite(issue, known)
            self._go(State.CHECK_PREFERENCE)
            return
        if self._out_of_questions("preference"):
            self._fail(f"I still do not know {issue.text} after {self.asked['preference']} questions")
            return
        self._draft_question(understood, issue, State.AWAIT_PREFERENCE)

    def _remembered_region(self, issue: Issue) -> str | None:
        """The region this user's memory gives for the issue on this world; the map's only option needs none."""
        if len(issue.candidates) == 1 and not issue.avoided:
            return issue.candidates[0]
        stored = self.store.get(self.user, issue.key or issue.text, self.world.name)
        if stored is None or len(stored.regions) != 1 or not self.world.has(stored.regions[0]):
            return None
        return stored.regions[0]

    def _read_answer(self, answer: str, issue: Issue) -> Reading:
        """The region the answer picks among the options; a place the instruction avoids counts when the user
        names only it (they insist on it)."""
        reading = read_region_answer(answer, self.options, self.world, issue.head)
        insisted = [r for r in reading.outside if r in issue.avoided]
        if reading.chosen is None and not reading.narrowed and len(insisted) == 1:
            return Reading(insisted[0])
        return reading

    def _draft_question(self, understood: Understanding, issue: Issue, waiting: State) -> None:
        drafted = self.clarifier.question(understood, issue, self.world)
        self.warnings.extend(drafted.warnings)
        self._ask(drafted.question, waiting, issue)

    def _embedded_rewrite(self, issue: Issue, region: str) -> None:
        """The instruction with the issue's phrase replaced by the region, without asking the clarifier."""
        self.text = embedded_rewrite(self.text, issue, (region,), self.world)
        self.rewrites.append(self.text)

    def _rewrite(self, issue: Issue, region: str, answer: str, understood: Understanding | None = None) -> None:
        drafted = self.clarifier.rewrite(understood or self._understood(), issue, region, answer, self.world)
        self.warnings.extend(drafted.warnings)
        self.text = drafted.rewrite
        self.rewrites.append(self.text)

    def _translate(self) -> None:
        from clarinav.language.translate import TranslationError

        try:
            translation = self.reader.translate(self.translator, self._understood())
        except TranslationError as error:
            if error.best_guess is not None and not self._out_of_questions("confirm"):
                self._offer(error.best_guess)
                return
            self._say(Error(f"I could not turn '{self.text}' into a task: {error.message}"))
            if self._out_of_questions("clarify"):
                self._fail(f"I could not understand '{self.text}'")
                return
            self.pending, self.options = None, ()
            self._say(Question(REPHRASE, "clarify"))
            self.asked["clarify"] += 1
            self._close("infeasible")
            return
        self.warnings.extend(translation.warnings)
        self._settle(translation)
        if self.confirm:
            self._ask(Question("Shall I do that? (yes/no)", "confirm"), State.AWAIT_CONFIRMATION)
            self.fresh = True
        else:
            self._go(State.PLAN)

    def _offer(self, guess: Translation) -> None:
        """Ask the user to confirm a reading the translator was not sure of: yes plans it, no asks again."""
        self.warnings.extend(guess.warnings)
        self._settle(guess)
        self.asked["confirm"] += 1
        self._ask(Question(UNSURE, "confirm"), State.AWAIT_CONFIRMATION)
        self.fresh = True

    def _settle(self, translation: Translation) -> None:
        """Say the translation back and keep its formula for the planner."""
        self.spec = {"ltl": translation.ltl, "english": translation.english}
        self.task = translation.formula
        self._say(Spec(translation.ltl, translation.english))

    def _plan(self) -> None:
        assert self.spec is not None and self.task is not None
        with phase("plan"):
            self.plan = plan_from(self.world, self.task, self.errand_start)
        self.warnings.extend(self.plan.warnings)
        self.fresh = True
        if not self.plan.satisfiable:
            self._fail(f"no path satisfies {self.spec['ltl']}: {self.plan.reason}")
            return
        planned = self.plan.to_json()
        self._say(PlanEvent(planned))
        self.plans.append(planned)
        end = plan_end(self.world, planned)
        self.trail.append(end)
        self._close("plan", end, ongoing=bool(planned.get("cycle")))

    # ---- persistence --------------------------------------------------------------------------------------
    def to_state(self) -> dict[str, Any]:
        """Everything needed to resume, as JSON-ready data (the detector, translator and LLM are not stored)."""
        return {"version": STATE_VERSION, "world": self.world.name, "user": self.user, "state": self.state.value,
                "instruction": self.instruction, "text": self.text,
                "pending": None if self.pending is None else self.pending.to_json(), "options": list(self.options),
                "question": None if self.question is None else self.question.to_json(),
                "asked": dict(self.asked), "carried": self.carried, "spec": self.spec,
                "max_questions": self.max_questions, "confirm": self.confirm, "versions": list(self.versions),
                "rewrites": list(self.rewrites), "remembered": list(self.remembered),
                "warnings": list(self.warnings), "trail": [p.to_json() for p in self.trail],
                "errands": [e.to_json() for e in self.errands], "choices": [c.to_json() for c in self.choices],
                "errand_start": self.errand_start.to_json(), "fresh": self.fresh}

    @classmethod
    def from_state(cls, state: dict[str, Any], world: World, *, store: PreferenceStore,
                   detector: Detector | None = None, translator: Translator | None = None,
                   llm: ChatModel | None = None) -> DialogSession:
        """Resume a session saved by `to_state` (InputError when the state is not one, or for another world).
        A version-1 state (one instruction per session) is read too: its robot stands at the map's start."""
        from clarinav.ltl import parse

        try:
            if state["version"] not in (1, STATE_VERSION):
                raise InputError(f"dialog state version {state['version']} is not {STATE_VERSION}")
            if state["world"] != world.name:
                raise InputError(f"dialog state is for world '{state['world']}', not '{world.name}'")
            session = cls(world, state["user"], store=store, detector=detector, translator=translator, llm=llm,
                          max_questions=int(state["max_questions"]), confirm=bool(state["confirm"]))
            session.state = State(_upgraded_state(state["state"]))
            session.instruction, session.text = str(state["instruction"]), str(state["text"])
            session.pending = None if state["pending"] is None else Issue.from_json(state["pending"])
            session.options = tuple(state["options"])
            question = state.get("question")
            session.question = None if question is None else Question(
                question["text"], question["kind"], tuple(question["options"]))
            session.asked = {kind: int(state["asked"][kind]) for kind in ("clarify", "preference", "confirm")}
            session.carried = str(state["carried"])
            session.spec = None if state["spec"] is None else {"ltl": state["spec"]["ltl"],
                                                               "english": state["spec"]["english"]}
            session.task = None if session.spec is None else parse(session.spec["ltl"])  # stored as text
            session.versions = [str(x) for x in state.get("versions", ())]  # states before had likelihoods
            session.rewrites = [str(x) for x in state["rewrites"]]
            session.remembered = list(state["remembered"])
            session.warnings = [str(x) for x in state["warnings"]]
            if state["version"] >= 2:
                session.trail = [Place.from_json(p) for p in state["trail"]]
                session.errands = [Errand.from_json(e) for e in state["errands"]]
                session.choices = [Choice.from_json(c) for c in state["choices"]]
                session.errand_start = Place.from_json(state["errand_start"])
                session.fresh = bool(state["fresh"])
        except (KeyError, TypeError, ValueError) as error:
            raise InputError(f"not a dialog state: {error}") from error
        named = {*session.options, *(p.region for p in session.trail), session.errand_start.region}
        unknown = sorted(r for r in named if not world.has(r))
        if unknown or not session.trail:
            raise InputError(f"dialog state names regions not in '{world.name}': {', '.join(unknown)}")
        return session


def _upgraded_state(value: str) -> str:
    """Version 1 ended a session with its one errand ("done", "failed"): such a session is over."""
    return State.ENDED.value if value in ("done", "failed") else value


def _names_a_place(phrase: str) -> bool:
    """A correction's words are a place ("the small one", "meeting room B"), not a whole new instruction."""
    first = next((token.lower for token in tokenize(phrase)), "")
    return first not in {"go", "come", "head", "drive", "visit", "move", "take", "bring", "walk", "return",
                         "navigate", "get", "pass", "avoid", "stay", "patrol", "deliver", "fetch", "check"}


def _asks_for_other(phrase: str) -> bool:
    return any(token.lower in ("other", "another", "different") for token in tokenize(phrase))


def _goal_choice(errand: Errand, world: World) -> Choice | None:
    """When nothing was asked, a correction changes the errand's last goal among its alternatives."""
    from clarinav.dialog.references import alternatives

    if not errand.goals:
        return None
    goal = errand.goals[-1]
    pool = alternatives(goal, world)
    if len(pool) < 2:
        pool = tuple(r.id for r in world.rooms if r.id in world.reachable(errand.start.region)) or pool
    return Choice("clarify", world.region(goal).name, "", pool, goal)
