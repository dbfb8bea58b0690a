"""Every MiniLM embedder of a process shares one model: its weights are read and checked once."""

from __future__ import annotations

import threading

import pytest

from clarinav.language.embedders import get_embedder, shared_minilm
from clarinav.language.embedders.minilm import minilm_installed

pytestmark = pytest.mark.skipif(not minilm_installed(), reason="the MiniLM model package is not installed")


def test_cached_and_plain_minilm_embedders_share_the_model():
    cached, plain = get_embedder("minilm"), get_embedder("minilm", cached=False)
    assert cached.inner is plain is shared_minilm()


def test_threads_asking_at_once_get_the_same_model():
    found = []
    threads = [threading.Thread(target=lambda: found.append(shared_minilm())) for _ in range(4)]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join()
    assert len(found) == 4 and all(model is found[0] for model in found)
