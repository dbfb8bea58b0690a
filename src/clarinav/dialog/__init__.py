"""The dialog: clarifying questions, preference memory in use, and the end-to-end pipeline (docs/dialog.md).

    from clarinav.dialog import DialogSession
    session = DialogSession(world, "alice", store=open_store(), confirm=False)
    session.start("Go to the room, then my favourite room, and avoid the blue room")  # -> [Question(...)]
    session.reply("the green one")                                                   # -> [Question(...)]
    session.reply("the red room")                                                    # -> [Spec, PlanEvent]
    session.reply("now go back to where you started")                                # -> [Spec, PlanEvent]
    session.end()                                                                    # -> [Info("ended")]
"""

from clarinav.dialog.clarifier import Clarifier, EmbeddedClarifier, LLMClarifier
from clarinav.dialog.events import Error, Event, Infeasible, Info, PlanEvent, Question, Spec
from clarinav.dialog.session import TRANSITIONS, DialogSession, State

__all__ = ["TRANSITIONS", "Clarifier", "DialogSession", "EmbeddedClarifier", "Error", "Event", "Infeasible", "Info",
           "LLMClarifier", "PlanEvent", "Question", "Spec", "State"]
