"""Steering without ROS: a velocity command (forward speed, yaw rate) -> gait frequency + stride modulation.

Three pieces, configured in config/steering.yaml (gains, limits, which joints carry stride and turn):

- `GaitSpeedMap` (config/speed_map_<mapping>.yaml, written by ``sim_speed_map``, never by hand): the measured
  forward speed and yaw rate per unit of turn differential of one gait at the points of its speed path, a
  polyline in the (frequency, stride) plane given in config/steering.yaml (slow: low frequency at a medium stride;
  then the stride grows at the base frequency; fast: frequency at full stride). Its inverse `GaitSpeedMap.plan`
  interpolates along the path, monotone in speed; beyond either end it saturates and says so.
- `swing_coefficients`: the per-joint coefficients of LocomotionController.set_swing_modulation. Stride scales
  the swing of the joints that carry it (walk: J1); the turn differential lengthens the right legs' strides and
  shortens the left legs' (positive = turn left, REP 103). The oscillators are untouched, so the footfall pattern
  stays the gait's.
- `HeadingController`: heading hold / yaw-rate tracking. The heading reference starts at the robot's heading when
  a drive starts (the first non-zero command after a stop or a timeout) and from then on integrates the commanded
  yaw rate across every command of the drive (zero: it holds the integrated heading); a PI on the heading error
  plus damping on the yaw-rate error is added to the feed-forward yaw rate, and the sum is turned into a
  differential with the speed map's yaw gain. Anti-windup: the reference is dragged along when the error exceeds
  its limit, and the integral stops growing while the output is saturated in the error's direction.

`Steering` combines them; cpg_ros.cpg_node and sim_bridge.runner both drive it.
"""
from __future__ import annotations

import math
import os
from collections import deque
from dataclasses import dataclass, field, replace
from typing import Any, Mapping, Sequence

import numpy as np

from .auto_gait import AUTO, AutoGait, AutoGaitConfig, auto_gait_config
from .config import load_yaml
from .errors import CpgConfigError, finite
from .mapping import Schedule, _knots
from .profile import ROLES, RobotProfile


def wrap_angle(a: float) -> float:
    """An angle in (-pi, pi]."""
    return math.atan2(math.sin(a), math.cos(a))


def _num(where: str, value: Any, lo: float = -math.inf, hi: float = math.inf) -> float:
    return finite(where, value, lo, hi, f"a finite number in [{lo:g}, {hi:g}]")


def _pair(where: str, value: Any) -> tuple[float, float]:
    try:
        lo, hi = (_num(where, v) for v in value)
    except TypeError:
        raise CpgConfigError(where, value, "[min, max], two numbers") from None
    if not lo <= hi:
        raise CpgConfigError(where, value, "[min, max] with min <= max")
    return lo, hi


def _path_points(where: str, spec: Any) -> tuple[tuple[float, float], ...]:
    if not isinstance(spec, Sequence) or not spec or not all(isinstance(p, Sequence) and len(p) == 2 for p in spec):
        raise CpgConfigError(where, spec, "a list of [frequency Hz, stride] points, slow to fast")
    return tuple((_num(where, p[0], 0.0), _num(where, p[1], -3.0, 3.0)) for p in spec)


def _weights(where: str, spec: Any) -> dict[str, float]:
    if not isinstance(spec, Mapping) or set(spec) - set(ROLES):
        raise CpgConfigError(where, spec, f"a mapping of joint roles {list(ROLES)} -> weight")
    return {r: _num(f"{where}.{r}", spec.get(r, 0.0), -2.0, 2.0) for r in ROLES}


