"""Gait quality from recorded time series: footfall lags, duty factors, speed, drift, stability, cost of transport.

Pure numpy, no simulator: every function takes arrays (so it is tested on synthetic data) and the runner feeds it
what the simulation recorded. Legs are in the robot profile's order (the keys of `expected_lags`, which are also
the columns of `contacts`); lags are cycle fractions behind the first leg in [0, 1).
"""
from __future__ import annotations

import math
from dataclasses import asdict, dataclass, field
from typing import Any

import numpy as np

from cpg_core.network import TWO_PI

GRAVITY = 9.81


def debounce(contact: np.ndarray, min_samples: int) -> np.ndarray:
    """Remove contact and flight runs shorter than min_samples (contact chatter at touchdown), bool (T,)."""
    c = np.asarray(contact, dtype=bool).copy()
    if min_samples <= 1 or c.size == 0:
        return c
    for value in (False, True):  # first fill short gaps, then drop short blips
        edges = np.flatnonzero(np.diff(np.r_[~c[0], c, ~c[-1]].astype(np.int8)) != 0)
        for start, stop in zip(edges[:-1], edges[1:]):
            if c[start] == value and stop - start < min_samples and 0 < start and stop < c.size:
                c[start:stop] = not value
    return c


def touchdown_times(contact: np.ndarray, t: np.ndarray) -> np.ndarray:
    """Times at which a foot goes from flight to contact (rising edges), s."""
    c = np.asarray(contact, dtype=bool)
    rising = np.flatnonzero(~c[:-1] & c[1:]) + 1
    return np.asarray(t)[rising]


def duty_factor(contact: np.ndarray) -> float:
    """Fraction of the time a foot is on the ground."""
    c = np.asarray(contact, dtype=bool)
    return float(c.mean()) if c.size else float("nan")


def circular_mean_cycles(x: np.ndarray) -> tuple[float, float]:
    """Circular mean of cycle fractions in [0, 1), and the resultant length (1 = all equal, 0 = uniform)."""
    x = np.asarray(x, dtype=float)
    if x.size == 0:
        return float("nan"), 0.0
    z = np.exp(2j * np.pi * x).mean()
    return float(np.angle(z) / (TWO_PI) % 1.0), float(abs(z))


def wrap_cycles(x: float | np.ndarray) -> float | np.ndarray:
    """Wrap a cycle-fraction difference to [-0.5, 0.5)."""
    return (np.asarray(x) + 0.5) % 1.0 - 0.5


def footfall_lags(touchdowns: list[np.ndarray], frequency_hz: float,
                  reference: int = 0) -> tuple[np.ndarray, np.ndarray, int]:
    """Each leg's touchdown phase behind the reference leg's, in cycles of the gait clock.

    The CPG runs at a known frequency f, so a touchdown at time t has clock phase f t (mod 1); a leg's footfall
    phase is the circular mean over all its touchdowns (robust to a missed or an extra step), and its lag is its
    phase minus the reference's (later touchdown = larger lag). Returns (lags (n_legs,), resultant lengths (n_legs,) =
    how consistent each
    leg's touchdown phase is (1 = identical every stride), strides = reference touchdowns).
    """
    n = len(touchdowns)
    phases, coherence = np.full(n, np.nan), np.zeros(n)
    for leg, td in enumerate(touchdowns):
        phases[leg], coherence[leg] = circular_mean_cycles(frequency_hz * np.asarray(td, dtype=float) % 1.0)
    strides = len(touchdowns[reference])
    if strides == 0:
        return np.full(n, np.nan), coherence, 0
    return (phases - phases[reference]) % 1.0, coherence, strides


