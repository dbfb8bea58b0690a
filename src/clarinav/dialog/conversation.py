"""What the session remembers between errands: where the robot is and has been, and what was said.

`Place` is a region and a point in it. The trail is every place the robot stood between errands: the
map's start (or where the user said it is), then the end of each plan. An ongoing task (a plan with a
`cycle`) leaves the robot where its trace ends, at the close of the first loop: that is where it is when
the next instruction interrupts it. An `Errand` keeps its instruction, the settled text, the choices
made on the way (clarified, remembered or asked preferences) and the goals it named, so later
instructions can refer to them ("the other one", "there", "do the same for ...", "no, I meant ...").
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, field, replace
from typing import Any, Literal

from shapely.geometry import Point

from clarinav.world import World

Outcome = Literal["plan", "infeasible", "cancelled", "corrected"]


@dataclass(frozen=True)
class Place:
    region: str
    point: tuple[float, float]

    @classmethod
    def centre_of(cls, world: World, region: str) -> Place:
        x, y = world.region(region).center
        return cls(region, (float(x), float(y)))

    @classmethod
    def start_of(cls, world: World) -> Place:
        x, y = world.start_point
        return cls(world.start_region, (float(x), float(y)))

    def to_json(self) -> dict[str, Any]:
        return {"region": self.region, "point": list(self.point)}

    @classmethod
    def from_json(cls, data: dict[str, Any]) -> Place:
        x, y = data["point"]
        return cls(str(data["region"]), (float(x), float(y)))


@dataclass(frozen=True)
class Choice:
    """A phrase settled during an errand: what it said, what it could have meant, what was chosen."""

    kind: str                  # "clarify" (asked), "preference" (asked or remembered), "discourse" (history)
    phrase: str
    head: str
    options: tuple[str, ...]
    chosen: str
    key: str | None = None

    def to_json(self) -> dict[str, Any]:
        return {**asdict(self), "options": list(self.options)}

    @classmethod
    def from_json(cls, data: dict[str, Any]) -> Choice:
        return cls(str(data["kind"]), str(data["phrase"]), str(data["head"]), tuple(data["options"]),
                   str(data["chosen"]), data.get("key"))


@dataclass(frozen=True)
class Errand:
    instruction: str
    text: str
    start: Place
    outcome: Outcome
    ltl: str | None = None
    end: Place | None = None
    goals: tuple[str, ...] = ()
    choices: tuple[Choice, ...] = field(default=())
    ongoing: bool = False      # the plan loops (a patrol): the robot was interrupted at the end of its trace

    def to_json(self) -> dict[str, Any]:
        return {"instruction": self.instruction, "text": self.text, "start": self.start.to_json(),
                "outcome": self.outcome, "ltl": self.ltl, "end": None if self.end is None else self.end.to_json(),
                "goals": list(self.goals), "choices": [c.to_json() for c in self.choices], "ongoing": self.ongoing}

    @classmethod
    def from_json(cls, data: dict[str, Any]) -> Errand:
        return cls(str(data["instruction"]), str(data["text"]), Place.from_json(data["start"]), data["outcome"],
                   data.get("ltl"), None if data.get("end") is None else Place.from_json(data["end"]),
                   tuple(data.get("goals", ())), tuple(Choice.from_json(c) for c in data.get("choices", ())),
                   bool(data.get("ongoing", False)))

    def superseded(self) -> Errand:
        return replace(self, outcome="corrected")


def plan_end(world: World, plan: dict[str, Any]) -> Place:
    """Where a plan leaves the robot: the last region of its trace, at the last waypoint when that point
    lies in it (else the region's centre)."""
    region = plan["regions"][-1]
    waypoints = plan.get("waypoints") or []
    if waypoints and world.region(region).polygon.distance(Point(waypoints[-1])) <= 1e-7:
        return Place(region, (float(waypoints[-1][0]), float(waypoints[-1][1])))
    return Place.centre_of(world, region)


def mentioned(errands: list[Errand]) -> list[tuple[str, Choice | None]]:
    """Places the conversation named, most recent first: each errand's goals (last first), with the
    choice that settled a goal when there was one."""
    found: list[tuple[str, Choice | None]] = []
    for errand in reversed(errands):
        if errand.outcome == "corrected":
            continue
        by_region = {c.chosen: c for c in errand.choices}
        for goal in reversed(errand.goals):
            found.append((goal, by_region.get(goal)))
    return found
