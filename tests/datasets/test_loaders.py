"""load_instructions errors name file, line and field; the public-set loaders read line-aligned pairs."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from clarinav.datasets import datasets_root, load_cleanup, load_drone, load_instructions, read_pairs
from clarinav.datasets.public import ENV_VAR
from clarinav.errors import InputError

GOOD = {
    "id": "x.office.0",
    "group": "x",
    "world": "office",
    "label": "ambiguous",
    "text": "Go to the meeting room.",
    "spans": [{"text": "the meeting room", "start": 6, "end": 22, "candidates": ["meeting_room_a", "meeting_room_b"]}],
    "question": "Which meeting room do you mean: meeting room A or meeting room B?",
    "answers": [
        {"answer": "B", "regions": ["meeting_room_b"], "rewrite": "Go to meeting room B.", "ltl": "F(meeting_room_b)"}
    ],
    "ltl": None,
    "preference_key": None,
    "source": "ours",
}


def write(tmp_path: Path, *records: object) -> Path:
    path = tmp_path / "records.jsonl"
    path.write_text("".join((r if isinstance(r, str) else json.dumps(r)) + "\n" for r in records), encoding="utf-8")
    return path


def error_for(tmp_path: Path, bad: object) -> InputError:
    path = write(tmp_path, GOOD, bad)
    with pytest.raises(InputError) as caught:
        load_instructions(path)
    assert caught.value.location.file == str(path)
    assert caught.value.location.line == 2
    return caught.value


def test_a_good_record_round_trips(tmp_path):
    (record,) = load_instructions(write(tmp_path, GOOD))
    assert record.spans[0].candidates == ("meeting_room_a", "meeting_room_b")
    assert record.answers[0].ltl == "F(meeting_room_b)"
    assert record.to_dict() == GOOD


@pytest.mark.parametrize(
    ("change", "field"),
    [
        ({"label": "vague"}, "label"),
        ({"text": ""}, "text"),
        ({"question": None}, "question"),
        ({"answers": []}, "answers"),
        ({"preference_key": "favourite room"}, "preference_key"),
        ({"colour": "red"}, "colour"),
        ({"spans": [dict(GOOD["spans"][0], end=40)]}, "spans[0].start"),
        ({"spans": [dict(GOOD["spans"][0], start=5, end=21)]}, "spans[0].text"),
        ({"spans": [dict(GOOD["spans"][0], candidates=[])]}, "spans[0].candidates"),
        ({"answers": [dict(GOOD["answers"][0], rewrite=" ")]}, "answers[0].rewrite"),
        ({"answers": [dict(GOOD["answers"][0], regions="meeting_room_b")]}, "answers[0].regions"),
    ],
)
def test_bad_fields_are_named(tmp_path, change, field):
    error = error_for(tmp_path, dict(GOOD, id="y", **change))
    assert error.location.field == field
    assert f"field '{field}'" in str(error) and "line 2" in str(error)


def test_missing_field_invalid_json_and_duplicate_id(tmp_path):
    missing = {k: v for k, v in GOOD.items() if k != "world"}
    assert error_for(tmp_path, dict(missing, id="y")).location.field == "world"
    assert "invalid JSON" in error_for(tmp_path, '{"id": ').message
    assert error_for(tmp_path, GOOD).location.field == "id"


def test_missing_file_is_an_input_error(tmp_path):
    with pytest.raises(InputError, match="not found"):
        load_instructions(tmp_path / "absent.jsonl")


def test_read_pairs_keeps_lines_aligned(tmp_path):
    english = tmp_path / "eng.txt"
    formulas = tmp_path / "ltl.txt"
    english.write_bytes(b"go to the caf\xe9\nvisit \x85 the red room\n")
    formulas.write_text("F a\nF b", encoding="utf-8")
    pairs = read_pairs(english, formulas)
    assert [p.formula for p in pairs] == ["F a", "F b"]
    assert pairs[0].english == "go to the caf\u00e9"
    formulas.write_text("F a\n", encoding="utf-8")
    with pytest.raises(InputError, match="line-aligned"):
        read_pairs(english, formulas)


def test_datasets_root_honours_the_environment(monkeypatch, tmp_path):
    monkeypatch.setenv(ENV_VAR, str(tmp_path))
    assert datasets_root() == tmp_path
    with pytest.raises(InputError, match="clarinav data fetch"):
        load_cleanup()


PUBLIC = datasets_root()
needs_public = pytest.mark.skipif(
    not (PUBLIC / "cleanup_gopalan2018").is_dir() or not (PUBLIC / "drone_oh2019").is_dir(),
    reason=f"public data sets not present under {PUBLIC}",
)


@needs_public
def test_cleanup_set():
    pairs = load_cleanup()
    assert len(pairs) == 3382
    assert len({p.formula for p in pairs}) == 39
    assert pairs[0] == ("go to the blue room keep going and stop when you reach the green room", "F & B F C")
    assert load_cleanup(PUBLIC / "cleanup_gopalan2018") == pairs


@needs_public
def test_drone_sets():
    augmented = load_drone()
    original = load_drone(original=True)
    assert len(augmented) == 6185 and len(original) == 809
    assert len({p.formula for p in original}) == 27
    assert augmented[2].formula == "F ( red_room & F ( landmark_3 ) )"
    assert all(p.english and p.formula for p in augmented + original)
