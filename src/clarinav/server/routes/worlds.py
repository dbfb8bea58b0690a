"""Worlds: list, read (the YAML contract as JSON, for drawing), upload a world YAML (validated)."""

from __future__ import annotations

from typing import Any

from fastapi import APIRouter, HTTPException, Request

from clarinav.server.auth import CurrentUser, Found

router = APIRouter(prefix="/api/worlds", tags=["worlds"])
YAML_TYPES = ("application/yaml", "application/x-yaml", "text/yaml", "text/x-yaml", "text/plain")


@router.get("", summary="Worlds every user may talk about")
def list_worlds(_: CurrentUser, found: Found) -> dict[str, Any]:
    return {"worlds": [info.to_json() for info in found.worlds.list()]}


@router.get("/{name}", summary="One world as JSON (regions with polygons, connections, start, forbidden)")
def get_world(name: str, _: CurrentUser, found: Found) -> dict[str, Any]:
    return found.worlds.get(name).to_dict()


@router.post("", status_code=201, summary="Upload a world YAML (422 with the loader's file/line/field message)",
             openapi_extra={"requestBody": {"required": True,
                                            "content": {"application/yaml": {"schema": {"type": "string"}}}}})
async def upload_world(request: Request, user: CurrentUser,
                       found: Found) -> dict[str, Any]:
    media_type = request.headers.get("content-type", "").split(";")[0].strip().lower()
    if media_type not in YAML_TYPES:
        raise HTTPException(415, f"send the world as YAML (Content-Type: application/yaml), not '{media_type}'")
    try:
        text = (await request.body()).decode("utf-8")
    except UnicodeDecodeError:
        raise HTTPException(422, "the world YAML must be UTF-8 text") from None
    from starlette.concurrency import run_in_threadpool

    world = await run_in_threadpool(found.worlds.upload, text, user.id)
    return {"name": world.name, "description": world.description, "source": "upload",
            "warnings": list(world.warnings)}
