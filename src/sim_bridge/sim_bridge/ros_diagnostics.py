"""Counters and latency windows of the simulator node, and their /diagnostics status (one DiagnosticStatus)."""
from __future__ import annotations

import threading
from dataclasses import dataclass, field

import numpy as np
from diagnostic_msgs.msg import DiagnosticStatus, KeyValue

from cpg_core.errors import quote

UNKNOWN_NAMES_KEPT = 16    # distinct unknown joint names remembered (and shown); hostile input cannot grow more


class LatencyWindow:
    """Latency samples (s) collected by one thread and drained by another, with percentiles over each drain."""

    def __init__(self, capacity: int = 20000) -> None:
        self._lock = threading.Lock()
        self._samples: list[float] = []
        self._capacity = capacity
        self.total = 0

    def add(self, seconds: float) -> None:
        with self._lock:
            if len(self._samples) < self._capacity:
                self._samples.append(seconds)
            self.total += 1

    def drain(self) -> dict[str, float]:
        """p50/p99/max (ms) and count of the samples since the last drain (empty dict if none)."""
        with self._lock:
            samples, self._samples = self._samples, []
        if not samples:
            return {}
        a = np.asarray(samples) * 1e3
        return {"p50_ms": float(np.percentile(a, 50)), "p99_ms": float(np.percentile(a, 99)),
                "max_ms": float(a.max()), "count": float(a.size)}


@dataclass
class SimCounters:
    """What the node counts; written by the executor and physics threads (single int/float stores)."""
    targets_received: int = 0        # accepted joint_targets messages
    targets_applied: int = 0         # target vectors handed to the physics (a burst between steps counts once)
    rejected: dict[str, int] = field(default_factory=dict)   # by kind: length, non_finite, duplicate, empty
    unknown_names: set[str] = field(default_factory=set)   # the first UNKNOWN_NAMES_KEPT distinct ones
    unknown_name_occurrences: int = 0    # every unknown name in every accepted message, kept or not
    clamped_total: int = 0           # joints clamped to their limits, summed over applied target vectors
    clamped_last: int = 0            # in the last applied vector
    resets: int = 0

    def note_unknown(self, name: str) -> bool:
        """Count one unknown name; True if it is new and remembered (the first UNKNOWN_NAMES_KEPT only)."""
        self.unknown_name_occurrences += 1
        if name in self.unknown_names or len(self.unknown_names) >= UNKNOWN_NAMES_KEPT:
            return False
        self.unknown_names.add(name)
        return True

    def unknown_names_text(self) -> str:
        """The remembered unknown names, each quoted short (a 1 MB name shows as a prefix)."""
        return ", ".join(quote(n) for n in sorted(self.unknown_names))


def _kv(key: str, value) -> KeyValue:
    if isinstance(value, float):
        value = f"{value:.6g}"
    return KeyValue(key=key, value=str(value))


def sim_status(name: str, hardware_id: str, counters: SimCounters, *, stale: bool, since_target_s: float | None,
               sim_time_s: float, dt: float, rtf_target: float, rtf_measured: float | None, lag_resets: int,
               receive_to_apply: dict[str, float], stamp_to_apply: dict[str, float]) -> DiagnosticStatus:
    """One DiagnosticStatus: WARN while the targets are stale (none yet, or none within the watchdog timeout)."""
    status = DiagnosticStatus(name=name, hardware_id=hardware_id)
    if counters.targets_received == 0:
        status.level, status.message = DiagnosticStatus.WARN, "no joint_targets received yet: holding the start pose"
    elif stale:
        status.level = DiagnosticStatus.WARN
        status.message = f"joint_targets stale ({since_target_s:.2f} s): holding the last targets"
    else:
        status.level, status.message = DiagnosticStatus.OK, "following joint_targets"
    values = [
        _kv("targets_received", counters.targets_received),
        _kv("targets_applied", counters.targets_applied),
        _kv("targets_stale", str(stale).lower()),
        _kv("seconds_since_last_target", float("nan") if since_target_s is None else since_target_s),
        _kv("rejected_messages", sum(counters.rejected.values())),
    ]
    values += [_kv(f"rejected_{kind}", n) for kind, n in sorted(counters.rejected.items())]
    values += [
        _kv("unknown_joint_names", counters.unknown_names_text()),
        _kv("unknown_joint_name_occurrences", counters.unknown_name_occurrences),
        _kv("clamped_joints_total", counters.clamped_total),
        _kv("clamped_joints_last", counters.clamped_last),
        _kv("resets", counters.resets),
        _kv("sim_time_s", sim_time_s),
        _kv("physics_dt_s", dt),
        _kv("real_time_factor_target", rtf_target),
        _kv("real_time_factor", float("nan") if rtf_measured is None else rtf_measured),
        _kv("lag_resets", lag_resets),
    ]
    for prefix, stats in (("receive_to_apply", receive_to_apply), ("stamp_to_apply", stamp_to_apply)):
        for key in ("p50_ms", "p99_ms", "max_ms", "count"):
            if key in stats:
                values.append(_kv(f"{prefix}_{key}", stats[key] if key != "count" else int(stats[key])))
    status.values = values
    return status