def _turn_weights(where: str, spec: Any) -> tuple[dict[str, float], dict[str, Schedule]]:
    """Turn weights: a number per role, or a schedule {frequency_hz: [knots], values: [weights]} over the gait
    frequency, as the mapping's (cpg_core.mapping.Schedule; the speed path moves the frequency, so a gait can
    turn with other joints when it runs faster)."""
    if not isinstance(spec, Mapping) or set(spec) - set(ROLES):
        raise CpgConfigError(where, spec, f"a mapping of joint roles {list(ROLES)} -> weight or schedule")
    schedules: dict[str, Schedule] = {}
    plain = {}
    for role, value in spec.items():
        if isinstance(value, Mapping):
            values = value.get("values")
            knots = _knots(f"{where}.{role}.frequency_hz", value.get("frequency_hz"))
            if set(value) != {"frequency_hz", "values"} or not isinstance(values, (list, tuple)) \
                    or len(values) != len(knots):
                raise CpgConfigError(f"{where}.{role}", dict(value), "a schedule {frequency_hz: [knots], values: "
                                                                     "[one weight in [-2, 2] per knot]}")
            weights = tuple(_num(f"{where}.{role}.values", x, -2.0, 2.0) for x in values)
            schedules[str(role)] = Schedule(knots, None, weights)
            plain[role] = weights[0]
        else:
            plain[role] = value
    return _weights(where, plain), schedules


# ------------------------------------------------------------------------------------------- configuration
@dataclass(frozen=True)
class GaitSteering:
    """Which joint roles carry the stride and the turn differential in one gait, and its speed path."""
    stride_weights: Mapping[str, float]
    turn_weights: Mapping[str, float]
    path: tuple[tuple[float, float], ...]    # (frequency Hz, stride) points, slow to fast
    max_differential: float                  # |turn differential| at most this (the gait's peak turn, measured)
    coefficient_range: tuple[float, float]   # the gait's swing coefficient range (shorter side raised to its min)
    heading: HeadingGains | None = None      # the heading loop's gains in this gait (None: the global ones)
    # roles whose turn weight is a schedule over the gait frequency (linear between knots, clamped beyond; their
    # entry in turn_weights is the weight at the first knot)
    turn_weight_schedules: Mapping[str, Schedule] = field(default_factory=dict)

    def turn_weights_at(self, frequency_hz: float | None) -> Mapping[str, float]:
        """The turn weights where the gait runs at frequency_hz (None: the constant ones)."""
        if frequency_hz is None or not self.turn_weight_schedules:
            return self.turn_weights
        out = dict(self.turn_weights)
        for role, schedule in self.turn_weight_schedules.items():
            out[role] = schedule.evaluate(frequency_hz, 1.0)[0]
        return out


@dataclass(frozen=True)
class HeadingGains:
    kp_per_s: float              # heading error (rad) -> yaw rate (rad/s)
    ki_per_s2: float             # integral of the heading error (rad s) -> yaw rate
    kd: float                    # yaw-rate error (rad/s) -> yaw rate (damping)
    max_heading_error_rad: float   # the error the PI acts on is clipped to this; beyond it an infeasible turn
                                   # command drags the reference along (anti-windup)
    max_reference_lead_rad: float  # a feasible turn the robot lags behind is carried up to this (then dragged):
                                   # the next command of the drive finishes the corner
    max_integral_rad_s: float    # |ki * integral| at most this yaw rate
    filter_s: float              # window of the mean of the heading error and yaw rate (the trunk yaws
                                 # back and forth within every stride; the loop must not chase that)


@dataclass(frozen=True)
class SteeringConfig:
    linear_x_mps: tuple[float, float]        # accepted cmd_vel.linear.x
    angular_z_rad_s: tuple[float, float]     # accepted cmd_vel.angular.z
    max_differential: float                  # |turn differential| at most this (a gait may ask for less)
    coefficient_range: tuple[float, float]   # swing coefficients clipped to this (x the mapping's gain): a
                                             # negative J1 coefficient reverses the stroke, which does not turn
    coefficient_rate_per_s: float            # swing coefficients slew at this rate
    heading: HeadingGains
    gaits: Mapping[str, GaitSteering]
    speed_map: str                           # file name pattern, {mapping} replaced
    backward_reason: str                     # why negative linear.x is rejected (measured, see the yaml)
    auto_gait: AutoGaitConfig | None = None  # `gait: auto` (cpg_core.auto_gait); None: not offered

    def for_gait(self, gait: str) -> GaitSteering:
        if gait not in self.gaits:
            raise CpgConfigError("gait for cmd_vel", gait, f"one of the steerable gaits {sorted(self.gaits)}")
        return self.gaits[gait]


