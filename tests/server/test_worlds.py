"""Hostile and heavy world uploads, on both stores: each row of issue 15's table gets a 4xx naming the
problem (never a 500), uploads are parsed once, lists read no YAML, quotas and deletion work."""

from __future__ import annotations

import logging
import time

import pytest
import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

YAML = {"Content-Type": "application/yaml"}


def alias_bomb(levels: int, width: int = 10) -> str:
    """The 442-byte 'billion laughs' of issue 15: each level repeats the one before ten times."""
    lines = ["a0: &a0 [lol]"] + [f"a{level}: &a{level} [" + ", ".join([f"*a{level - 1}"] * width) + "]"
                                 for level in range(1, levels + 1)]
    return "\n".join(lines) + "\n"


def grid_yaml(name: str, rows: int, cols: int, description: str = "a grid", **names: str) -> str:
    """A world of rows x cols unit boxes; `names` renames regions by id."""
    regions = [{"id": f"r{r}_c{c}", "name": names.get(f"r{r}_c{c}", f"cell {r} {c}"),
                "shape": {"box": [[c, r], [c + 1, r + 1]]}} for r in range(rows) for c in range(cols)]
    return yaml.safe_dump({"name": name, "description": description, "start": "r0_c0", "regions": regions},
                          sort_keys=False)


def upload(api, headers, text: str):
    return api.post("/api/worlds", headers={**headers, **YAML}, content=text)


@pytest.mark.parametrize(("text", "expected"), [
    (alias_bomb(6), "more values than the limit"),
    ("name: x\nregions: !!python/name:os.system\n", "tag 'tag:yaml.org,2002:python/name:os.system' is not allowed"),
    ("name: !foo x\n", "tag '!foo' is not allowed"),
    ("base: &b {id: a}\nname: x\nregions:\n  - <<: *b\n", "merge keys"),
    ("? [a, b]\n: c\n", "mapping key must be a plain value"),
    ("name: x\nbounds: [[" + "9" * 5000 + ", 0], [1, 1]]\n", "number is longer than the limit"),
    ("name: x\nregions: " + "[" * 5000 + "]" * 5000 + "\n", "nesting depth"),
    ("name: x\ndescription: '" + "d" * 9_000 + "'\nregions: []\n", "longer than the limit of 2000 characters"),
])
def test_hostile_uploads_are_422_naming_the_problem_without_a_traceback(api, caplog, text, expected):
    headers = api.user("mallory")
    with caplog.at_level(logging.WARNING):
        started = time.perf_counter()
        answer = upload(api, headers, text)
        elapsed = time.perf_counter() - started
    assert answer.status_code == 422, answer.text
    message = answer.json()["message"]
    assert expected in message and message.startswith("upload.yaml, line ") and "\n" not in message
    assert not [r for r in caplog.records if r.levelno >= logging.ERROR]
    assert elapsed < 5.0


def test_a_description_over_a_megabyte_is_refused_so_lists_stay_small(make_app):
    from fastapi.testclient import TestClient

    with TestClient(make_app(max_body_bytes=2_000_000)) as client:
        _, token = client.app.state.services.database.add_user("mallory")
        headers = {"Authorization": f"Bearer {token}", **YAML}
        answer = client.post("/api/worlds", headers=headers, content=grid_yaml("big", 1, 2, "x" * 1_048_576))
        assert answer.status_code == 422 and "longer than the limit of" in answer.json()["message"]
        assert len(client.get("/api/worlds", headers=headers).content) < 20_000


def test_uploads_are_parsed_once_and_lists_read_no_yaml(make_app, monkeypatch):
    from fastapi.testclient import TestClient

    import clarinav.server.worlds as catalogue

    with TestClient(make_app()) as first, TestClient(make_app()) as second:
        _, token = first.app.state.services.database.add_user("alice")
        headers = {"Authorization": f"Bearer {token}"}
        assert first.post("/api/worlds", headers={**headers, **YAML},
                          content=grid_yaml("grid-20", 20, 20)).status_code == 201

        def no_parsing(*args, **kwargs):
            raise AssertionError("a list must not parse a world")

        monkeypatch.setattr(catalogue, "world_from_yaml", no_parsing)
        for client in (first, second):   # the second app is another server process on the same database
            listed = client.get("/api/worlds", headers=headers).json()
            [grid] = [w for w in listed["worlds"] if w["name"] == "grid-20"]
            assert grid == {"name": "grid-20", "description": "a grid", "source": "upload", "regions": 400,
                            "mine": True}
        assert first.get("/api/worlds/grid-20", headers=headers).status_code == 200   # kept from the upload


def test_the_world_list_is_paginated(api):
    headers = api.user("alice")
    for index in range(3):
        assert upload(api, headers, grid_yaml(f"zz-{index}", 1, 2)).status_code == 201
    everything = api.get("/api/worlds", headers=headers).json()
    names = [w["name"] for w in everything["worlds"]]
    assert everything["total"] == len(names) and names[-3:] == ["zz-0", "zz-1", "zz-2"]
    pages, offset = [], 0
    while offset is not None:
        page = api.get("/api/worlds", headers=headers, params={"offset": offset, "limit": 2}).json()
        assert len(page["worlds"]) <= 2 and page["total"] == len(names)
        pages += [w["name"] for w in page["worlds"]]
        offset = page["next_offset"]
    assert pages == names
    assert api.get("/api/worlds", headers=headers, params={"limit": 0}).status_code == 422


