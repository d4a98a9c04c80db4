"""One trial's evaluation: the candidate mapping run on every condition with the sans-ROS runner.

Objective and constraints (constrained single objective, documented in the README):
- value (maximised): the worst forward speed over the conditions, m/s;
- constraints (<= 0 is feasible, Optuna's constraints_func convention), each in units of its own tolerance so
  that their sum (what TPE ranks infeasible trials by) weighs them alike: falls (count), worst footfall-lag error
  minus ``max_lag_error_cycles`` (per ``max_lag_error_cycles``), worst roll/pitch RMS minus
  ``max_roll_pitch_rms_deg`` (per ``max_roll_pitch_rms_deg``), optionally the largest speed drop from one
  frequency to the next (per SPEED_SCALE_MPS), the smallest mean duty factor's shortfall below
  ``min_mean_duty_factor`` and the smallest foot's shortfall below ``min_foot_duty_factor`` (per DUTY_SCALE).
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
from ..runner import TargetTrace, controller_trace, physics_steps_per_tick, run_gait, runner_defaults
from .space import Condition, TuningSpec

NO_LAG_ERROR = 0.5   # a leg without measurable touchdowns counts as the worst possible lag error
SPEED_SCALE_MPS = 0.05   # a speed drop of this much between frequencies weighs one unit of violation
DUTY_SCALE = 0.05        # a mean duty factor this far below the floor weighs one unit of violation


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
    duty_mean_worst: float = float("nan")
    duty_foot_worst: float = float("nan")
    runs: list[dict[str, Any]] = field(default_factory=list)

    def constraints(self, spec: TuningSpec) -> list[float]:
        o = spec.objective
        c = [float(self.falls),
             (self.lag_error_worst - o.max_lag_error_cycles) / max(o.max_lag_error_cycles, 1e-3),
             (self.roll_pitch_rms_worst_deg - o.max_roll_pitch_rms_deg) / max(o.max_roll_pitch_rms_deg, 0.1)]
        if o.speed_rising_with_frequency:
            c.append(self.speed_drop_worst_mps / SPEED_SCALE_MPS)
        for floor, duty in ((o.min_mean_duty_factor, self.duty_mean_worst),
                            (o.min_foot_duty_factor, self.duty_foot_worst)):
            if floor is not None:
                c.append((floor - (duty if duty == duty else 0.0)) / DUTY_SCALE)
        return c

    def attrs(self) -> dict[str, Any]:
        return {"speed_worst_mps": self.speed_worst_mps, "lag_error_worst": self.lag_error_worst,
                "roll_pitch_rms_worst_deg": self.roll_pitch_rms_worst_deg, "falls": self.falls,
                "speed_drop_worst_mps": self.speed_drop_worst_mps,
                "cost_of_transport_mean": self.cost_of_transport_mean,
                "heading_drift_worst_deg": self.heading_drift_worst_deg, "duty_mean_worst": self.duty_mean_worst,
                "duty_foot_worst": self.duty_foot_worst, "runs": self.runs}


def constraint_names(spec: TuningSpec) -> list[str]:
    """What each entry of Evaluation.constraints measures (in units of its tolerance)."""
    names = ["falls", "(lag error - bound) / bound", "(roll/pitch RMS - bound) / bound"]
    if spec.objective.speed_rising_with_frequency:
        names.append(f"speed drop over f / {SPEED_SCALE_MPS:g} m/s")
    if spec.objective.min_mean_duty_factor is not None:
        names.append(f"(duty floor - worst mean duty) / {DUTY_SCALE:g}")
    if spec.objective.min_foot_duty_factor is not None:
        names.append(f"(foot duty floor - worst foot's duty) / {DUTY_SCALE:g}")
    return names


def lag_error(m: GaitMetrics) -> float:
    errs = [abs(v) for v in m.lag_error.values()]
    return NO_LAG_ERROR if not errs or any(e != e for e in errs) else max(errs)


def mean_duty(m: GaitMetrics) -> float:
    duties = [v for v in m.duty_factor.values() if v == v]
    return float(np.mean(duties)) if duties else float("nan")


def foot_duty(m: GaitMetrics) -> float:
    """The least-loaded foot's duty factor (a foot never down: 0)."""
    return float(min((v if v == v else 0.0 for v in m.duty_factor.values()), default=0.0))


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


class Traces:
    """The controller's targets of one candidate mapping per command (frequency, amplitude), computed once.

    The controller runs open loop, so the conditions that differ only in ground, mass or seed replay the same
    targets (sim_bridge.runner.TargetTrace) instead of integrating the CPG again.
    """

    def __init__(self, spec: TuningSpec, mapping: MappingProfile) -> None:
        self._spec, self._mapping = spec, mapping
        defaults = runner_defaults()
        self._rate = float(defaults["controller_rate_hz"])
        self._cache: dict[tuple[float, float], TargetTrace] = {}

    def get(self, c: Condition, physics_dt: float) -> TargetTrace:
        key = (c.frequency_hz, c.amplitude)
        if key not in self._cache:
            control_dt = physics_steps_per_tick(self._rate, physics_dt) * physics_dt
            ticks = int(round(self._spec.duration_s / control_dt))
            self._cache[key] = controller_trace(self._spec.gait, ticks, control_dt, self._mapping,
                                                self._spec.profile, frequency_hz=c.frequency_hz,
                                                amplitude=c.amplitude)
        return self._cache[key]


def run_condition(spec: TuningSpec, mapping: MappingProfile, c: Condition, pool: SimPool,
                  duration_s: float | None = None, record_series: bool = False,
                  traces: Traces | None = None) -> GaitMetrics:
    duration = duration_s or spec.duration_s
    sim = pool.get(c.friction, c.mass_scale)
    trace = None if traces is None else traces.get(c, sim.dt)
    return run_gait(spec.gait, duration, mapping=mapping, seed=c.seed, frequency_hz=c.frequency_hz,
                    amplitude=c.amplitude, warmup_s=min(spec.warmup_s, 0.5 * duration), sim=sim,
                    record_series=record_series, trace=trace)


def evaluate_mapping(spec: TuningSpec, mapping_data: dict[str, Any], pool: SimPool,
                     progress: Callable[[int, float], None] | None = None) -> Evaluation:
    """Run every condition; raises Hopeless as soon as the candidate cannot be feasible (see module docstring).

    ``progress(k, worst_speed_so_far)`` is called after each condition (for Optuna's intermediate values).
    """
    mapping = mapping_from_dict(mapping_data, spec.profile, source=spec.output_mapping)
    traces = Traces(spec, mapping)
    first = spec.conditions[0]
    if spec.prune.screen_s > 0:
        m = run_condition(spec, mapping, first, pool, duration_s=spec.prune.screen_s, traces=traces)
        if m.fell:
            raise Hopeless(f"fell at {m.fall_time_s:.1f} s in the {spec.prune.screen_s:g} s screening run "
                           f"({first.label()})")
        if lag_error(m) > spec.prune.max_lag_error_cycles:
            raise Hopeless(f"footfall lag error {lag_error(m):.2f} cycle > {spec.prune.max_lag_error_cycles:g} "
                           f"in the screening run ({first.label()})")
    rows: list[tuple[Condition, GaitMetrics]] = []
    for k, c in enumerate(spec.conditions):
        m = run_condition(spec, mapping, c, pool, traces=traces)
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
        duty_mean_worst=float(min((mean_duty(m) for _, m in rows), key=lambda d: d if d == d else -1.0)),
        duty_foot_worst=min(foot_duty(m) for _, m in rows),
        runs=[run_summary(c, m) for c, m in rows])
