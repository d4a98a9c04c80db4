"""One trial's evaluation: the candidate mapping run on every condition with the sans-ROS runner.

Objective and constraints (constrained single objective, documented in the README):
- value (maximised): the worst forward speed over the conditions, m/s;
- constraints (<= 0 is feasible, Optuna's constraints_func convention): falls (count), worst footfall-lag error
  minus ``max_lag_error_cycles``, worst roll/pitch RMS minus ``max_roll_pitch_rms_deg``, and optionally the
  largest speed drop from one frequency to the next.
- reported, not optimised: mean cost of transport, worst heading drift, per-condition metrics.
Early stop: a short screening run of the first condition (lags far off or a fall -> pruned), then a fall in any
condition prunes the trial without running the rest.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any, Callable

import numpy as np

from cpg_core.mapping import MappingProfile, mapping_from_dict

from ..metrics import GaitMetrics
from ..physics import AiboSim
from ..runner import run_gait
from .space import Condition, TuningSpec

NO_LAG_ERROR = 0.5   # a leg without measurable touchdowns counts as the worst possible lag error


class Hopeless(Exception):
    """The candidate cannot meet the constraints: the trial should be pruned (the reason says why)."""


@dataclass
class Evaluation:
    speed_worst_mps: float
    lag_error_worst: float
    roll_pitch_rms_worst_deg: float
    falls: int
    speed_drop_worst_mps: float
    cost_of_transport_mean: float
    heading_drift_worst_deg: float
    runs: list[dict[str, Any]] = field(default_factory=list)

    def constraints(self, spec: TuningSpec) -> list[float]:
        c = [float(self.falls), self.lag_error_worst - spec.objective.max_lag_error_cycles,
             self.roll_pitch_rms_worst_deg - spec.objective.max_roll_pitch_rms_deg]
        if spec.objective.speed_rising_with_frequency:
            c.append(self.speed_drop_worst_mps)
        return c

    def attrs(self) -> dict[str, Any]:
        return {"speed_worst_mps": self.speed_worst_mps, "lag_error_worst": self.lag_error_worst,
                "roll_pitch_rms_worst_deg": self.roll_pitch_rms_worst_deg, "falls": self.falls,
                "speed_drop_worst_mps": self.speed_drop_worst_mps,
                "cost_of_transport_mean": self.cost_of_transport_mean,
                "heading_drift_worst_deg": self.heading_drift_worst_deg, "runs": self.runs}


def lag_error(m: GaitMetrics) -> float:
    errs = [abs(v) for v in m.lag_error.values()]
    return NO_LAG_ERROR if not errs or any(e != e for e in errs) else max(errs)


def run_summary(c: Condition, m: GaitMetrics) -> dict[str, Any]:
    """The per-condition numbers kept with a trial (JSON-safe)."""
    def num(x: float) -> float | None:
        return None if x is None or x != x else round(float(x), 5)
    return {"frequency_hz": c.frequency_hz, "amplitude": c.amplitude, "friction": c.friction,
            "mass_scale": c.mass_scale, "seed": c.seed, "speed_mps": num(m.forward_speed_mps),
            "lag_error": num(lag_error(m)), "lags": {k: num(v) for k, v in m.footfall_lag.items()},
            "roll_rms_deg": num(math.degrees(m.roll_rms_rad)), "pitch_rms_deg": num(math.degrees(m.pitch_rms_rad)),
            "fell": bool(m.fell), "heading_drift_deg": num(m.heading_drift_deg),
            "cost_of_transport": num(m.cost_of_transport), "duty_factor": {k: num(v) for k, v in m.duty_factor.items()}}


class SimPool:
    """Simulators kept per (friction, mass scale) for a worker's lifetime: building one costs more than a run."""

    def __init__(self, profile: Any) -> None:
        self._profile = profile
        self._sims: dict[tuple[float, float], AiboSim] = {}

    def get(self, friction: float, mass_scale: float) -> AiboSim:
        key = (friction, mass_scale)
        if key not in self._sims:
            self._sims[key] = AiboSim(profile=self._profile, friction=friction, mass_scale=mass_scale)
        return self._sims[key]

    def close(self) -> None:
        for sim in self._sims.values():
            sim.close()
        self._sims.clear()


def run_condition(spec: TuningSpec, mapping: MappingProfile, c: Condition, pool: SimPool,
                  duration_s: float | None = None, record_series: bool = False) -> GaitMetrics:
    return run_gait(spec.gait, duration_s or spec.duration_s, mapping=mapping, seed=c.seed,
                    frequency_hz=c.frequency_hz, amplitude=c.amplitude, warmup_s=min(spec.warmup_s,
                                                                                     0.5 * (duration_s or spec.duration_s)),
                    sim=pool.get(c.friction, c.mass_scale), record_series=record_series)


def evaluate_mapping(spec: TuningSpec, mapping_data: dict[str, Any], pool: SimPool,
                     progress: Callable[[int, float], None] | None = None) -> Evaluation:
    """Run every condition; raises Hopeless as soon as the candidate cannot be feasible (see module docstring).

    ``progress(k, worst_speed_so_far)`` is called after each condition (for Optuna's intermediate values).
    """
    mapping = mapping_from_dict(mapping_data, spec.profile, source=spec.output_mapping)
    first = spec.conditions[0]
    if spec.prune.screen_s > 0:
        m = run_condition(spec, mapping, first, pool, duration_s=spec.prune.screen_s)
        if m.fell:
            raise Hopeless(f"fell at {m.fall_time_s:.1f} s in the {spec.prune.screen_s:g} s screening run ({first.label()})")
        if lag_error(m) > spec.prune.max_lag_error_cycles:
            raise Hopeless(f"footfall lag error {lag_error(m):.2f} cycle > {spec.prune.max_lag_error_cycles:g} "
                           f"in the screening run ({first.label()})")
    rows: list[tuple[Condition, GaitMetrics]] = []
    for k, c in enumerate(spec.conditions):
        m = run_condition(spec, mapping, c, pool)
        if m.fell:
            raise Hopeless(f"fell at {m.fall_time_s:.1f} s ({c.label()})")
        rows.append((c, m))
        if progress is not None:
            progress(k, min(r.forward_speed_mps for _, r in rows))
    speeds = [m.forward_speed_mps for _, m in rows]
    by_freq: dict[float, list[float]] = {}
    for c, m in rows:
        by_freq.setdefault(c.frequency_hz, []).append(m.forward_speed_mps)
    freqs = sorted(by_freq)
    means = [float(np.mean(by_freq[f])) for f in freqs]
    drop = max([a - b for a, b in zip(means, means[1:])], default=0.0)
    cots = [m.cost_of_transport for _, m in rows if m.cost_of_transport == m.cost_of_transport]
    return Evaluation(
        speed_worst_mps=float(min(speeds)),
        lag_error_worst=float(max(lag_error(m) for _, m in rows)),
        roll_pitch_rms_worst_deg=float(max(math.degrees(max(m.roll_rms_rad, m.pitch_rms_rad)) for _, m in rows)),
        falls=sum(bool(m.fell) for _, m in rows),
        speed_drop_worst_mps=float(drop),
        cost_of_transport_mean=float(np.mean(cots)) if cots else float("nan"),
        heading_drift_worst_deg=float(max(abs(m.heading_drift_deg) for _, m in rows)),
        runs=[run_summary(c, m) for c, m in rows])
