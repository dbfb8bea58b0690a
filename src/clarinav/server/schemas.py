"""Request bodies, validated by FastAPI (422 naming the field) before any handler runs."""

from __future__ import annotations

from pydantic import BaseModel, ConfigDict, Field

from clarinav.server.settings import MAX_MESSAGE_CHARS

MAX_REGIONS = 50


class SessionCreate(BaseModel):
    model_config = ConfigDict(extra="forbid")

    world: str = Field(min_length=1, max_length=64, description="name of a world from GET /api/worlds")
    instruction: str | None = Field(default=None, min_length=1, max_length=MAX_MESSAGE_CHARS,
                                    description="the first message; without it the session waits for one")
    confirm: bool = Field(default=True, description="ask 'shall I do this?' before planning")
    max_questions: int = Field(default=3, ge=1, le=10, description="questions of each kind before giving up")


class Message(BaseModel):
    model_config = ConfigDict(extra="forbid")

    text: str = Field(min_length=1, max_length=MAX_MESSAGE_CHARS, pattern=r"\S",
                      description="what the user says: an instruction, an answer, yes or no")


class PreferenceSet(BaseModel):
    model_config = ConfigDict(extra="forbid")

    world: str = Field(min_length=1, max_length=64)
    key: str = Field(min_length=1, max_length=200, description="e.g. 'favourite room'")
    regions: list[str] = Field(min_length=1, max_length=MAX_REGIONS, description="region ids of the world")
    utterance: str = Field(default="", max_length=10_000)
