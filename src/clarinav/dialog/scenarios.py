"""Scripted dialogs (data/dialogs.jsonl) and whether the dialog does what each expects.

Each scenario runs with a fresh temporary preference memory shared by its sessions, so a preference
answered in one session must be reused in the next and never leak to another user or world. A one-errand
session passes when it ends with the expected outcome, its final formula is LTL-equivalent to the expected
one over the world's region ids, and it asked no more clarifying or preference questions than allowed.
A conversation session (one with `errands`) passes when its errands end as listed, in order: each with its
outcome, formula, the region it started from (every plan starts where the robot is: where the previous
plan ended or where the user put it) and, when given, the region it ended in; and with the `info` events
listed, when given. Conversations are reported separately.
"""

from __future__ import annotations

import tempfile
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

from clarinav.datasets.jsonl import read_jsonl
from clarinav.errors import InputError, Location
from clarinav.resources import data_file
from clarinav.world import World

if TYPE_CHECKING:
    from clarinav.dialog.events import Event
    from clarinav.dialog.session import DialogSession
    from clarinav.ltl import Formula
    from clarinav.memory import PreferenceStore

DEFAULT_SCENARIOS = data_file("dialogs.jsonl")
OUTCOMES = ("plan", "infeasible")


@dataclass(frozen=True)
class ExpectedErrand:
    outcome: str
    ltl: str | None = None
    start: str | None = None
    end: str | None = None


@dataclass(frozen=True)
class ScriptedSession:
    user: str
    world: str
    turns: tuple[str, ...]
    expected_ltl: str | None
    max_questions: int
    outcome: str
    confirm: bool = False
    errands: tuple[ExpectedErrand, ...] = ()
    infos: tuple[str, ...] | None = None

    @property
    def conversation(self) -> bool:
        return bool(self.errands)


@dataclass(frozen=True)
class Scenario:
    id: str
    world: str
    description: str
    sessions: tuple[ScriptedSession, ...]

    @property
    def conversation(self) -> bool:
        return any(s.conversation for s in self.sessions)


@dataclass
class SessionResult:
    passed: bool
    ltl: str | None
    questions: int
    outcome: str
    problems: list[str] = field(default_factory=list)


@dataclass
class ScenarioResult:
    scenario: Scenario
    sessions: list[SessionResult]

    @property
    def passed(self) -> bool:
        return all(s.passed for s in self.sessions)

    @property
    def conversation(self) -> bool:
        return self.scenario.conversation


ERRAND_OUTCOMES = ("plan", "infeasible", "cancelled", "corrected")


def _errand(data: Any, where: Location) -> ExpectedErrand:
    if not isinstance(data, dict) or "outcome" not in data:
        raise InputError("an errand needs an outcome", where)
    if data["outcome"] not in ERRAND_OUTCOMES:
        raise InputError(f"errand outcome must be one of {', '.join(ERRAND_OUTCOMES)}, not '{data['outcome']}'",
                         where)
    return ExpectedErrand(str(data["outcome"]), data.get("ltl"), data.get("start"), data.get("end"))


def _session(data: Any, world: str, where: Location) -> ScriptedSession:
    if not isinstance(data, dict):
        raise InputError("a session must be an object", where)
    try:
        turns = tuple(str(t) for t in data["turns"])
        errands = tuple(_errand(e, Location(where.file, where.line, field=f"{where.field}.errands[{i}]"))
                        for i, e in enumerate(data.get("errands", ())))
        outcome = str(data["outcome"]) if not errands else errands[-1].outcome
        infos = data.get("infos")
        session = ScriptedSession(str(data["user"]), str(data.get("world", world)), turns,
                                  data["expected_ltl"] if not errands else errands[-1].ltl,
                                  int(data["max_questions"]), outcome, bool(data.get("confirm", False)), errands,
                                  None if infos is None else tuple(str(i) for i in infos))
    except KeyError as error:
        raise InputError(f"a session needs the field {error}", where) from error
    if errands:
        return session
    if outcome not in OUTCOMES:
        raise InputError(f"outcome must be one of {', '.join(OUTCOMES)}, not '{outcome}'", where)
    if not turns:
        raise InputError("a session needs at least one turn", where)
    if outcome == "plan" and not session.expected_ltl:
        raise InputError("a session that ends in a plan needs expected_ltl", where)
    return session