GAIT_HEADING_KEYS = ("kp_per_s", "ki_per_s2", "kd", "max_integral_rad_s")   # a gait may set these of the loop


def _gait_heading(where: str, spec: Any, base: HeadingGains) -> HeadingGains | None:
    """A gait's heading gains: the global ones with the gait's loop gains (the filter window stays global)."""
    if spec is None:
        return None
    if not isinstance(spec, Mapping) or not spec or set(spec) - set(GAIT_HEADING_KEYS):
        raise CpgConfigError(where, spec, f"a mapping with keys among {list(GAIT_HEADING_KEYS)}")
    return replace(base, **{k: _num(f"{where}.{k}", v, 0.0) for k, v in spec.items()})


# a gait may set these per mapping profile (its heading gains: the loop gains, the filter window stays global)
MAPPING_OVERRIDE_KEYS = ("path", "max_differential", "coefficient_range", "heading")


def _for_mapping(where: str, gait: Mapping[str, Any], mapping: str | None) -> dict[str, Any]:
    """A gait's steering section with its ``mappings.<mapping>`` overrides applied (every entry validated)."""
    overrides = gait.get("mappings", {}) or {}
    if not isinstance(overrides, Mapping):
        raise CpgConfigError(where, overrides, "a mapping of mapping profile names -> steering keys")
    for name, keys in overrides.items():
        if not isinstance(keys, Mapping) or not keys or set(keys) - set(MAPPING_OVERRIDE_KEYS):
            raise CpgConfigError(f"{where}.{name}", keys, f"a mapping with keys among {list(MAPPING_OVERRIDE_KEYS)}")
    out = {k: v for k, v in gait.items() if k != "mappings"}
    chosen = dict(overrides.get(mapping, {}))
    if isinstance(out.get("heading"), Mapping) and isinstance(chosen.get("heading"), Mapping):
        chosen["heading"] = {**out["heading"], **chosen["heading"]}   # gains layer: global < gait < mapping
    out.update(chosen)
    return out


def load_steering_config(name: str | os.PathLike = "steering.yaml", mapping: str | None = None) -> SteeringConfig:
    """config/steering.yaml; ``mapping``: with each gait's overrides for that mapping profile (``mappings``)."""
    data = load_yaml(name)
    lim, stride, hd = data["limits"], data["stride"], data["heading"]
    max_differential = _num("stride.max_differential", stride["max_differential"], 0.0, 2.0)
    coefficient_range = _pair("stride.coefficient_range", stride["coefficient_range"])
    heading = HeadingGains(_num("heading.kp_per_s", hd["kp_per_s"], 0.0),
                           _num("heading.ki_per_s2", hd["ki_per_s2"], 0.0),
                           _num("heading.kd", hd["kd"], 0.0),
                           _num("heading.max_heading_error_rad", hd["max_heading_error_rad"], 0.0, math.pi),
                           _num("heading.max_reference_lead_rad",
                                hd.get("max_reference_lead_rad", hd["max_heading_error_rad"]), 0.0, math.pi),
                           _num("heading.max_integral_rad_s", hd["max_integral_rad_s"], 0.0),
                           _num("heading.filter_s", hd["filter_s"], 0.0))
    gaits = {}
    for g, section in data["gaits"].items():
        s = _for_mapping(f"gaits.{g}.mappings", section, mapping)
        turn, turn_schedules = _turn_weights(f"gaits.{g}.turn_weights", s["turn_weights"])
        gaits[str(g)] = GaitSteering(
            _weights(f"gaits.{g}.stride_weights", s["stride_weights"]), turn,
            _path_points(f"gaits.{g}.path", s["path"]),
            _num(f"gaits.{g}.max_differential", s.get("max_differential", max_differential), 0.0, 2.0),
            _pair(f"gaits.{g}.coefficient_range", s.get("coefficient_range", coefficient_range)),
            _gait_heading(f"gaits.{g}.heading", s.get("heading"), heading), turn_schedules)
    return SteeringConfig(
        linear_x_mps=_pair("limits.linear_x_mps", lim["linear_x_mps"]),
        angular_z_rad_s=_pair("limits.angular_z_rad_s", lim["angular_z_rad_s"]),
        max_differential=max_differential,
        coefficient_range=coefficient_range,
        coefficient_rate_per_s=_num("stride.coefficient_rate_per_s", stride["coefficient_rate_per_s"], 1e-3),
        heading=heading,
        gaits=gaits, speed_map=str(data["speed_map"]), backward_reason=str(lim.get("backward_reason", "")),
        auto_gait=auto_gait_config("auto_gait", data.get("auto_gait"), list(gaits)))


