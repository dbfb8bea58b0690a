"""Plans: the stored plan as JSON (`clarinav plan --json`'s object), or drawn on its map as PNG or SVG."""

from __future__ import annotations

from typing import Any, Literal

from fastapi import APIRouter, HTTPException
from fastapi.responses import Response

from clarinav.server.auth import CurrentUser, Found
from clarinav.server.database import PlanRecord, User
from clarinav.server.services import Services

router = APIRouter(prefix="/api/plans", tags=["plans"])


@router.get("/{plan_id}", summary="A plan of the caller's (404 for anyone else's)")
def get_plan(plan_id: str, user: CurrentUser, found: Found) -> dict[str, Any]:
    record = _own_plan(found, user, plan_id)
    return {"id": record.id, "session_id": record.session_id, "world": record.world,
            "created_at": record.created_at, "plan": record.plan}


@router.get("/{plan_id}/image.{image_format}", summary="The plan drawn on its map",
            responses={200: {"content": {"image/png": {}, "image/svg+xml": {}}}})
def plan_image(plan_id: str, image_format: Literal["png", "svg"], user: CurrentUser,
               found: Found) -> Response:
    from clarinav.server.rendering import MEDIA_TYPES, render_plan

    record = _own_plan(found, user, plan_id)
    image = render_plan(found.worlds.get(record.world), record.plan, image_format)
    return Response(image, media_type=MEDIA_TYPES[image_format], headers={"Cache-Control": "private, max-age=3600"})


@router.get("/{plan_id}/nav2.zip", summary="The plan as Nav2 files (path, waypoints, keepout mask, sender script)",
            responses={200: {"content": {"application/zip": {}}}})
def plan_nav2(plan_id: str, user: CurrentUser, found: Found) -> Response:
    from clarinav.planning.result import Plan
    from clarinav.ros import nav2_zip

    record = _own_plan(found, user, plan_id)
    plan = Plan.from_json(record.plan)
    if not plan.satisfiable:
        raise HTTPException(409, f"plan {plan_id} has no path to export: {plan.reason}")
    archive = nav2_zip(found.worlds.get(record.world), plan)
    return Response(archive, media_type="application/zip",
                    headers={"Content-Disposition": f'attachment; filename="plan-{plan_id}-nav2.zip"'})


def _own_plan(found: Services, user: User, plan_id: str) -> PlanRecord:
    record = found.database.plan(user.id, plan_id)
    if record is None:
        raise HTTPException(404, f"no plan {plan_id}")
    return record
