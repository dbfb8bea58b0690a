"""OpenAI embeddings through the official SDK, against the stub server's /v1/embeddings."""

from __future__ import annotations

import numpy as np
import pytest

from clarinav.language.embedders.openai_embedder import EmbeddingServiceError, OpenAIEmbedder
from clarinav.llm.stub import StubLLMServer, stub_embedding


def test_vectors_come_back_in_order_and_unit_length():
    with StubLLMServer(embedding_dimensions=12) as stub:
        embedder = OpenAIEmbedder("text-embedding-ada-002", api_key="test", base_url=stub.base_url)
        vectors = embedder.embed(["go to the red room", "", "visit the hall"])
        assert vectors.shape == (3, 12)
        assert embedder.dim == 12
        np.testing.assert_allclose(vectors[0], stub_embedding("go to the red room", 12), atol=1e-6)
        np.testing.assert_allclose(np.linalg.norm(vectors, axis=1), 1.0, atol=1e-5)
        assert embedder.name.startswith("openai:text-embedding-ada-002@http://127.0.0.1")


def test_unreachable_service_is_a_clear_error():
    with StubLLMServer() as stub:
        url = stub.base_url
    embedder = OpenAIEmbedder(api_key="test", base_url=url, timeout=1.0)
    with pytest.raises(EmbeddingServiceError, match="embedding request"):
        embedder.embed(["go to the kitchen"])


def test_no_key_and_no_server_is_one_project_line(monkeypatch, capsys):
    from clarinav.cli.main import main

    monkeypatch.delenv("OPENAI_API_KEY", raising=False)
    monkeypatch.delenv("OPENAI_BASE_URL", raising=False)
    assert main(["analyze", "--world", "office", "--embedder", "openai", "go to the kitchen"]) == 2
    error = capsys.readouterr().err
    assert error.count("\n") == 1 and "OPENAI_API_KEY" in error and "api_key client option" not in error
