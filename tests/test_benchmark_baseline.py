"""benchmarks/baseline.py, the `--baseline-src` of the latency benchmarks: each worker runs the other checkout's
code, both get the same inputs, they take turns A B B A ..., and what the measured code prints does not spoil
the results."""

from __future__ import annotations

import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "benchmarks"))

from baseline import compare, run_rounds  # noqa: E402

WORKER = '''
from pathlib import Path

from baseline import serve


def prepare(inputs):
    print("a line the measured code prints")
    import clarinav
    return getattr(clarinav, "MARK", 1.0), inputs


def measure_round(state):
    mark, inputs = state
    with open(inputs["log"], "a") as log:
        log.write(f"{mark}\\n")
    return {"mark": [(mark * inputs["scale"], mark)]}


serve(prepare, measure_round)
'''


def test_the_two_checkouts_take_turns_on_the_same_inputs(tmp_path, capsys):
    script = tmp_path / "worker.py"
    script.write_text(WORKER)
    other = tmp_path / "other" / "src"
    (other / "clarinav").mkdir(parents=True)
    (other / "clarinav" / "__init__.py").write_text("MARK = 2.0\n")
    log = tmp_path / "order.log"
    ours, theirs = run_rounds(script, {"scale": 0.001, "log": str(log)}, 3, other)
    assert ours == {"mark": [(0.001, 1.0)] * 3}
    assert theirs == {"mark": [(0.002, 2.0)] * 3}
    assert log.read_text().split() == ["1.0", "2.0", "2.0", "1.0", "1.0", "2.0"]
    compare("test", {"mark": "mark"}, ours, theirs, other)
    table = capsys.readouterr().out
    assert "| mark" in table and "0.50" in table


def test_without_a_baseline_only_this_checkout_runs(tmp_path):
    script = tmp_path / "worker.py"
    script.write_text(WORKER)
    ours, theirs = run_rounds(script, {"scale": 1.0, "log": str(tmp_path / "order.log")}, 2, None)
    assert theirs is None and ours == {"mark": [(1.0, 1.0)] * 2}
