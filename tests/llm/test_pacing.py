"""Backoff, Retry-After parsing and the token bucket, on a fake clock."""

from __future__ import annotations

import random
from datetime import UTC, datetime, timedelta
from email.utils import format_datetime

import pytest

from clarinav.llm.pacing import RetryPolicy, TokenBucket, retry_after_seconds


def test_backoff_doubles_up_to_the_cap_with_bounded_jitter():
    policy = RetryPolicy(backoff_base=1.0, backoff_max=5.0)
    rng = random.Random(1)
    for attempt, ceiling in enumerate([1, 2, 4, 5, 5]):
        delays = [policy.backoff(attempt, rng) for _ in range(50)]
        assert all(ceiling / 2 <= d <= ceiling for d in delays)
        assert len(set(delays)) > 1


def test_backoff_is_reproducible_with_a_seed():
    policy = RetryPolicy()
    first = [policy.backoff(n, random.Random(3)) for n in range(4)]
    assert first == [policy.backoff(n, random.Random(3)) for n in range(4)]


def test_negative_settings_are_refused():
    with pytest.raises(ValueError):
        RetryPolicy(max_retries=-1)


def test_retry_after_forms():
    now = datetime(2026, 1, 1, 12, 0, 0, tzinfo=UTC)
    assert retry_after_seconds({"Retry-After": "7"}) == 7.0
    assert retry_after_seconds({"retry-after": "0.5"}) == 0.5
    assert retry_after_seconds({"retry-after-ms": "250", "retry-after": "9"}) == 0.25
    date = format_datetime(now + timedelta(seconds=30), usegmt=True)
    assert retry_after_seconds({"Retry-After": date}, now=now) == pytest.approx(30.0)
    assert retry_after_seconds({"Retry-After": format_datetime(now - timedelta(seconds=5), usegmt=True)},
                               now=now) == 0.0
    assert retry_after_seconds({"Retry-After": "soon"}) is None
    assert retry_after_seconds({}) is None and retry_after_seconds(None) is None


class FakeClock:
    def __init__(self) -> None:
        self.now = 100.0
        self.slept: list[float] = []

    def __call__(self) -> float:
        return self.now

    def sleep(self, seconds: float) -> None:
        self.slept.append(seconds)
        self.now += seconds


def test_token_bucket_spaces_requests_at_the_rate():
    clock = FakeClock()
    bucket = TokenBucket(per_minute=120, clock=clock, sleep=clock.sleep)
    assert [bucket.acquire() for _ in range(4)] == [0.0, pytest.approx(0.5), pytest.approx(0.5),
                                                    pytest.approx(0.5)]
    assert clock.now == pytest.approx(101.5)


def test_token_bucket_allows_a_burst_then_refills():
    clock = FakeClock()
    bucket = TokenBucket(per_minute=60, burst=3, clock=clock, sleep=clock.sleep)
    assert [bucket.acquire() for _ in range(3)] == [0.0, 0.0, 0.0]
    assert bucket.acquire() == pytest.approx(1.0)
    clock.now += 10.0
    assert [bucket.acquire() for _ in range(3)] == [0.0, 0.0, 0.0]


def test_token_bucket_needs_a_positive_rate():
    with pytest.raises(ValueError):
        TokenBucket(per_minute=0)
