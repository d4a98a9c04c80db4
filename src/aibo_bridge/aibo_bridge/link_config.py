"""The link's settings (aibo_node's parameters of the same names), validated on construction."""
from __future__ import annotations

import math
from dataclasses import dataclass

from cpg_core.errors import CpgConfigError


@dataclass(frozen=True)
class LinkConfig:
    host: str
    port: int
    frame_period_s: float
    connect_timeout_s: float
    reconnect_backoff_initial_s: float
    reconnect_backoff_max_s: float
    silence_timeout_s: float
    ping_period_s: float
    motors_off_on_shutdown: bool
    realtime_priority: int = 0        # > 0: run the link thread SCHED_FIFO at this priority (needs CAP_SYS_NICE)
    # the back-off starts afresh only after a connection stayed up this long with read-back arriving (a server
    # that accepts and closes at once must not get a reconnect every reconnect_backoff_initial_s)
    reconnect_backoff_reset_after_s: float = 3.0
    # no new targets for this long (the CPG node is gone): stop sending frames; the servos hold the last ones
    targets_timeout_s: float = 1.0

    def __post_init__(self) -> None:
        if not self.host or not isinstance(self.host, str):
            raise CpgConfigError("host", self.host, "a host name or IP address")
        if isinstance(self.port, bool) or not isinstance(self.port, int) or not 1 <= self.port <= 65535:
            raise CpgConfigError("port", self.port, "an int in 1..65535")
        for name in ("frame_period_s", "connect_timeout_s", "reconnect_backoff_initial_s", "reconnect_backoff_max_s",
                     "silence_timeout_s", "ping_period_s", "reconnect_backoff_reset_after_s", "targets_timeout_s"):
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v) or v <= 0:
                raise CpgConfigError(name, v, "a finite number of seconds > 0")
        if isinstance(self.realtime_priority, bool) or not isinstance(self.realtime_priority, int) \
                or not 0 <= self.realtime_priority <= 99:
            raise CpgConfigError("realtime_priority", self.realtime_priority, "an int in 0..99 (0 = normal)")
        if self.reconnect_backoff_max_s < self.reconnect_backoff_initial_s:
            raise CpgConfigError("reconnect_backoff_max_s", self.reconnect_backoff_max_s,
                                 f">= reconnect_backoff_initial_s ({self.reconnect_backoff_initial_s})")
