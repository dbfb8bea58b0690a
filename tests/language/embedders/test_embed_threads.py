"""MiniLM's BLAS thread count follows the machine's load."""

from __future__ import annotations

import pytest

from clarinav.language.embedders import minilm


@pytest.mark.parametrize(("cores", "load", "expected"), [(2, 0.3, 2), (2, 1.5, 1), (8, 3.0, 8), (8, 7.5, 1), (1, 0.0, 1)])
def test_threads_follow_load(monkeypatch, cores: int, load: float, expected: int) -> None:
    monkeypatch.setattr(minilm.os, "cpu_count", lambda: cores)
    monkeypatch.setattr(minilm.os, "getloadavg", lambda: (load, load, load))
    assert minilm.blas_threads() == expected


def test_unknown_load_means_one_thread(monkeypatch) -> None:
    def unavailable() -> tuple[float, float, float]:
        raise OSError("no load average here")

    monkeypatch.setattr(minilm.os, "getloadavg", unavailable)
    assert minilm.blas_threads() == 1
