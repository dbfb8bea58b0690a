"""Failed-login throttling: an address that sends too many wrong tokens waits before it may try again.

A bearer token is 256 random bits, so guessing one is hopeless, but an unthrottled server would still
spend a database lookup on every guess and never tell a scripted client to stop. Each address (the
socket's peer; behind a proxy, the address uvicorn takes from X-Forwarded-For when the proxy is trusted
with --forwarded-allow-ips) may fail `limit` times within `window_s`; then every request with a token
from it is answered 429 with Retry-After, without the token being checked, until its oldest failure in
the window expires. Counts live in the process (each worker counts on its own) and are bounded in number
of addresses, so the throttle itself cannot be made to grow without bound.
"""

from __future__ import annotations

import math
import threading
import time
from collections import OrderedDict, deque
from collections.abc import Callable

MAX_ADDRESSES = 10_000


class FailedLoginThrottle:
    """Sliding-window counts of failed token checks per client address."""

    def __init__(self, limit: int = 20, window_s: float = 60.0, clock: Callable[[], float] = time.monotonic) -> None:
        self.limit, self.window_s, self._clock = limit, window_s, clock
        self._failures: OrderedDict[str, deque[float]] = OrderedDict()
        self._lock = threading.Lock()

    def retry_after(self, address: str) -> int | None:
        """Seconds `address` must wait before its next try, or None when it may try now."""
        with self._lock:
            times = self._recent(address)
            if times is None or len(times) < self.limit:
                return None
            return max(1, math.ceil(times[0] + self.window_s - self._clock()))

    def failed(self, address: str) -> None:
        """Record one wrong token from `address`."""
        with self._lock:
            times = self._recent(address)
            if times is None:
                times = self._failures[address] = deque(maxlen=max(1, self.limit))
                while len(self._failures) > MAX_ADDRESSES:
                    self._failures.popitem(last=False)
            times.append(self._clock())
            self._failures.move_to_end(address)

    def _recent(self, address: str) -> deque[float] | None:
        times = self._failures.get(address)
        if times is None:
            return None
        horizon = self._clock() - self.window_s
        while times and times[0] <= horizon:
            times.popleft()
        if not times:
            del self._failures[address]
            return None
        return times
