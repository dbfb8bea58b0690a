"""The one interface every language-model backend implements, and the message type it takes."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any, Literal, Protocol, runtime_checkable

Role = Literal["system", "user", "assistant"]
ROLES: tuple[str, ...] = ("system", "user", "assistant")


@dataclass(frozen=True)
class Message:
    """One turn of a chat conversation."""

    role: Role
    content: str

    def __post_init__(self) -> None:
        if self.role not in ROLES:
            raise ValueError(f"message role must be one of {', '.join(ROLES)}, not {self.role!r}")
        if not isinstance(self.content, str):
            raise TypeError(f"message content must be a string, not {type(self.content).__name__}")


@runtime_checkable
class ChatModel(Protocol):
    """A chat model: messages in, text out.

    `grammar` (GBNF) and `json_schema` constrain decoding where the backend can; every backend also checks
    the answer against them afterwards and raises `LLMOutputError` when it does not conform, because
    servers are free to ignore constraints. Transport failures raise `LLMError`.
    """

    name: str

    def complete(self, messages: Sequence[Message], *, grammar: str | None = None,
                 json_schema: dict | None = None, temperature: float = 0.0, max_tokens: int = 512,
                 stop: Sequence[str] | None = None) -> str: ...


def as_message(message: Message | Mapping[str, Any]) -> Message:
    """A Message, also from an OpenAI-style {"role": ..., "content": ...} dict (checked the same way)."""
    if isinstance(message, Message):
        return message
    if isinstance(message, Mapping) and set(message) == {"role", "content"}:
        return Message(message["role"], message["content"])
    raise TypeError(f"expected a Message or a {{'role', 'content'}} dict, not {message!r}")


def message_dicts(messages: Sequence[Message | Mapping[str, Any]]) -> list[dict[str, Any]]:
    """Messages in the OpenAI wire format; refuses an empty conversation, which no server accepts."""
    if not messages:
        raise ValueError("a chat completion needs at least one message")
    return [{"role": m.role, "content": m.content} for m in map(as_message, messages)]
