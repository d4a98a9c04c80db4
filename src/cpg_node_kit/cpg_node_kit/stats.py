"""Sample windows: the one percentile summary behind every latency and jitter figure on /diagnostics."""
from __future__ import annotations

import threading
from typing import Iterable

import numpy as np
import numpy.ma  # noqa: F401 - imported here, see below

# np.percentile imports numpy.ma on first use (12-20 ms): at import, not inside a node's first /diagnostics
# callback, which holds the tick's lock (the soak's gap of 11-13 ms one second after start)


def summarise_ms(samples_s: Iterable[float]) -> dict[str, float]:
    """p50 / p99 / max in ms and the count of samples given in seconds ({} for none)."""
    a = np.fromiter(samples_s, dtype=float) * 1e3
    if a.size == 0:
        return {}
    p50, p99 = np.percentile(a, [50, 99])
    return {"p50_ms": float(p50), "p99_ms": float(p99), "max_ms": float(a.max()), "count": float(a.size)}


class SampleWindow:
    """Samples added by one thread and drained by another (bounded: hostile rates cannot grow it)."""

    def __init__(self, capacity: int = 20000) -> None:
        self._lock = threading.Lock()
        self._samples: list[float] = []
        self._capacity = capacity

    def add(self, seconds: float) -> None:
        with self._lock:
            if len(self._samples) < self._capacity:
                self._samples.append(seconds)

    def drain(self) -> dict[str, float]:
        """`summarise_ms` of the samples since the last drain."""
        with self._lock:
            samples, self._samples = self._samples, []
        return summarise_ms(samples)