def load_scenarios(path: Path | str = DEFAULT_SCENARIOS) -> list[Scenario]:
    """Read and check the scenario file; InputError names the file, line and field of a bad record."""
    scenarios = []
    for where, data in read_jsonl(path, "scenario file"):
        try:
            sessions = tuple(_session(s, data["world"], Location(where.file, where.line, field=f"sessions[{i}]"))
                             for i, s in enumerate(data["sessions"]))
            scenarios.append(Scenario(str(data["id"]), str(data["world"]), str(data.get("description", "")),
                                      sessions))
        except (KeyError, TypeError) as error:
            raise InputError(f"a scenario needs id, world and sessions ({error})", where) from error
    ids = [s.id for s in scenarios]
    if len(set(ids)) != len(ids):
        raise InputError(f"duplicate scenario ids in {path}")
    return scenarios


def _equivalent(formula: Formula | str, expected: str, world: World) -> bool:
    """Whether the session's formula (an errand's stored record is text) means the expected text's one."""
    from clarinav.ltl import equivalent, parse

    got = parse(formula) if isinstance(formula, str) else formula
    return bool(equivalent(got, parse(expected), world.atoms))


def _conversation_problems(script: ScriptedSession, session: DialogSession, events: list[Event],
                           world: World) -> list[str]:
    from clarinav.dialog.events import Info

    problems = []
    got = session.errands
    if len(got) != len(script.errands):
        problems.append(f"{len(got)} errands ({', '.join(e.outcome for e in got)}), expected {len(script.errands)}")
    for number, (expected, errand) in enumerate(zip(script.errands, got), start=1):
        if errand.outcome != expected.outcome:
            problems.append(f"errand {number} ended {errand.outcome}, expected {expected.outcome}")
        if expected.ltl is not None and (errand.ltl is None or not _equivalent(errand.ltl, expected.ltl, world)):
            problems.append(f"errand {number}: formula {errand.ltl} is not equivalent to {expected.ltl}")
        if expected.start is not None and errand.start.region != expected.start:
            problems.append(f"errand {number} started in {errand.start.region}, expected {expected.start}")
        if expected.end is not None and (errand.end is None or errand.end.region != expected.end):
            problems.append(f"errand {number} ended in {errand.end.region if errand.end else None}, expected "
                            f"{expected.end}")
    if script.infos is not None:
        infos = tuple(e.kind for e in events if isinstance(e, Info))
        if infos != script.infos:
            problems.append(f"info events {list(infos)}, expected {list(script.infos)}")
    return problems


def run_session(script: ScriptedSession, world: World, store: PreferenceStore,
                make_session: Callable[..., DialogSession]) -> SessionResult:
    from clarinav.dialog.events import Infeasible, PlanEvent, Question

    session = make_session(world, script.user, store=store, max_questions=3, confirm=script.confirm)
    events: list[Event] = []
    for turn in script.turns:
        if session.finished:
            break
        events += session.reply(turn)
    questions = sum(1 for e in events if isinstance(e, Question) and e.kind in ("clarify", "preference")
                    and e.options)
    if script.conversation:
        problems = _conversation_problems(script, session, events, world)
        if questions > script.max_questions:
            problems.append(f"asked {questions} questions, at most {script.max_questions} allowed")
        last = session.errands[-1] if session.errands else None
        return SessionResult(not problems, last.ltl if last else None, questions,
                             ", ".join(e.outcome for e in session.errands) or "none", problems)
    outcome = ("plan" if any(isinstance(e, PlanEvent) for e in events)
               else "infeasible" if any(isinstance(e, Infeasible) for e in events) else "unfinished")
    ltl = session.spec["ltl"] if session.spec else None
    problems = []
    if outcome != script.outcome:
        problems.append(f"ended with {outcome}, expected {script.outcome}")
    if script.expected_ltl is not None and (session.task is None
                                            or not _equivalent(session.task, script.expected_ltl, world)):
        problems.append(f"formula {ltl} is not equivalent to {script.expected_ltl}")
    if script.expected_ltl is None and ltl is not None:
        problems.append(f"expected no formula, got {ltl}")
    if questions > script.max_questions:
        problems.append(f"asked {questions} questions, at most {script.max_questions} allowed")
    return SessionResult(not problems, ltl, questions, outcome, problems)


