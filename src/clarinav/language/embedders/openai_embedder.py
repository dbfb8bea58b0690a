"""OpenAI embeddings (the paper used text-embedding-ada-002) through the official `openai` SDK.

OPENAI_API_KEY and OPENAI_BASE_URL configure it as they do the SDK; with neither, the error says so in one line. The response is untrusted input: its length,
order, dimension and values are checked before any vector is used.
"""

from __future__ import annotations

import math
import os
from collections.abc import Sequence

import numpy as np

from clarinav.errors import ClarinavError, InputError
from clarinav.language.embedders.base import l2_normalise

DEFAULT_MODEL = "text-embedding-3-small"
DEFAULT_BASE_URL = "https://api.openai.com/v1"
BATCH_SIZE = 256


class EmbeddingServiceError(ClarinavError):
    """The embedding service failed or answered with something that is not a valid embedding (exit 3)."""

    exit_code = 3


class OpenAIEmbedder:
    """Vectors from an OpenAI-compatible /v1/embeddings endpoint; `dim` is learnt from the first answer."""

    def __init__(self, model: str = DEFAULT_MODEL, api_key: str | None = None, base_url: str | None = None,
                 timeout: float = 30.0) -> None:
        import openai

        from clarinav.llm.openai_backend import PLACEHOLDER_API_KEY

        base_url = base_url or os.environ.get("OPENAI_BASE_URL") or None
        api_key = api_key or os.environ.get("OPENAI_API_KEY") or None
        if api_key is None and base_url is None:
            raise InputError("OpenAI embeddings need OPENAI_API_KEY (or OPENAI_BASE_URL for a local "
                             "OpenAI-compatible server); without either, use --embedder minilm or tfidf")
        try:
            self.client = openai.OpenAI(api_key=api_key or PLACEHOLDER_API_KEY, base_url=base_url,
                                        timeout=timeout, max_retries=2)
        except openai.OpenAIError as error:
            raise EmbeddingServiceError(f"cannot use OpenAI embeddings: {' '.join(str(error).split())}") from error
        self.model = model
        url = str(self.client.base_url).rstrip("/")
        # Vectors from a different endpoint (a local server, a stub) must never share cache entries.
        self.name = f"openai:{model}" if url == DEFAULT_BASE_URL else f"openai:{model}@{url}"
        self._dim: int | None = None

    @property
    def dim(self) -> int:
        if self._dim is None:
            self.embed(["dimension probe"])
        assert self._dim is not None
        return self._dim

    def embed(self, texts: Sequence[str]) -> np.ndarray:
        texts = list(texts)
        rows: list[list[float]] = []
        for start in range(0, len(texts), BATCH_SIZE):
            rows.extend(self._request(texts[start:start + BATCH_SIZE]))
        if not rows:
            return np.zeros((0, self._dim or 0), dtype=np.float32)
        return l2_normalise(np.asarray(rows, dtype=np.float32))

    def _request(self, batch: list[str]) -> list[list[float]]:
        import openai

        # The API rejects empty strings; a single space embeds "nothing" just as well.
        inputs = [text if text.strip() else " " for text in batch]
        try:
            response = self.client.embeddings.create(model=self.model, input=inputs)
        except openai.APIConnectionError as error:
            raise EmbeddingServiceError(f"embedding request to {self.name} failed: cannot reach "
                                        f"{self.client.base_url} (check OPENAI_BASE_URL)") from error
        except (openai.AuthenticationError, openai.PermissionDeniedError) as error:
            raise EmbeddingServiceError(f"embedding request to {self.name} failed: the key was refused "
                                        f"(HTTP {error.status_code}; check OPENAI_API_KEY)") from error
        except openai.APIStatusError as error:
            raise EmbeddingServiceError(f"embedding request to {self.name} failed: HTTP "
                                        f"{error.status_code}") from error
        except openai.OpenAIError as error:
            raise EmbeddingServiceError(f"embedding request to {self.name} failed: "
                                        f"{' '.join(str(error).split())}") from error
        data = sorted(response.data, key=lambda item: item.index)
        if [item.index for item in data] != list(range(len(batch))):
            raise EmbeddingServiceError(f"{self.name} returned {len(data)} embeddings for {len(batch)} texts")
        vectors = [list(item.embedding) for item in data]
        for vector in vectors:
            if not vector or not all(isinstance(v, (int, float)) and math.isfinite(v) for v in vector):
                raise EmbeddingServiceError(f"{self.name} returned a malformed embedding")
            if self._dim is None:
                self._dim = len(vector)
            if len(vector) != self._dim:
                raise EmbeddingServiceError(f"{self.name} returned vectors of length {len(vector)} "
                                            f"and {self._dim}")
        return vectors