# --------------------------------------------------------------------------------------------- speed map
@dataclass(frozen=True)
class SpeedPlan:
    frequency_hz: float
    stride: float
    saturation: str          # "" when the command is inside what the gait can do, else what limited it


@dataclass(frozen=True)
class GaitSpeedMap:
    """Measured points of one gait on its speed path: (frequency, stride) -> forward speed and yaw gain.

    The path (config/steering.yaml ``path``) is the order in which a rising speed command moves frequency and
    stride; ``sim_speed_map`` measures each point. Points not faster than every earlier one are dropped, so the
    inverse is monotone.
    """
    gait: str
    frequency_hz: np.ndarray       # (P,) along the path
    stride: np.ndarray             # (P,)
    speed_mps: np.ndarray          # (P,) measured with the heading held
    yaw_gain_rad_s: np.ndarray     # (P,) yaw rate per unit differential (> 0)
    _path: tuple[np.ndarray, ...] = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        arrays = (self.frequency_hz, self.stride, self.speed_mps, self.yaw_gain_rad_s)
        if len({a.shape for a in arrays}) != 1 or self.speed_mps.ndim != 1 or self.speed_mps.size == 0:
            raise CpgConfigError(f"speed map {self.gait}", [a.shape for a in arrays], "four arrays of one length")
        if not all(np.all(np.isfinite(a)) for a in arrays):
            raise CpgConfigError(f"speed map {self.gait}", "path", "finite numbers")
        if np.any(self.yaw_gain_rad_s <= 0):
            raise CpgConfigError(f"speed map {self.gait} yaw_gain_rad_s", self.yaw_gain_rad_s.tolist(),
                                 "positive yaw rates per unit differential (the turn sign is wrong otherwise)")
        keep = [0]
        for k in range(1, self.speed_mps.size):   # monotone: a point must be faster than every earlier one
            if self.speed_mps[k] > self.speed_mps[keep[-1]]:
                keep.append(k)
        object.__setattr__(self, "_path", tuple(a[keep] for a in arrays))

    @property
    def speed_range_mps(self) -> tuple[float, float]:
        v = self._path[2]
        return float(v[0]), float(v[-1])

    def plan(self, speed_mps: float) -> SpeedPlan:
        """Frequency and stride for a forward speed; saturates at the ends of the measured path."""
        pf, ps, pv, _ = self._path
        lo, hi = float(pv[0]), float(pv[-1])
        if speed_mps > hi:
            return SpeedPlan(float(pf[-1]), float(ps[-1]), f"speed {speed_mps:.3g} m/s above the {self.gait} "
                                                             f"maximum {hi:.3g} m/s")
        if speed_mps < lo:
            why = "" if speed_mps == 0.0 else f"speed {speed_mps:.3g} m/s below the {self.gait} minimum {lo:.3g} m/s"
            return SpeedPlan(float(pf[0]), float(ps[0]), why)
        return SpeedPlan(float(np.interp(speed_mps, pv, pf)), float(np.interp(speed_mps, pv, ps)), "")

    def yaw_gain(self, speed_mps: float) -> float:
        """Yaw rate per unit differential where the plan for this speed runs."""
        _, _, pv, pg = self._path
        return float(np.interp(speed_mps, pv, pg))