def tilt_from_quaternions(quat_xyzw: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Roll, pitch, yaw (rad, ZYX Euler as in PyBullet) of quaternions (T, 4) x y z w."""
    x, y, z, w = np.asarray(quat_xyzw, dtype=float).T
    roll = np.arctan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y))
    pitch = np.arcsin(np.clip(2 * (w * y - z * x), -1.0, 1.0))
    yaw = np.arctan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))
    return roll, pitch, yaw


def fall_index(roll: np.ndarray, pitch: np.ndarray, height: np.ndarray, nominal_height: float,
               max_tilt_rad: float = 0.5, min_height_fraction: float = 0.5) -> int | None:
    """Index of the first sample with |roll| or |pitch| > max_tilt_rad or height < fraction * nominal, or None."""
    bad = (np.abs(roll) > max_tilt_rad) | (np.abs(pitch) > max_tilt_rad) | \
        (np.asarray(height) < min_height_fraction * nominal_height)
    hits = np.flatnonzero(bad)
    return int(hits[0]) if hits.size else None


def planar_motion(xy: np.ndarray, yaw: np.ndarray, duration_s: float) -> tuple[float, float, float]:
    """Forward speed (m/s) along the start heading, lateral drift (m, left +) and heading change (rad)."""
    xy = np.asarray(xy, dtype=float)
    d = xy[-1] - xy[0]
    c, s = math.cos(yaw[0]), math.sin(yaw[0])
    forward, lateral = c * d[0] + s * d[1], -s * d[0] + c * d[1]
    heading = float(np.unwrap(np.asarray(yaw, dtype=float))[-1] - yaw[0])
    return forward / duration_s, lateral, heading


def cost_of_transport(power_w: np.ndarray, dt: float, mass_kg: float, distance_m: float) -> float:
    """Mechanical cost of transport: integral of sum|tau*qdot| over the distance travelled, / (m g d).

    NaN when the robot did not move forward (the ratio has no meaning).
    """
    energy = float(np.sum(power_w) * dt)
    return energy / (mass_kg * GRAVITY * distance_m) if distance_m > 0 else float("nan")


@dataclass
class GaitMetrics:
    """What one gait run measured (SI units; lags and duty factors in cycle fractions, legs LF, RF, RH, LH)."""
    gait: str
    mapping: str
    frequency_hz: float
    duration_s: float              # simulated time, including the warm-up
    window_s: float                # time the metrics are computed over (after the warm-up)
    friction: float
    forward_speed_mps: float
    lateral_drift_m: float
    heading_drift_deg: float
    roll_rms_rad: float
    pitch_rms_rad: float
    fell: bool
    fall_time_s: float | None
    duty_factor: dict[str, float]
    footfall_lag: dict[str, float]        # measured, behind LF
    expected_lag: dict[str, float]        # from the gait table
    lag_error: dict[str, float]           # measured - expected, wrapped to [-0.5, 0.5)
    lag_coherence: dict[str, float]       # 1 = every stride the same lag
    strides: int                          # LF touchdowns in the window
    cost_of_transport: float
    froude: float
    clamped_targets: int
    wall_time_s: float = 0.0             # wall time of the simulation loop (runner)
    series: dict[str, Any] = field(default_factory=dict, repr=False)

    @property
    def max_lag_error(self) -> float:
        errs = [abs(v) for v in self.lag_error.values() if v == v]
        return max(errs) if len(errs) == len(self.lag_error) else float("nan")

    def to_dict(self, with_series: bool = False) -> dict[str, Any]:
        d = asdict(self)
        if not with_series:
            d.pop("series")
        d["max_lag_error"] = self.max_lag_error
        return _json_safe(d)


def _json_safe(x: Any) -> Any:
    if isinstance(x, dict):
        return {k: _json_safe(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [_json_safe(v) for v in x]
    if isinstance(x, np.ndarray):
        return _json_safe(x.tolist())
    if isinstance(x, (float, np.floating)):
        return float(x) if math.isfinite(x) else None
    if isinstance(x, np.integer):
        return int(x)
    return x


def compute_metrics(*, gait: str, mapping: str, frequency_hz: float, expected_lags: dict[str, float],
                    t: np.ndarray, xyz: np.ndarray, quat: np.ndarray, power_w: np.ndarray,
                    contact_t: np.ndarray, contacts: np.ndarray, nominal_height: float, mass_kg: float,
                    warmup_s: float, friction: float, clamped_targets: int = 0, debounce_cycles: float = 0.1,
                    max_tilt_rad: float = 0.5, min_height_fraction: float = 0.5,
                    keep_series: bool = False, leg_length_m: float | None = None) -> GaitMetrics:
    """All gait metrics from a run's recording.

    t, xyz (T, 3), quat (T, 4) xyzw, power_w (T,) = sum|tau*qdot| sampled at t (uniform spacing);
    contact_t (C,), contacts (C, 4) bool sampled at contact_t (uniform). Samples before warmup_s are ignored
    except for fall detection. Contact and flight runs shorter than debounce_cycles of the gait cycle are chatter
    (a bouncing foot), not steps.
    """
    t, xyz, quat = np.asarray(t, float), np.asarray(xyz, float), np.asarray(quat, float)
    roll, pitch, yaw = tilt_from_quaternions(quat)
    fall = fall_index(roll, pitch, xyz[:, 2], nominal_height, max_tilt_rad, min_height_fraction)
    end_t = t[fall] if fall is not None else t[-1]
    w = (t >= warmup_s) & (t <= end_t)
    if np.count_nonzero(w) < 2:  # fell during the warm-up: measure what there is
        w = t <= end_t
    window = float(t[w][-1] - t[w][0]) if np.count_nonzero(w) >= 2 else 0.0
    if window > 0:
        speed, lateral, heading = planar_motion(xyz[w, :2], yaw[w], window)
    else:
        speed, lateral, heading = float("nan"), float("nan"), float("nan")
    dt = float(np.median(np.diff(t))) if t.size > 1 else 0.0
    cot = cost_of_transport(np.asarray(power_w)[w], dt, mass_kg, speed * window) if window > 0 else float("nan")

    contact_t = np.asarray(contact_t, float)
    cw = (contact_t >= (warmup_s if np.count_nonzero(t >= warmup_s) else 0.0)) & (contact_t <= end_t)
    cdt = float(np.median(np.diff(contact_t))) if contact_t.size > 1 else 1.0
    min_run = max(1, int(round(debounce_cycles / (frequency_hz * cdt))))
    legs = tuple(expected_lags)          # the profile's leg order, the columns of contacts
    clean = [debounce(np.asarray(contacts)[cw, k], min_run) for k in range(len(legs))]
    tds = [touchdown_times(c, contact_t[cw]) for c in clean]
    lags, coherence, strides = footfall_lags(tds, frequency_hz, reference=0)
    expected = np.array([float(expected_lags[leg]) for leg in legs])
    err = wrap_cycles(lags - expected)
    series = {}
    if keep_series:
        series = {"t": t, "xyz": xyz, "roll": roll, "pitch": pitch, "yaw": yaw, "power_w": np.asarray(power_w),
                  "contact_t": contact_t, "contacts": np.asarray(contacts)}
    return GaitMetrics(
        gait=gait, mapping=mapping, frequency_hz=float(frequency_hz), duration_s=float(t[-1]), window_s=window,
        friction=float(friction), forward_speed_mps=speed, lateral_drift_m=lateral,
        heading_drift_deg=math.degrees(heading) if heading == heading else float("nan"),
        roll_rms_rad=float(np.sqrt(np.mean(roll[w] ** 2))), pitch_rms_rad=float(np.sqrt(np.mean(pitch[w] ** 2))),
        fell=fall is not None, fall_time_s=float(t[fall]) if fall is not None else None,
        duty_factor={leg: duty_factor(c) for leg, c in zip(legs, clean)},
        footfall_lag=dict(zip(legs, lags.tolist())), expected_lag=dict(zip(legs, expected.tolist())),
        lag_error=dict(zip(legs, np.asarray(err).tolist())), lag_coherence=dict(zip(legs, coherence.tolist())),
        strides=strides, cost_of_transport=cot,
        # Froude number v^2 / (g l) with the leg length from the profile, else the trunk's standing height
        froude=speed**2 / (GRAVITY * (leg_length_m or nominal_height)) if speed == speed else float("nan"),
        clamped_targets=int(clamped_targets), series=series)
