"""The remembered preference: what one user said about one key in one world."""

from __future__ import annotations

from dataclasses import dataclass
from datetime import datetime
from typing import Any


@dataclass(frozen=True)
class Preference:
    """A user's answer to a preference question, e.g. key "favourite room" -> regions ("red_room",).

    `key` is already normalised (see `normalise_key`); `regions` are region ids of `world`, valid only
    there; `utterance` is what the user said, kept so the answer can be quoted back; `updated_at` is
    timezone-aware UTC.
    """

    user: str
    key: str
    regions: tuple[str, ...]
    world: str
    utterance: str
    updated_at: datetime

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready form, with `updated_at` as ISO 8601."""
        return {"user": self.user, "key": self.key, "regions": list(self.regions), "world": self.world,
                "utterance": self.utterance, "updated_at": self.updated_at.isoformat()}