def speed_map_from_dict(data: Mapping[str, Any], source: str = "speed map") -> dict[str, GaitSpeedMap]:
    maps = {}
    for gait, g in data["gaits"].items():
        points = g["path"]
        col = {key: np.array([_num(f"{source}.{gait}.path.{key}", p[key]) for p in points], dtype=float)
               for key in ("frequency_hz", "stride", "speed_mps", "yaw_gain_rad_s")}
        maps[str(gait)] = GaitSpeedMap(str(gait), col["frequency_hz"], col["stride"], col["speed_mps"],
                                       col["yaw_gain_rad_s"])
    return maps


def load_speed_map(mapping: str, config: SteeringConfig) -> dict[str, GaitSpeedMap]:
    """The speed maps of a mapping profile's gaits (config/speed_map_<mapping>.yaml)."""
    name = config.speed_map.format(mapping=mapping)
    return speed_map_from_dict(load_yaml(name), source=name)



# ------------------------------------------------------------------------------------- stride modulation
def swing_coefficients(profile: RobotProfile, gait: GaitSteering, stride: float, differential: float,
                       coefficient_range: tuple[float, float],
                       frequency_hz: float | None = None) -> tuple[np.ndarray, np.ndarray]:
    """In-phase and quadrature coefficients (profile order) for LocomotionController.set_swing_modulation.

    Side strides: right = stride + differential, left = stride - differential; if the shorter one is below
    coefficient_range's low end, both are raised by the shortfall (the difference, which turns the robot, is kept:
    a stride cut to almost nothing does not turn the walk, measured). Per joint:
    coefficient = 1 + w_stride (stride - 1) + w_turn (side stride - stride), clipped to coefficient_range.
    stride 1 and differential 0 give the plain mapping (ones, zeros). ``frequency_hz``: where the gait runs, for
    turn weights scheduled over frequency.
    """
    lo, hi = coefficient_range
    turn_weights = gait.turn_weights_at(frequency_hz)
    right, left = stride + differential, stride - differential
    shortfall = max(0.0, lo - min(right, left))
    side_stride = {"right": right + shortfall, "left": left + shortfall}
    n = len(profile.joints)
    a = np.empty(n)
    for k, j in enumerate(profile.joints):
        # REP 103: y is left; a positive differential shortens the left strides (turns left)
        side = side_stride["left" if profile.is_left(j.leg) else "right"]
        a[k] = 1.0 + gait.stride_weights[j.role] * (stride - 1.0) + turn_weights[j.role] * (side - stride)
    return np.clip(a, lo, hi), np.zeros(n)


# ------------------------------------------------------------------------------------------ heading loop
@dataclass(frozen=True)
class YawFeedback:
    yaw_rad: float                   # heading (world z), from orientation
    yaw_rate_rad_s: float | None     # body z rate; None if the source has none


class WindowMean:
    """Mean of a signal over the last ``window_s`` seconds (time-weighted). Over one gait cycle it removes the
    stride's own yaw swing completely at half the cycle's delay (a first-order low-pass of the same time constant
    delays by the whole constant and still passes a sixth of the swing at 2 Hz)."""

    def __init__(self, window_s: float) -> None:
        self.window_s = window_s
        self._samples: deque[tuple[float, float]] = deque()   # (dt, value)
        self._time = self._sum = 0.0

    def __call__(self, dt: float, value: float) -> float:
        if self.window_s <= 0 or dt <= 0:
            return value if self.window_s <= 0 or not self._samples else self._sum / self._time
        self._samples.append((dt, value))
        self._time += dt
        self._sum += dt * value
        while self._time - self._samples[0][0] >= self.window_s:
            old_dt, old = self._samples.popleft()
            self._time -= old_dt
            self._sum -= old_dt * old
        return self._sum / self._time


