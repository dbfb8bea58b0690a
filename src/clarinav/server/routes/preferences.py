"""The caller's own preferences: list, set and forget (no route names a user: it is always the caller)."""

from __future__ import annotations

from typing import Annotated, Any

from fastapi import APIRouter, Query

from clarinav.errors import InputError
from clarinav.memory import Preference
from clarinav.server.auth import CurrentUser, Found
from clarinav.server.schemas import PreferenceSet

router = APIRouter(prefix="/api/preferences", tags=["preferences"])


def _public(preference: Preference) -> dict[str, Any]:
    return {key: value for key, value in preference.to_dict().items() if key != "user"}


@router.get("", summary="The caller's preferences, by world then key")
def list_preferences(user: CurrentUser, found: Found,
                     world: Annotated[str | None, Query(max_length=64)] = None) -> dict[str, Any]:
    return {"preferences": [_public(p) for p in found.database.preferences.list(user.id, world)]}


@router.put("", summary="Remember a preference (region ids are checked against the world)")
def set_preference(body: PreferenceSet, user: CurrentUser, found: Found) -> dict[str, Any]:
    world = found.worlds.get(body.world)
    unknown = [region for region in body.regions if not world.has(region)]
    if unknown:
        raise InputError(f"unknown region(s) {', '.join(map(repr, unknown))} in world '{world.name}' "
                         f"(known: {', '.join(world.atoms)})")
    return _public(found.database.preferences.set(user.id, body.key, body.regions, world.name, body.utterance))


@router.delete("", summary="Forget the caller's preferences, narrowed by world and/or key")
def forget_preferences(user: CurrentUser, found: Found, world: Annotated[str | None, Query(max_length=64)] = None,
                       key: Annotated[str | None, Query(max_length=200)] = None) -> dict[str, Any]:
    return {"removed": found.database.preferences.forget(user.id, key=key, world=world)}
