"""The one JSON Lines reader every data file goes through."""

import pytest

from clarinav.datasets import read_jsonl
from clarinav.errors import InputError


def test_records_come_with_their_line_and_blank_lines_are_skipped(tmp_path):
    path = tmp_path / "records.jsonl"
    path.write_text('{"a": 1}\n\n{"text": "go\u2028there"}\n', encoding="utf-8")  # a line separator inside
    read = list(read_jsonl(path))
    assert [(where.line, record) for where, record in read] == [(1, {"a": 1}), (3, {"text": "go\u2028there"})]
    assert read[0][0].file == str(path)


@pytest.mark.parametrize("text, message, column", [('{"a": 1}\n{"a": \n', "invalid JSON", 7),
                                                   ('{"a": 1}\n[1, 2]\n', "JSON object, got list", None)])
def test_a_bad_line_is_named_by_file_line_and_column(tmp_path, text, message, column):
    path = tmp_path / "bad.jsonl"
    path.write_text(text, encoding="utf-8")
    with pytest.raises(InputError, match=message) as raised:
        list(read_jsonl(path))
    assert (raised.value.location.file, raised.value.location.line, raised.value.location.column) == (
        str(path), 2, column)


def test_a_missing_file_says_what_it_is(tmp_path):
    with pytest.raises(InputError, match="wordings file not found"):
        list(read_jsonl(tmp_path / "absent.jsonl", "wordings file"))