class HeadingController:
    """PI heading hold with yaw-rate damping; output = a yaw-rate demand, turned into a differential by the caller."""

    def __init__(self, gains: HeadingGains) -> None:
        self.gains = gains
        self.reference: float | None = None
        self.integral = 0.0          # rad s
        self._error_f = WindowMean(gains.filter_s)   # heading error over the last filter_s, rad
        self._rate_f = WindowMean(gains.filter_s)    # measured yaw rate over the last filter_s, rad/s

    def reset(self) -> None:
        self.reference, self.integral = None, 0.0
        self._error_f, self._rate_f = WindowMean(self.gains.filter_s), WindowMean(self.gains.filter_s)

    def error(self, yaw: float) -> float:
        """Heading reference - yaw (unfiltered), rad."""
        return 0.0 if self.reference is None else wrap_angle(self.reference - yaw)

    def yaw_rate_demand(self, dt: float, yaw_rate_command: float, fb: YawFeedback,
                        saturated_sign: float = 0.0, feasible: bool = True) -> float:
        """Yaw rate (rad/s) to ask of the gait; ``saturated_sign`` = sign of the last saturation (anti-windup);
        ``feasible`` = the gait can turn at the commanded rate (then a lag is carried up to max_reference_lead_rad,
        else the reference is dragged along at max_heading_error_rad, so releasing a turn the robot could never
        follow does not leave a long turn to catch up)."""
        g = self.gains
        if self.reference is None:
            self.reference = fb.yaw_rad       # a new drive starts from the heading the robot has now
        # Within a drive the reference carries over from command to command: it integrates every commanded yaw
        # rate, so "90 deg left, then straight" holds the heading 90 deg from where the turn began, not wherever
        # the robot got to (turn errors do not add up along a path).
        self.reference = wrap_angle(self.reference + yaw_rate_command * dt)
        e = self.error(fb.yaw_rad)
        lead = max(g.max_reference_lead_rad, g.max_heading_error_rad) if feasible else g.max_heading_error_rad
        if abs(e) > lead:   # the robot cannot keep up: drag the reference along
            self.reference = wrap_angle(fb.yaw_rad + math.copysign(lead, e))
        e = min(max(e, -g.max_heading_error_rad), g.max_heading_error_rad)
        e = self._error_f(dt, e)
        rate = fb.yaw_rate_rad_s
        if rate is not None:
            rate = self._rate_f(dt, rate)
        if saturated_sign == 0.0 or math.copysign(1.0, e) != saturated_sign:
            self.integral += e * dt
        if g.ki_per_s2 > 0:
            bound = g.max_integral_rad_s / g.ki_per_s2
            self.integral = min(max(self.integral, -bound), bound)
        demand = yaw_rate_command + g.kp_per_s * e + g.ki_per_s2 * self.integral
        if rate is not None:
            demand += g.kd * (yaw_rate_command - rate)
        return demand


# ------------------------------------------------------------------------------------------- all together
@dataclass(frozen=True)
class SteeringOutput:
    frequency_hz: float
    in_phase: np.ndarray
    quadrature: np.ndarray
    stride: float
    differential: float
    speed_saturation: str      # "" or why the speed command was limited
    turn_saturated: bool       # the differential hit max_differential
    closed_loop: bool          # heading feedback was used


