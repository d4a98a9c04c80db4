"""Loop timing without ROS: the measured, clamped integration step and the achieved rate / jitter statistics."""
from __future__ import annotations

from collections import deque
from dataclasses import dataclass
from typing import Optional

import numpy as np

from cpg_node_kit.stats import summarise_ms


class StepClock:
    """Turns tick times (ns, from the node clock) into integration steps.

    The step is the MEASURED time since the previous tick, clamped to ``max_step_s`` so a stall (a paused
    simulator, a descheduled process) never makes the network jump. The first tick integrates one nominal
    period; a clock that goes backwards (a simulator reset) restarts the measurement and integrates nothing.
    """

    def __init__(self, nominal_step_s: float, max_step_s: float) -> None:
        self.nominal_step_s = nominal_step_s
        self.max_step_s = max_step_s
        self.last_ns: Optional[int] = None
        self.clamped_steps = 0   # ticks whose measured step exceeded max_step_s
        self.backward_jumps = 0

    def step(self, now_ns: int) -> float:
        last, self.last_ns = self.last_ns, now_ns
        if last is None:
            return self.nominal_step_s
        dt = (now_ns - last) * 1e-9
        if dt < 0.0:
            self.backward_jumps += 1
            return 0.0
        if dt > self.max_step_s:
            self.clamped_steps += 1
            return self.max_step_s
        return dt


@dataclass(frozen=True)
class RateStats:
    """Tick statistics over one reporting window (intervals in seconds)."""
    ticks: int
    rate_hz: float
    jitter_p50_s: float   # |interval - nominal period|, median
    jitter_p99_s: float
    jitter_max_s: float


class RateMonitor:
    """Collects tick times (ns) and summarises the achieved rate and interval jitter since the last summary."""

    def __init__(self, nominal_rate_hz: float, max_samples: int = 10000) -> None:
        self.nominal_rate_hz = nominal_rate_hz
        self._times: deque[int] = deque(maxlen=max_samples)
        self._last_ns: Optional[int] = None

    def tick(self, now_ns: int) -> None:
        self._times.append(now_ns)

    def summary(self) -> RateStats:
        times = np.fromiter(self._times, dtype=np.int64)
        # A full buffer may have dropped the window's oldest ticks: the previous window's last tick is then not
        # the neighbour of the oldest one kept, and joining them would invent one long interval.
        overflowed = len(self._times) == self._times.maxlen
        self._times.clear()
        if len(times):
            # Keep the newest tick so the next window's first interval is measured too.
            if self._last_ns is not None and not overflowed:
                times = np.concatenate(([self._last_ns], times))
            self._last_ns = int(times[-1])
        if len(times) < 2:
            return RateStats(0, 0.0, 0.0, 0.0, 0.0)
        intervals = np.diff(times) * 1e-9
        span = (times[-1] - times[0]) * 1e-9
        jitter = summarise_ms(np.abs(intervals - 1.0 / self.nominal_rate_hz))
        return RateStats(len(intervals), len(intervals) / span if span > 0 else 0.0,
                         jitter["p50_ms"] * 1e-3, jitter["p99_ms"] * 1e-3, jitter["max_ms"] * 1e-3)

    def reset(self, nominal_rate_hz: float) -> None:
        self.nominal_rate_hz = nominal_rate_hz
        self._times.clear()
        self._last_ns = None
