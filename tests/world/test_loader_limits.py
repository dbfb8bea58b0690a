"""Hostile world files: every one is refused with one line naming the line, column and limit, quickly."""

from __future__ import annotations

import textwrap
import time
import tracemalloc

import pytest

from clarinav.errors import InputError
from clarinav.world import world_from_yaml
from clarinav.world.limits import LIMITS, WorldLimits
from clarinav.world.yaml_source import load_yaml

TINY = textwrap.dedent("""\
    name: tiny
    regions:
      - id: a
        shape: {box: [[0, 0], [4, 4]]}
      - id: b
        shape: {box: [[4, 0], [8, 4]]}
    """)


def alias_bomb(levels: int = 6, width: int = 10) -> str:
    """The 'billion laughs' document: each level repeats the one before `width` times."""
    lines = ["a0: &a0 [lol]"]
    for level in range(1, levels + 1):
        lines.append(f"a{level}: &a{level} [" + ", ".join([f"*a{level - 1}"] * width) + "]")
    return "\n".join(lines) + "\n"


def refusal(text: str) -> InputError:
    with pytest.raises(InputError) as info:
        world_from_yaml(text, "hostile.yaml")
    message = str(info.value)
    assert "\n" not in message and message.startswith("hostile.yaml")
    return info.value


def test_an_alias_bomb_is_refused_at_once_without_growing_memory() -> None:
    tracemalloc.start()
    started = time.perf_counter()
    error = refusal(alias_bomb(levels=7))
    elapsed = time.perf_counter() - started
    _, peak = tracemalloc.get_traced_memory()
    tracemalloc.stop()
    assert "more values than the limit" in error.message and "alias" in error.message
    assert error.location.line == 7 and error.location.column is not None
    assert peak < 5_000_000 and elapsed < 5.0


def test_aliases_within_the_budget_are_expanded() -> None:
    text = TINY.replace("  - id: a\n", "  - id: a\n    attributes: &shared {floor: 1}\n") \
        .replace("  - id: b\n", "  - id: b\n    attributes: *shared\n")
    world = world_from_yaml(text, "tiny.yaml")
    assert world.region("b").attributes == {"floor": 1} == world.region("a").attributes


@pytest.mark.parametrize(("text", "expected", "line"), [
    ("name: !!python/name:os.system x\n", "tag 'tag:yaml.org,2002:python/name:os.system' is not allowed", 1),
    ("name: !foo x\nregions: []\n", "tag '!foo' is not allowed", 1),
    ("regions: !!set {a: null}\n", "is not allowed", 1),
    ("base: &b {id: a}\nregions:\n  - <<: *b\n", "merge keys", 3),
    ("? [a, b]\n: c\n", "mapping key must be a plain value", 1),
    ("name: " + "9" * 5000 + "\n", "number is longer than the limit of 40", 1),
    ("name: x\nregions: " + "[" * 100 + "]" * 100 + "\n", "deeper than the limit of 32", 2),
    ("name: x\nregions: " + "[" * 5000 + "]" * 5000 + "\n", "nesting depth", 2),
    ("name: x\n---\nname: y\n", "one YAML document", 2),
    ("a: &a [*a]\n", "recursive alias '*a'", 1),
    ("a: *nowhere\n", "undefined alias '*nowhere'", 1),
    ("name: '" + "x" * 20_000 + "'\n", "longer than the limit of 10000 characters", 1),
    ("name: x\nname: y\n", "duplicate key 'name'", 2),
    ("size: !!int twelve\n", "cannot read 'twelve' as int", 1),
    ("when: !!timestamp soon\n", "cannot read 'soon' as timestamp", 1),
    ("name: \x07\n", "control characters", 1),
    ("name: [\n", "invalid YAML", 2),
])
def test_hostile_yaml_names_line_column_and_limit(text: str, expected: str, line: int) -> None:
    error = refusal(text)
    assert expected in error.message
    assert error.location.line == line and error.location.column is not None


def test_world_size_limits_say_which_limit(monkeypatch: pytest.MonkeyPatch) -> None:
    import clarinav.world.validate as validate

    monkeypatch.setattr(validate, "LIMITS", WorldLimits(regions=1, name_chars=12, vertices=3, description_chars=5))
    assert "2 regions is more than the limit of 1" in refusal(TINY.replace("name: tiny", "name: t")).message
    one = "name: tiny\nregions:\n  - id: a\n    shape: {box: [[0, 0], [4, 4]]}\n"
    assert "longer than the limit of 12" in refusal(one.replace("id: a", "id: a\n    name: a very long name")).message
    assert "longer than the limit of 5" in refusal("description: a long story\n" + one).message
    four = one.replace("{box: [[0, 0], [4, 4]]}", "{polygon: [[0, 0], [4, 0], [4, 4], [0, 4]]}")
    assert "4 vertices is more than the limit of 3" in refusal(four).message


def test_a_large_description_is_refused_by_default() -> None:
    error = refusal(TINY.replace("name: tiny", "name: tiny\ndescription: " + "words " * 1000))
    assert f"longer than the limit of {LIMITS.description_chars}" in error.message
    assert error.location.field == "description"


def test_errors_about_a_key_point_at_the_key() -> None:
    text = TINY.replace("  - id: b\n", "  - id: b\n    colour:\n      - red\n")
    error = refusal(text)
    assert "unknown key 'colour'" in error.message
    assert (error.location.line, error.location.column) == (6, 5)
    error = refusal("name: tiny\ncolour:\n  - red\nregions: []\n")
    assert (error.location.line, error.location.column) == (2, 1)


def test_inferred_connections_are_reported_and_explicit_ones_are_not() -> None:
    world = world_from_yaml(TINY, "tiny.yaml")
    [warning] = [w for w in world.warnings if "inferred" in w]
    assert "1 connection inferred from shared edges (a-b)" in warning
    explicit = world_from_yaml(TINY + "connections: [[a, b]]\n", "tiny.yaml")
    assert not any("inferred" in w for w in explicit.warnings)


def test_positions_survive_the_bounded_parser() -> None:
    data, where = load_yaml("name: x\nregions:\n  - id: a\n    shape: {box: [[0, 0], [1, 1]]}\n", "f.yaml")
    assert data == {"name": "x", "regions": [{"id": "a", "shape": {"box": [[0, 0], [1, 1]]}}]}
    assert (where.locate(("regions", 0, "shape")).line, where.locate(("regions", 0, "shape")).column) == (4, 5)
    assert where.locate(("regions", 0, "shape", "box", 1)).column == 27
    assert load_yaml("", "f.yaml")[0] is None
    assert load_yaml("on: yes\nn: ~\nf: 1.5e+3\n")[0] == {True: True, "n": None, "f": 1500.0}