class Steering:
    """cmd_vel -> frequency and swing coefficients for the current gait; one instance per controller."""

    def __init__(self, config: SteeringConfig, speed_maps: Mapping[str, GaitSpeedMap], profile: RobotProfile,
                 missing_reason: str = "") -> None:
        self.missing_reason = missing_reason   # why there are no speed maps (reported on every cmd_vel)
        self.config = config
        self.speed_maps = dict(speed_maps)
        self.profile = profile
        self.heading = HeadingController(config.heading)
        self._saturated_sign = 0.0
        self.auto: AutoGait | None = None
        self.auto_reason = "an auto_gait section in the steering file"   # why `gait: auto` is refused
        if config.auto_gait is not None:
            try:
                self.auto = AutoGait(config.auto_gait, {g: m.speed_range_mps for g, m in self.speed_maps.items()})
            except CpgConfigError as exc:
                self.auto_reason = missing_reason or str(exc)

    def steerable(self, gait: str) -> bool:
        return gait in self.speed_maps and gait in self.config.gaits

    def check_command(self, linear: Sequence[float], angular: Sequence[float]) -> tuple[float, float]:
        """(forward speed, yaw rate) of a Twist given as (x, y, z) tuples; raises CpgConfigError naming the part."""
        names = ("linear.x", "linear.y", "linear.z", "angular.x", "angular.y", "angular.z")
        values = tuple(linear) + tuple(angular)
        for name, v in zip(names, values):
            if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
                raise CpgConfigError(f"cmd_vel {name}", v, "a finite number")
        for name, v in zip(names[1:5], values[1:5]):
            if v != 0.0:
                raise CpgConfigError(f"cmd_vel {name}", v, "0 (a walking robot drives with linear.x and angular.z "
                                                           "only; side-stepping is not implemented)")
        (vlo, vhi), (wlo, whi) = self.config.linear_x_mps, self.config.angular_z_rad_s
        vx, wz = float(values[0]), float(values[5])
        if vx < 0.0 and vlo >= 0.0 and self.config.backward_reason:
            raise CpgConfigError("cmd_vel linear.x", vx, f"a speed in [{vlo:g}, {vhi:g}] m/s "
                                                         f"({self.config.backward_reason})")
        if not vlo <= vx <= vhi:
            raise CpgConfigError("cmd_vel linear.x", vx, f"a speed in [{vlo:g}, {vhi:g}] m/s")
        if not wlo <= wz <= whi:
            raise CpgConfigError("cmd_vel angular.z", wz, f"a yaw rate in [{wlo:g}, {whi:g}] rad/s")
        return vx, wz

    def reset(self) -> None:
        """Forget the heading reference (a new drive starts from the heading the robot has then)."""
        self.heading.reset()
        self._saturated_sign = 0.0
        if self.auto is not None:
            self.auto.reset()

    def update(self, dt: float, gait: str, speed_mps: float, yaw_rate_rad_s: float,
               feedback: YawFeedback | None) -> SteeringOutput:
        smap, gs = self.speed_maps[gait], self.config.for_gait(gait)
        plan = smap.plan(speed_mps)
        gain = smap.yaw_gain(speed_mps)
        limit = gs.max_differential
        if feedback is None:
            demand = yaw_rate_rad_s
        else:
            self.heading.gains = gs.heading or self.config.heading   # the gait in force (a switch changes them)
            demand = self.heading.yaw_rate_demand(dt, yaw_rate_rad_s, feedback, self._saturated_sign,
                                                  feasible=abs(yaw_rate_rad_s) < limit * gain)
        raw = demand / gain
        differential = min(max(raw, -limit), limit)
        saturated = differential != raw
        self._saturated_sign = math.copysign(1.0, raw) if saturated else 0.0
        a, b = swing_coefficients(self.profile, gs, plan.stride, differential, gs.coefficient_range,
                                  plan.frequency_hz)
        return SteeringOutput(plan.frequency_hz, a, b, plan.stride, differential, plan.saturation, saturated,
                              feedback is not None)


