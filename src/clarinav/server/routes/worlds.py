"""Worlds: list (paginated, no YAML read), read one (the YAML contract as JSON), upload a world YAML
(validated within the loader's limits, counted against the uploader's quota), delete one's own upload."""

from __future__ import annotations

from typing import Annotated, Any

from fastapi import APIRouter, HTTPException, Query, Request, Response
from fastapi.responses import JSONResponse

from clarinav.server.auth import CurrentUser, Found
from clarinav.server.worlds import MAX_PAGE

router = APIRouter(prefix="/api/worlds", tags=["worlds"])
YAML_TYPES = ("application/yaml", "application/x-yaml", "text/yaml", "text/x-yaml", "text/plain")


@router.get("", summary="Worlds every user may talk about: the server's files, then uploads, by name")
def list_worlds(user: CurrentUser, found: Found, offset: Annotated[int, Query(ge=0)] = 0,
                limit: Annotated[int, Query(ge=1, le=MAX_PAGE)] = 100) -> dict[str, Any]:
    return found.worlds.list(offset, limit, user_id=user.id).to_json()


@router.get("/{name}", summary="One world as JSON (regions with polygons, connections, start, forbidden)")
def get_world(name: str, _: CurrentUser, found: Found) -> JSONResponse:
    return JSONResponse(found.worlds.get(name).to_dict())   # plain JSON data already: no per-value encoding


@router.post("", status_code=201, summary="Upload a world YAML (422 with the loader's file/line/field message, "
                                          "403 over the quota, 409 when the name is taken)",
             openapi_extra={"requestBody": {"required": True,
                                            "content": {"application/yaml": {"schema": {"type": "string"}}}}})
async def upload_world(request: Request, user: CurrentUser,
                       found: Found) -> dict[str, Any]:
    media_type = request.headers.get("content-type", "").split(";")[0].strip().lower()
    if media_type not in YAML_TYPES:
        raise HTTPException(415, f"send the world as YAML (Content-Type: application/yaml), not '{media_type[:80]}'")
    try:
        text = (await request.body()).decode("utf-8")
    except UnicodeDecodeError:
        raise HTTPException(422, "the world YAML must be UTF-8 text") from None
    from starlette.concurrency import run_in_threadpool

    world = await run_in_threadpool(found.worlds.upload, text, user.id)
    return {"name": world.name, "description": world.description, "source": "upload",
            "regions": len(world.regions), "warnings": list(world.warnings)}


@router.delete("/{name}", status_code=204, summary="Delete a world you uploaded (403 for anyone else's)")
def delete_world(name: str, user: CurrentUser, found: Found) -> Response:
    found.worlds.delete(name, user.id)
    return Response(status_code=204)