def run_scenario(scenario: Scenario, world_named: Callable[[str], World],
                 make_session: Callable[..., DialogSession]) -> ScenarioResult:
    """Run every session of a scenario against one fresh temporary memory."""
    from clarinav.memory import open_store

    with tempfile.TemporaryDirectory() as folder, open_store(Path(folder) / "memory.sqlite3") as store:
        results = [run_session(s, world_named(s.world), store, make_session) for s in scenario.sessions]
    return ScenarioResult(scenario, results)


def _counts(results: list[ScenarioResult]) -> dict[str, Any]:
    sessions = [s for r in results for s in r.sessions]
    return {"scenarios": len(results), "scenarios_passed": sum(r.passed for r in results),
            "pass_rate": sum(r.passed for r in results) / len(results) if results else 0.0,
            "sessions": len(sessions), "sessions_passed": sum(s.passed for s in sessions)}


def summary(results: list[ScenarioResult]) -> dict[str, Any]:
    """Totals over every scenario, and separately for one-errand scenarios and conversations."""
    return {**_counts(results),
            "single_errand": _counts([r for r in results if not r.conversation]),
            "conversations": _counts([r for r in results if r.conversation]),
            "failures": [{"id": r.scenario.id, "session": i, "problems": s.problems}
                         for r in results for i, s in enumerate(r.sessions) if not s.passed]}


def markdown(results: list[ScenarioResult]) -> str:
    """One table for the one-errand scenarios, one for the conversations, and the totals of each."""
    single = [r for r in results if not r.conversation]
    conversations = [r for r in results if r.conversation]
    parts = []
    for title, rows in (("One errand per session", single), ("Conversations (several errands per session)",
                                                             conversations)):
        if rows:
            parts.append(f"## {title}\n\n{_table(rows)}")
    stats = summary(results)
    parts.append(f"**{stats['scenarios_passed']} / {stats['scenarios']} scenarios pass "
                 f"({100 * stats['pass_rate']:.1f} %)** in all, {stats['sessions_passed']} / {stats['sessions']} "
                 "sessions.")
    return "\n\n".join(parts)


def _table(results: list[ScenarioResult]) -> str:
    lines = ["| scenario | world | sessions | questions | outcome | result |", "|---|---|---:|---:|---|---|"]
    for r in results:
        questions = sum(s.questions for s in r.sessions)
        outcomes = ", ".join(s.outcome for s in r.sessions)
        lines.append(f"| {r.scenario.id} | {r.scenario.world} | {len(r.sessions)} | {questions} | {outcomes} | "
                     f"{'pass' if r.passed else 'FAIL: ' + '; '.join(p for s in r.sessions for p in s.problems)} |")
    stats = _counts(results)
    lines.append("")
    lines.append(f"{stats['scenarios_passed']} / {stats['scenarios']} scenarios pass "
                 f"({100 * stats['pass_rate']:.1f} %), {stats['sessions_passed']} / {stats['sessions']} sessions.")
    return "\n".join(lines)
