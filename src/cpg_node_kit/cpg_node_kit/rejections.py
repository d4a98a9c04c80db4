"""`RejectionLog`: bad input is logged, counted per kind and remembered for /diagnostics, and never floods.

A line is logged unless the same (kind, reason) was logged within `period_s`, and lines of every kind come
from one bucket (`burst` lines, refilled at `rate_hz`), so a flood of all-different bad values costs a few
lines a second; the next line logged says how many were not. Works with any logger that has error/warning
(rclpy's, or logging's), so it is testable without ROS.
"""
from __future__ import annotations

import time
from dataclasses import dataclass
from typing import Any, Callable, Optional

BURST = 20        # a user's burst of typos is still logged line by line
RATE_HZ = 5.0     # a flood is logged at this rate


@dataclass(frozen=True)
class Rejection:
    kind: str          # counted per kind: a command (gait, frequency_hz) or a message check (length, non_finite)
    what: str          # what was rejected, as logged: "/cpg/gait command", "joint_targets"
    reason: str        # names the value (quoted short) and what is allowed
    at: float          # clock() time


class RejectionLog:
    def __init__(self, logger: Any, period_s: float, clock: Callable[[], float] = time.monotonic,
                 burst: int = BURST, rate_hz: float = RATE_HZ, prefix: str = "rejected") -> None:
        self.logger = logger
        self.prefix = prefix   # "" for a log of warnings (unknown names, clamps): the reason alone is logged
        self.period_s = float(period_s)
        self.clock = clock
        self.burst, self.rate_hz = float(burst), float(rate_hz)
        self.counts: dict[str, int] = {}
        self.last: Optional[Rejection] = None
        self.suppressed = 0             # not logged since the last line
        self.since_report = False       # a rejection since the last `take_report`
        self._logged_at: dict[tuple[str, str], float] = {}
        self._tokens = self.burst
        self._tokens_at = clock()

    @property
    def total(self) -> int:
        return sum(self.counts.values())

    def reject(self, kind: str, reason: str, *, what: str = "", consequence: str = "",
               warning: bool = False) -> bool:
        """Count and maybe log one rejection ("rejected <what>: <reason>; <consequence>"); True if logged."""
        now = self.clock()
        what = what or kind
        self.counts[kind] = self.counts.get(kind, 0) + 1
        self.last = Rejection(kind, what, reason, now)
        self.since_report = True
        self._tokens = min(self.burst, self._tokens + (now - self._tokens_at) * self.rate_hz)
        self._tokens_at = now
        key = (what, reason)
        last = self._logged_at.get(key)
        if (last is not None and now - last < self.period_s) or self._tokens < 1.0:
            self.suppressed += 1
            return False
        if len(self._logged_at) > 4 * self.burst:   # bounded: hostile input cannot grow it
            self._logged_at = {k: t for k, t in self._logged_at.items() if now - t < self.period_s}
        self._logged_at[key] = now
        self._tokens -= 1.0
        more = f" ({self.suppressed} rejections since the last line not logged)" if self.suppressed else ""
        self.suppressed = 0
        head = f"{self.prefix} {what}: " if self.prefix else ""
        text = f"{head}{reason}{'; ' + consequence if consequence else ''}{more}"
        if warning:       # one call site per severity: rclpy refuses a call site whose severity changes
            self.logger.warning(text)
        else:
            self.logger.error(text)
        return True

    def take_report(self) -> bool:
        """True if something was rejected since the previous call (a /diagnostics period)."""
        seen, self.since_report = self.since_report, False
        return seen

    def diagnostic_values(self) -> dict[str, Any]:
        """The keys every node's /diagnostics carries about rejected input."""
        last = self.last
        values: dict[str, Any] = {
            "rejected_total": self.total,
            "last_rejected": last.what if last else "none",
            "last_rejection_reason": last.reason if last else "",
            "last_rejection_age_s": "" if last is None else round(self.clock() - last.at, 1),
        }
        values.update({f"rejected_{kind}": n for kind, n in sorted(self.counts.items())})
        return values