class SteeredController:
    """Drives a LocomotionController from velocity commands: the part cpg_node and the runner share.

    A non-zero command takes the controller over (frequency and swing coefficients each tick, starting it if it
    was stopped; the amplitude is 1, as in the speed map); an all-zero command stops it (even a gait that was not
    started by a drive); `halt` ramps it to the stance pose (LocomotionController.stop), puts the swing
    coefficients back to the plain mapping and restores the frequency and amplitude in force before the drive.
    """

    def __init__(self, ctrl: Any, steering: Steering) -> None:
        self.ctrl = ctrl
        self.steering = steering
        self.active = False
        self._auto: AutoGait | None = None   # `gait: auto`: each tick of a drive picks the gait (set_auto_gait)
        self._frequency_before: float | None = None
        self._amplitude_before: float | None = None
        self.last: SteeringOutput | None = None

    def set_auto_gait(self, enabled: bool) -> None:
        """`gait: auto` on or off; on, the gait in force stays until a drive's speed asks for another."""
        auto = self.steering.auto if enabled else None
        if enabled and auto is None:
            raise CpgConfigError("gait", AUTO, self.steering.auto_reason)
        if auto is not None and self._auto is None:
            auto.reset()
        self._auto = auto

    @property
    def auto_gait(self) -> bool:
        return self._auto is not None

    def check(self, linear: Sequence[float], angular: Sequence[float]) -> tuple[float, float]:
        """Validate a command for the current gait (raises CpgConfigError with the reason)."""
        gait = self.ctrl.gait
        if not self.steering.steerable(gait) and not self.auto_gait:
            steerable = sorted(g for g in self.steering.speed_maps if self.steering.steerable(g))
            if not steerable:
                raise CpgConfigError("cmd_vel", "no speed map", self.steering.missing_reason or "a speed map")
            raise CpgConfigError("cmd_vel with gait", gait, f"a steerable gait {steerable} (speed map and "
                                                             "steering weights exist for those)")
        return self.steering.check_command(linear, angular)

    def drive(self, dt: float, speed_mps: float, yaw_rate_rad_s: float,
              feedback: YawFeedback | None) -> SteeringOutput | None:
        """One control tick of a validated command; returns what was applied (None: all-zero = halt)."""
        if speed_mps == 0.0 and yaw_rate_rad_s == 0.0:   # "stop": also an open-loop gait that was running
            self.halt()
            self.ctrl.stop()
            return None
        ctrl = self.ctrl
        if not self.active:
            self.steering.reset()
            self.active = True
            self._frequency_before = ctrl.frequency_hz
            self._amplitude_before = ctrl.amplitude
            ctrl.set_amplitude(1.0)   # the speed map was measured at the nominal swing
        if not ctrl.running:
            ctrl.start()
        if self._auto is not None:
            gait = self._auto.choose(dt, speed_mps, ctrl.gait)
            if gait != ctrl.gait:
                ctrl.set_gait(gait)   # the CPG's smooth transition; the plan below is already the new gait's
        out = self.steering.update(dt, ctrl.gait, speed_mps, yaw_rate_rad_s, feedback)
        lo, hi = ctrl.frequency_range_hz
        ctrl.set_frequency(min(max(out.frequency_hz, lo), hi))
        ctrl.set_swing_modulation(out.in_phase, out.quadrature, self.steering.config.coefficient_rate_per_s)
        self.last = out
        return out

    def halt(self) -> None:
        """Ramp to the stance pose and give the controller back (no-op if not driving)."""
        if not self.active:
            return
        self.active = False
        ctrl = self.ctrl
        ctrl.stop()
        n = len(self.steering.profile.joints)
        ctrl.set_swing_modulation(np.ones(n), np.zeros(n), self.steering.config.coefficient_rate_per_s)
        if self._frequency_before is not None:
            ctrl.set_frequency(self._frequency_before)
        if self._amplitude_before is not None:
            ctrl.set_amplitude(self._amplitude_before)   # stored; applied by the next start
        self.last = None


def steering_for(mapping: str, profile: RobotProfile, steering_file: str | os.PathLike = "steering.yaml") -> Steering:
    """The steering file (with the mapping's overrides) and the mapping's speed map; without a speed map, a
    Steering that rejects every command saying why."""
    config = load_steering_config(steering_file, mapping=mapping)
    try:
        return Steering(config, load_speed_map(mapping, config), profile)
    except CpgConfigError as exc:
        if exc.parameter != "config file":
            raise
        name = config.speed_map.format(mapping=mapping)
        return Steering(config, {}, profile, f"a speed map {name} for mapping {mapping!r}; measure it with "
                                             f"`sim_speed_map --mapping {mapping} --out config/{name}`")
