"""``gait: auto``: a velocity command picks the gait by its forward speed, through the CPG's smooth transition.

The gaits of ``auto_gait.order`` in config/steering.yaml are listed slowest first; a speed goes to the first of
them whose measured speed range (its speed map) holds it, so the walk serves every speed it can make and the trot
takes over above. Two things keep it from chattering at an edge: the gait in force keeps a speed up to
``hysteresis_mps`` beyond its range (it saturates there, and /diagnostics says so), and after a switch the next
one waits ``min_dwell_s`` (a transition takes about a gait cycle). A zero forward speed (a stop, or a turn on the
spot) keeps the gait in force. Pure Python, no ROS: cpg_node and the sans-ROS runner share it through
`cpg_core.steering.SteeredController`.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Mapping, Sequence

from .errors import CpgConfigError, finite

AUTO = "auto"   # the gait command that hands the choice to the velocity command


@dataclass(frozen=True)
class AutoGaitConfig:
    order: tuple[str, ...]     # the gaits auto may pick, slowest first
    hysteresis_mps: float      # the gait in force keeps a speed this far beyond its measured range
    min_dwell_s: float         # at least this long after a switch before the next one


def auto_gait_config(where: str, spec: Any, steerable: Sequence[str]) -> AutoGaitConfig | None:
    """The ``auto_gait`` section of config/steering.yaml (None: the file has none, ``gait: auto`` is refused)."""
    if spec is None:
        return None
    keys = {"order", "hysteresis_mps", "min_dwell_s"}
    if not isinstance(spec, Mapping) or set(spec) != keys:
        raise CpgConfigError(where, spec, f"a mapping with the keys {sorted(keys)}")
    order = spec["order"]
    if (not isinstance(order, list) or len(order) < 2 or len(set(order)) != len(order)
            or not all(isinstance(g, str) and g in steerable for g in order)):
        raise CpgConfigError(f"{where}.order", order, f"two or more different gaits among {list(steerable)}, "
                                                      "slowest first")
    return AutoGaitConfig(tuple(order),
                          finite(f"{where}.hysteresis_mps", spec["hysteresis_mps"], 0.0, 1.0, unit="m/s"),
                          finite(f"{where}.min_dwell_s", spec["min_dwell_s"], 0.0, 60.0, unit="s"))


class AutoGait:
    """Which gait a forward speed command should run in (one instance per drive controller)."""

    def __init__(self, config: AutoGaitConfig, speed_ranges_mps: Mapping[str, tuple[float, float]]) -> None:
        missing = [g for g in config.order if g not in speed_ranges_mps]
        if missing:
            raise CpgConfigError("auto_gait.order", list(config.order),
                                 f"gaits with a speed map (none for {missing})")
        self.config = config
        self.ranges = {g: speed_ranges_mps[g] for g in config.order}
        self._since_switch_s = math.inf

    def reset(self) -> None:
        """A new drive: the first command may switch at once."""
        self._since_switch_s = math.inf

    def preferred(self, speed_mps: float, current: str) -> str:
        """The first gait of the order whose range holds |speed| (the current one's widened by the hysteresis);
        outside every range, the gait whose range is nearest (beyond them all: the one that reaches furthest)."""
        v = abs(speed_mps)
        for gait in self.config.order:
            lo, hi = self.ranges[gait]
            margin = self.config.hysteresis_mps if gait == current else 0.0
            if lo - margin <= v <= hi + margin:
                return gait
        return min(self.config.order, key=lambda g: max(self.ranges[g][0] - v, v - self.ranges[g][1]))

    def choose(self, dt: float, speed_mps: float, current: str) -> str:
        """The gait to run this tick: `preferred`, unless the last switch was under min_dwell_s ago or the
        speed is zero (then the gait in force; a gait outside the order is always left)."""
        self._since_switch_s += dt
        if speed_mps == 0.0 and current in self.ranges:
            return current
        want = self.preferred(speed_mps, current)
        if want != current and (current not in self.ranges or self._since_switch_s >= self.config.min_dwell_s):
            self._since_switch_s = 0.0
            return want
        return current
