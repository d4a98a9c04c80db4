"""The link's timing decisions as pure state driven by (event, now): no socket, no thread, no clock of its own.

`transport.UrbiLink`'s thread owns the socket and asks this object what to do: how long to back off after a
failure, when a frame is due (and how many ticks a late wake-up skips: never a burst), whether the robot has
gone silent, when to ping, whether the targets are stale and when a connection has proved healthy (only then
does a later failure start the back-off afresh). Every rule is unit-tested in milliseconds.
"""
from __future__ import annotations

from typing import Optional

from .link_config import LinkConfig


class LinkSession:
    def __init__(self, config: LinkConfig) -> None:
        self.config = config
        self.backoff_s = config.reconnect_backoff_initial_s   # the wait after the next failure
        self.established = False       # this connection stayed up with read-back for reconnect_backoff_reset_after_s
        self.frames_missed = 0
        self._healthy_at = 0.0
        self._readback_at_connect = 0
        self._next_frame = 0.0
        self._next_ping = 0.0
        self._ping_sent: Optional[float] = None
        self._last_rx = 0.0

    # -- connection lifecycle ------------------------------------------------------------------------------
    def failed(self) -> float:
        """A connect failed or a connection was lost: the wait before the next attempt (then it doubles, up to
        the cap). A connection that had proved healthy starts the back-off afresh."""
        cfg = self.config
        if self.established:
            self.backoff_s = cfg.reconnect_backoff_initial_s
            self.established = False
        wait = self.backoff_s
        self.backoff_s = min(self.backoff_s * 2.0, cfg.reconnect_backoff_max_s)
        return wait

    def opened(self, now: float) -> None:
        """The socket is open; the banner is being read (silence counts from here)."""
        self.established = False
        self._last_rx = now

    def streaming(self, now: float, readback_seq: int) -> None:
        """`motors on` and the streams are written: frames and pings start now."""
        self._healthy_at = now + self.config.reconnect_backoff_reset_after_s
        self._readback_at_connect = readback_seq
        self._next_frame = self._next_ping = now
        self._ping_sent = None

    def received(self, now: float) -> None:
        self._last_rx = now

    def check_health(self, now: float, readback_seq: int) -> bool:
        """True once the connection has been up long enough with read-back arriving (sticky)."""
        if not self.established and now >= self._healthy_at and readback_seq != self._readback_at_connect:
            self.established = True
        return self.established

    # -- frame clock ---------------------------------------------------------------------------------------
    def wait_s(self, now: float) -> float:
        """Time until the next frame is due (0 if it is)."""
        return max(0.0, self._next_frame - now)

    def frame_due(self, now: float) -> Optional[float]:
        """The tick time of the frame to send now, or None. A wake-up later than a whole period skips the lost
        ticks (counted in frames_missed): one frame, never a burst of old ones."""
        if now < self._next_frame:
            return None
        period = self.config.frame_period_s
        late = now - self._next_frame
        if late >= period:
            skipped = int(late // period)
            self.frames_missed += skipped
            self._next_frame += skipped * period
        tick = self._next_frame
        self._next_frame += period
        return tick

    # -- liveness ------------------------------------------------------------------------------------------
    def silence(self, now: float) -> Optional[str]:
        """Why the connection must be dropped (the robot streams every 32 ms), or None."""
        quiet = now - self._last_rx
        if quiet > self.config.silence_timeout_s:
            return f"robot silent for {quiet:.2f} s (limit {self.config.silence_timeout_s} s)"
        return None

    def ping_due(self, now: float) -> bool:
        """Time to send a round-trip query (a reply lost for silence_timeout_s is given up and retried)."""
        if self._ping_sent is not None and now - self._ping_sent > self.config.silence_timeout_s:
            self._ping_sent = None
        return self._ping_sent is None and now >= self._next_ping

    def ping_sent(self, now: float) -> None:
        self._ping_sent = now
        self._next_ping = now + self.config.ping_period_s

    def ping_reply(self, now: float) -> Optional[float]:
        """The round-trip time of the reply to the outstanding ping, or None if none is outstanding."""
        if self._ping_sent is None:
            return None
        rtt, self._ping_sent = now - self._ping_sent, None
        return rtt

    def targets_stale(self, now: float, targets_at: float) -> bool:
        """No new targets for targets_timeout_s: the CPG node is gone, frames stop, the servos hold."""
        return now - targets_at > self.config.targets_timeout_s
