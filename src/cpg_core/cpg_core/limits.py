"""Per-joint velocity (slew) limit on joint targets: no target ever asks a servo for more than its max_velocity.

The CPG's targets can move faster than the robot's joints (walk at 2 Hz commands knees at ~1.9x their limit, a
5 Hz trot at amplitude 1.5 ~9x). A position servo given such targets lags or faults; the simulator silently
saturates. `VelocityLimiter` moves each output target towards the requested one by at most
``max_velocity * dt`` per step, so consecutive targets are continuous and never faster than the limit, and
reports how often and by how much it had to limit. With ``enforce=False`` it only measures (the targets pass
unchanged), so the ratio is reported whichever way the node runs. Pure numpy, no ROS.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .errors import CpgConfigError


@dataclass(frozen=True)
class LimiterStats:
    ticks: int                 # steps seen
    limited_ticks: int         # steps in which at least one joint asked for more than its limit (slowed if enforced)
    worst_ratio: float         # max over steps and joints of |commanded velocity| / max_velocity (before limiting)

    @property
    def limited_fraction(self) -> float:
        return self.limited_ticks / self.ticks if self.ticks else 0.0


class VelocityLimiter:
    """Slew-rate limit of a target vector: ``|out(t) - out(t - dt)| <= max_velocity * dt`` joint by joint."""

    def __init__(self, max_velocity: np.ndarray, initial: np.ndarray, enforce: bool = True) -> None:
        self.enforce = bool(enforce)
        vmax = np.asarray(max_velocity, dtype=float)
        if vmax.ndim != 1 or not np.all(np.isfinite(vmax)) or not np.all(vmax > 0):
            raise CpgConfigError("max_velocity", vmax.tolist(), "one finite speed > 0 rad/s per joint")
        self.max_velocity = vmax
        self.position = np.array(initial, dtype=float)
        if self.position.shape != vmax.shape:
            raise CpgConfigError("initial", self.position.tolist(), f"{vmax.size} positions, one per joint")
        self._neg_vmax = -vmax
        self._inv_vmax = 1.0 / vmax
        self._dt = math.nan
        self._allowed = self._neg_allowed = vmax
        self._ticks = 0
        self._limited_ticks = 0
        self._worst = 0.0            # since construction
        self._worst_window = 0.0     # since the last `reset_worst`

    def apply(self, positions: np.ndarray, velocities: np.ndarray, dt: float) -> tuple[np.ndarray, np.ndarray, int]:
        """(positions, velocities, joints limited) after limiting the requested targets of one step of `dt` s.

        The commanded/limit ratio of the statistics is the analytic velocity's (what the CPG asks for), whatever
        the output's lag behind the requested position. Velocities out are capped at ±max_velocity; a limited
        joint moves at exactly max_velocity towards its requested position. New arrays are returned."""
        if not (math.isfinite(dt) and dt > 0.0):
            raise CpgConfigError("dt", dt, "a finite time step > 0 s")
        vmax, neg_vmax = self.max_velocity, self._neg_vmax
        if dt != self._dt:                    # the usual case is a fixed tick: keep its step bounds
            self._dt, self._allowed = dt, vmax * dt
            self._neg_allowed = -self._allowed
        ratio = float(np.max(np.abs(velocities) * self._inv_vmax))
        self._ticks += 1
        if ratio > self._worst_window:
            self._worst_window = ratio
            self._worst = max(self._worst, ratio)
        if not self.enforce:                  # measure only
            if ratio > 1.0:
                self._limited_ticks += 1
            self.position = positions
            return positions, velocities, 0
        vel = np.minimum(velocities, vmax)
        np.maximum(vel, neg_vmax, out=vel)
        step = positions - self.position
        moved = np.minimum(step, self._allowed)
        np.maximum(moved, self._neg_allowed, out=moved)
        n_limited = int(np.count_nonzero(moved != step))
        if n_limited:
            self._limited_ticks += 1
            limited = moved != step
            vel[limited] = np.copysign(vmax[limited], step[limited])
            moved += self.position
            self.position = moved
        else:
            self.position = np.array(positions, dtype=float)
        return self.position.copy(), vel, n_limited

    def stats(self) -> LimiterStats:
        return LimiterStats(self._ticks, self._limited_ticks, self._worst)

    def reset_worst(self) -> float:
        """The worst ratio since the last call (for a per-window report), then start a new window."""
        worst, self._worst_window = self._worst_window, 0.0
        return worst