def test_an_upload_is_deleted_only_by_its_uploader_and_its_name_is_not_reused(api):
    alice, bob = api.user("alice"), api.user("bob")
    assert upload(api, alice, grid_yaml("shared", 1, 2)).status_code == 201
    assert api.get("/api/worlds", headers=bob).json()["worlds"][-1] | {"mine": True} == \
        api.get("/api/worlds", headers=alice).json()["worlds"][-1]
    refused = api.delete("/api/worlds/shared", headers=bob)
    assert refused.status_code == 403 and "only the user who uploaded" in refused.json()["message"]
    assert api.delete("/api/worlds/paper", headers=alice).status_code == 403
    assert api.delete("/api/worlds/nowhere", headers=alice).status_code == 404
    assert api.delete("/api/worlds/shared", headers=alice).status_code == 204
    assert api.get("/api/worlds/shared", headers=alice).status_code == 404
    assert "shared" not in {w["name"] for w in api.get("/api/worlds", headers=alice).json()["worlds"]}
    assert upload(api, bob, grid_yaml("shared", 1, 3)).status_code == 409
    assert api.delete("/api/worlds/shared", headers=alice).status_code == 404


def test_a_user_keeps_a_bounded_number_of_uploads(make_app):
    from fastapi.testclient import TestClient

    with TestClient(make_app(upload_worlds=2)) as client:
        database = client.app.state.services.database
        headers = {"Authorization": f"Bearer {database.add_user('alice')[1]}", **YAML}
        other = {"Authorization": f"Bearer {database.add_user('bob')[1]}", **YAML}
        for name in ("q-1", "q-2"):
            assert client.post("/api/worlds", headers=headers, content=grid_yaml(name, 1, 2)).status_code == 201
        over = client.post("/api/worlds", headers=headers, content=grid_yaml("q-3", 1, 2))
        assert over.status_code == 403 and "at most 2 uploaded worlds" in over.json()["message"]
        assert client.post("/api/worlds", headers=other, content=grid_yaml("q-4", 1, 2)).status_code == 201
        assert client.delete("/api/worlds/q-1", headers=headers).status_code == 204
        assert client.post("/api/worlds", headers=headers, content=grid_yaml("q-3", 1, 2)).status_code == 201
        with database._transaction() as cursor:
            uploaders = dict(cursor.all("SELECT name, uploaded_by FROM worlds"))
        alice = database.user_for_token(headers["Authorization"].removeprefix("Bearer "))
        assert uploaders["q-3"] == alice.id and uploaders["q-4"] != alice.id


def test_uploads_stored_before_summaries_are_indexed_once(make_app):
    from fastapi.testclient import TestClient

    with TestClient(make_app()) as client:
        database = client.app.state.services.database
        user, token = database.add_user("alice")
        with database._transaction() as cursor:
            cursor.run("INSERT INTO worlds (name, yaml, uploaded_by, created_at) VALUES (?, ?, ?, ?)",
                       ("old-one", grid_yaml("old-one", 2, 2, "from before"), user.id, "2026-01-01T00:00:00+00:00"))
    with TestClient(make_app()) as client:
        listed = client.get("/api/worlds", headers={"Authorization": f"Bearer {token}"}).json()["worlds"]
        assert {"name": "old-one", "description": "from before", "source": "upload", "regions": 4,
                "mine": True} in listed


NAMES = {"r0_c0": "cost $\\frac{1}{$ room", "r0_c1": "100% <b>bold</b> {x}", "r0_c2": "back\\slash $x$"}


@pytest.mark.parametrize("image_format", ["png", "svg"])
def test_plan_images_of_names_with_maths_characters_answer_200(api, image_format):
    from clarinav.planning import plan

    headers = api.user("alice")
    assert upload(api, headers, grid_yaml("symbols", 1, 3, **NAMES)).status_code == 201
    database = api.app.state.services.database
    user = database.user_for_token(headers["Authorization"].removeprefix("Bearer "))
    world = api.app.state.services.worlds.get("symbols")
    result = plan(world, "F r0_c2", smooth=False)
    session = database.create_session(user.id, "symbols", {}, [], True, plan=("p1", result.to_json()))
    assert session.id
    answer = api.get(f"/api/plans/p1/image.{image_format}", headers=headers)
    assert answer.status_code == 200, answer.text
    if image_format == "svg":
        text = answer.text
        for name in NAMES.values():
            assert name.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;") in text


UPLOAD_FUZZ = settings(derandomize=True, max_examples=60, deadline=None,
                       suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow])
TEXT = st.text(st.sampled_from(list(" \n-:[]{},&*!#|>'\"?<.0123456789abnexy_")), max_size=120)


@UPLOAD_FUZZ
@given(st.one_of(TEXT, st.builds(lambda head, tail: head + "\nregions:\n  - id: a\n    shape: " + tail,
                                 TEXT, TEXT)))
def test_no_upload_reaches_a_500(api, text):
    headers = api.__dict__.setdefault("fuzz_headers", None) or api.user("fuzzer")
    api.__dict__["fuzz_headers"] = headers
    answer = upload(api, headers, "name: fuzz-world\n" + text)
    assert answer.status_code in (201, 403, 409, 422), answer.text
    assert "\n" not in answer.json().get("message", "")
