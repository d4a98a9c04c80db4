"""Pacing of fixed physics steps against a wall clock (pure: the caller passes the time in).

Step k+1 (advancing the simulation to (k+1) dt) is due at wall time t0 + (k+1 - k0) dt / real_time_factor, so the
simulated state is never ahead of the wall clock. If the loop falls behind by more than `max_lag_s` (a stall: the
machine was busy, a debugger paused us) the backlog is dropped instead of being run flat out, the reference is moved
to "now" and the event is counted: after a stall the simulation resumes at the target pace rather than racing.
A real_time_factor of 0 means unpaced: run as fast as the machine allows, in batches of `batch_steps`.

`eager=True` (new targets are waiting) lets the next step run up to one step early, so fresh targets reach the
physics without waiting for the next step boundary; the simulation is then at most one step ahead of the wall
clock, and the schedule itself does not move.
"""
from __future__ import annotations

from cpg_core.errors import finite


class StepPacer:
    """Decides how many physics steps are due at a given wall time."""

    def __init__(self, dt: float, real_time_factor: float, max_lag_s: float, batch_steps: int = 1) -> None:
        finite("dt", dt, 0.0, allowed="a finite step > 0 s", lo_open=True)
        finite("real_time_factor", real_time_factor, 0.0, allowed=">= 0 (0 = unpaced)")
        finite("max_lag_s", max_lag_s, 0.0, allowed="a finite time > 0 s", lo_open=True)
        self.dt = dt
        self.real_time_factor = real_time_factor
        self.max_lag_s = max_lag_s
        self.batch_steps = max(1, int(batch_steps))
        self.lag_resets = 0          # how many times a backlog was dropped
        self.dropped_s = 0.0         # wall time given up that way
        self._t0: float | None = None
        self._k0 = 0

    @property
    def paced(self) -> bool:
        return self.real_time_factor > 0

    @property
    def wall_period(self) -> float:
        """Wall seconds per physics step (0 when unpaced)."""
        return self.dt / self.real_time_factor if self.paced else 0.0

    def start(self, wall_now: float, steps_done: int = 0) -> None:
        """Anchor the schedule: `steps_done` steps are complete at `wall_now`."""
        self._t0 = wall_now
        self._k0 = steps_done

    def due_at(self, steps_done: int) -> float:
        """Wall time at which the next step (number steps_done + 1) is due."""
        if self._t0 is None:
            raise RuntimeError("StepPacer.start() was not called")
        return self._t0 + (steps_done + 1 - self._k0) * self.wall_period

    def steps_due(self, wall_now: float, steps_done: int, eager: bool = False) -> int:
        """How many steps to run now; drops the backlog (and counts it) if we are more than max_lag_s behind."""
        if not self.paced:
            return self.batch_steps
        lag = wall_now - self.due_at(steps_done)
        if lag < 0:
            return 1 if eager and lag >= -self.wall_period else 0
        if lag > self.max_lag_s:
            self.lag_resets += 1
            self.dropped_s += lag
            self.start(wall_now - self.wall_period, steps_done)  # exactly one step due now
            return 1
        return int(lag // self.wall_period) + 1

    def wait_s(self, wall_now: float, steps_done: int, eager: bool = False) -> float:
        """Seconds until the next step may run (0 when it is due or unpaced); see `steps_due` for eager."""
        if not self.paced:
            return 0.0
        early = self.wall_period if eager else 0.0
        return max(0.0, self.due_at(steps_done) - early - wall_now)
