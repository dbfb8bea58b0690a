"""Bearer tokens: 32 random bytes shown once, kept only as a SHA-256 hash, compared in constant time.

A token is high-entropy, so a plain (unsalted, fast) hash is enough: nobody can guess a preimage, and the
hash can be the indexed lookup key. The final comparison still uses `hmac.compare_digest`, so the time a
check takes does not depend on how many leading characters of a guess match a stored hash.
"""

from __future__ import annotations

import hashlib
import hmac
import secrets

TOKEN_BYTES = 32
MAX_TOKEN_LENGTH = 128


def new_token() -> str:
    """A fresh URL-safe token (43 characters for 32 bytes)."""
    return secrets.token_urlsafe(TOKEN_BYTES)


def hash_token(token: str) -> str:
    """The hex SHA-256 of the token: what the database stores."""
    return hashlib.sha256(token.encode("utf-8")).hexdigest()


def same_hash(presented: str, stored: str) -> bool:
    """Constant-time equality of two token hashes."""
    return hmac.compare_digest(presented.encode("ascii"), stored.encode("ascii"))
