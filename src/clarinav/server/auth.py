"""Bearer-token authentication: every API route depends on `current_user`; a missing or wrong token is 401,
and an address that sent too many wrong tokens lately is 429 (`clarinav.server.throttle`)."""

from __future__ import annotations

from typing import Annotated

from fastapi import Depends, HTTPException, Request
from fastapi.security import HTTPAuthorizationCredentials, HTTPBearer

from clarinav.server.database import User
from clarinav.server.services import Services
from clarinav.server.throttle import FailedLoginThrottle
from clarinav.server.tokens import MAX_TOKEN_LENGTH
from clarinav.timing import phase

bearer = HTTPBearer(auto_error=False, description="A token printed by `clarinav users add NAME`.")
CHALLENGE = {"WWW-Authenticate": "Bearer"}


def services(request: Request) -> Services:
    """The app's database, world catalogue and dialog service (made at start-up)."""
    return request.app.state.services


Found = Annotated[Services, Depends(services)]
"""A route parameter of this type receives the app's services."""


def current_user(request: Request, credentials: Annotated[HTTPAuthorizationCredentials | None, Depends(bearer)],
                 found: Found) -> User:
    """The user whose token is in the Authorization header, else 401 (429 while the address is throttled)."""
    if credentials is None:
        raise HTTPException(401, "missing bearer token: send 'Authorization: Bearer <token>'", headers=CHALLENGE)
    throttle: FailedLoginThrottle = request.app.state.throttle
    address = request.client.host if request.client else "unknown"
    wait = throttle.retry_after(address)
    if wait is not None:
        raise HTTPException(429, f"too many wrong tokens from this address; try again in {wait} s",
                            headers={"Retry-After": str(wait)})
    token = credentials.credentials
    with phase("auth"):
        user = found.database.user_for_token(token) if len(token) <= MAX_TOKEN_LENGTH else None
    if user is None:
        throttle.failed(address)
        raise HTTPException(401, "invalid bearer token", headers=CHALLENGE)
    return user


CurrentUser = Annotated[User, Depends(current_user)]
"""A route parameter of this type receives the authenticated user (and makes the route need a token)."""
