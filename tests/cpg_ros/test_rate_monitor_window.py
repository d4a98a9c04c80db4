"""RateMonitor when a reporting window holds more ticks than it keeps (long diagnostics period, high rate)."""
from __future__ import annotations

import pytest

from cpg_ros.timing import RateMonitor

PERIOD_NS = 1_000_000   # 1 kHz


def test_full_buffer_does_not_invent_a_long_interval():
    mon = RateMonitor(1000.0, max_samples=100)
    for k in range(50):
        mon.tick(k * PERIOD_NS)
    mon.summary()                                   # first window: 50 ticks, the last one remembered
    for k in range(50, 400):                        # 350 ticks, only the newest 100 are kept
        mon.tick(k * PERIOD_NS)
    stats = mon.summary()
    assert stats.ticks == 99
    assert stats.rate_hz == pytest.approx(1000.0)
    assert stats.jitter_max_s == pytest.approx(0.0, abs=1e-12)


def test_window_boundary_interval_still_measured():
    mon = RateMonitor(1000.0, max_samples=100)
    for k in range(10):
        mon.tick(k * PERIOD_NS)
    mon.summary()
    mon.tick(12 * PERIOD_NS)                        # two missed ticks across the boundary
    mon.tick(13 * PERIOD_NS)
    stats = mon.summary()
    assert stats.ticks == 2
    assert stats.jitter_max_s == pytest.approx(0.002)
