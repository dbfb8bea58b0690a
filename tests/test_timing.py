"""Per-request phase timings: nothing is recorded without a recorder; phases add up, also from other threads."""

from __future__ import annotations

import contextvars
import threading

from clarinav.timing import Phases, add_time, current, phase, recording


def test_without_a_recorder_nothing_is_recorded():
    assert current() is None
    with phase("translate"):
        pass
    add_time("plan.search", 3.0)
    assert current() is None


def test_phases_add_up_in_the_order_they_first_ran():
    with recording(Phases()) as phases:
        with phase("translate"):
            pass
        add_time("plan.search", 2.0)
        add_time("plan.search", 3.0)
        with phase("translate"):
            pass
    names = [name for name, _ in phases.items()]
    assert names == ["translate", "plan.search"]
    assert dict(phases.items())["plan.search"] == 5.0
    assert current() is None


def test_a_thread_started_with_a_copy_of_the_context_adds_to_the_same_recorder():
    with recording(Phases()) as phases:
        worker = threading.Thread(target=contextvars.copy_context().run, args=(add_time, "turn", 7.0))
        worker.start()
        worker.join()
        bare = threading.Thread(target=add_time, args=("lost", 1.0))   # a thread without the context
        bare.start()
        bare.join()
    assert dict(phases.items()) == {"turn": 7.0}
