"""How a conversation reads in a terminal: the robot's lines marked "robot>", the user's "you>"."""

from __future__ import annotations

from clarinav.dialog.events import Error, Event, Infeasible, Info, PlanEvent, Question, Spec

ROBOT = "robot> "
USER = "you>   "


def robot_lines(event: Event) -> list[str]:
    """What the robot says for one event."""
    if isinstance(event, Question):
        return [event.text]
    if isinstance(event, Spec):
        return [f"I understood: {event.english}", f"  LTL: {event.ltl}"]
    if isinstance(event, PlanEvent):
        regions = " -> ".join(event.plan.get("regions", []))
        length = f"  length {event.plan.get('cost', 0.0):.2f} m, {len(event.plan.get('waypoints', []))} waypoints"
        return [f"Here is my plan: {regions}", length]
    if isinstance(event, Infeasible):
        return [f"I cannot do this: {event.reason}"]
    if isinstance(event, Error):
        return [f"Sorry: {event.message}"]
    if isinstance(event, Info):
        return [event.text]
    raise TypeError(f"not a dialog event: {event!r}")


def render(event: Event) -> str:
    return "\n".join(f"{ROBOT if i == 0 else ' ' * len(ROBOT)}{line}" for i, line in enumerate(robot_lines(event)))
