"""GET /api/plans/{id}/nav2.zip: a stored plan as the Nav2 files (clarinav.ros.nav2_zip)."""

from __future__ import annotations

import io
import zipfile

import yaml


def test_a_plan_downloads_as_nav2_files(api):
    headers = api.user("alice")
    created = api.post("/api/sessions", headers=headers,
                       json={"world": "paper", "instruction": "Go to the red room", "confirm": False})
    assert created.status_code == 201
    body = created.json()
    plan_id = body.get("plan_id") or next(e for e in body["events"] if e["type"] == "plan").get("plan_id")
    answer = api.get(f"/api/plans/{plan_id}/nav2.zip", headers=headers)
    assert answer.status_code == 200 and answer.headers["content-type"] == "application/zip"
    archive = zipfile.ZipFile(io.BytesIO(answer.content))
    assert {"nav2/path.yaml", "nav2/waypoints.yaml", "nav2/keepout.yaml", "nav2/send_to_nav2.py"} <= set(
        archive.namelist())
    path = yaml.safe_load(archive.read("nav2/path.yaml"))
    assert path["header"]["frame_id"] == "map" and path["poses"]
    assert api.get(f"/api/plans/{plan_id}/nav2.zip", headers=api.user("bob")).status_code == 404
