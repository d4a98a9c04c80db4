"""Per-joint velocity (slew) limit on joint targets: no target ever asks a servo for more than its max_velocity.

The CPG's targets can move faster than the robot's joints (walk at 2 Hz commands knees at ~1.9x their limit, a
5 Hz trot at amplitude 1.5 ~9x). A position servo given such targets lags or faults; the simulator silently
saturates. `VelocityLimiter` moves each output target towards the requested one by at most
``max_velocity * dt`` per step, so consecutive targets are continuous and never faster than the limit, and
reports how often and by how much it had to limit. Pure numpy, no ROS.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .errors import CpgConfigError


@dataclass(frozen=True)
class LimiterStats:
    ticks: int                 # steps seen
    limited_ticks: int         # steps in which at least one joint was slowed down
    worst_ratio: float         # max over steps and joints of |commanded velocity| / max_velocity (before limiting)

    @property
    def limited_fraction(self) -> float:
        return self.limited_ticks / self.ticks if self.ticks else 0.0


class VelocityLimiter:
    """Slew-rate limit of a target vector: ``|out(t) - out(t - dt)| <= max_velocity * dt`` joint by joint."""

    def __init__(self, max_velocity: np.ndarray, initial: np.ndarray) -> None:
        vmax = np.asarray(max_velocity, dtype=float)
        if vmax.ndim != 1 or not np.all(np.isfinite(vmax)) or not np.all(vmax > 0):
            raise CpgConfigError("max_velocity", vmax.tolist(), "one finite speed > 0 rad/s per joint")
        self.max_velocity = vmax
        self.position = np.array(initial, dtype=float)
        if self.position.shape != vmax.shape:
            raise CpgConfigError("initial", self.position.tolist(), f"{vmax.size} positions, one per joint")
        self._ticks = 0
        self._limited_ticks = 0
        self._worst = 0.0            # since construction
        self._worst_window = 0.0     # since the last `reset_worst`

    def apply(self, positions: np.ndarray, velocities: np.ndarray, dt: float) -> tuple[np.ndarray, np.ndarray, int]:
        """(positions, velocities, joints limited) after limiting the requested targets of one step of `dt` s.

        The commanded/limit ratio of the statistics is the analytic velocity's (what the CPG asks for), whatever
        the output's lag behind the requested position. Velocities out are capped at ±max_velocity; a limited joint moves
        at exactly max_velocity towards its requested position."""
        if not (math.isfinite(dt) and dt > 0.0):
            raise CpgConfigError("dt", dt, "a finite time step > 0 s")
        vmax = self.max_velocity
        step = positions - self.position
        allowed = vmax * dt
        ratio = float(np.max(np.abs(velocities) / vmax))
        self._ticks += 1
        self._worst = max(self._worst, ratio)
        self._worst_window = max(self._worst_window, ratio)
        limited = np.abs(step) > allowed
        n_limited = int(np.count_nonzero(limited))
        if n_limited:
            self._limited_ticks += 1
            out = self.position + np.clip(step, -allowed, allowed)
            vel = np.where(limited, np.sign(step) * vmax, np.clip(velocities, -vmax, vmax))
        else:
            out = np.array(positions, dtype=float)
            vel = np.clip(velocities, -vmax, vmax)
        self.position = out
        return out, vel, n_limited

    def stats(self) -> LimiterStats:
        return LimiterStats(self._ticks, self._limited_ticks, self._worst)

    def reset_worst(self) -> float:
        """The worst ratio since the last call (for a per-window report), then start a new window."""
        worst, self._worst_window = self._worst_window, 0.0
        return worst
