"""Sensory feedback for the CPG controller: foot load -> oscillator phase, trunk tilt -> joint centres.

Two terms, each with its own sensor input, gains in config/feedback.yaml (the rules are written out there):

- phase (Owaki et al. 2013, "Tegotae"): per leg, dtheta/dt += -sigma L cos(theta_J1 - psi) on the leg's three
  oscillators, L = the leg's share of the weight, psi = the J1 phase at which the gait lifts that foot. The
  added rate is capped at ``max_rate_fraction`` x omega, so every phase keeps advancing.
- posture (Kimura's vestibular reflex): joint centres += side/fore signed gains x roll, pitch and their rates,
  limited in size and in rate.

Inputs are stamped with this module's clock (the controller's time) when they arrive; an input older than
``timeout_s`` is stale and its term's weight fades linearly to 0 over ``fade_s`` (and back when it returns).
With every gain 0, or switched off and faded out, `advance` leaves the network untouched and the correction is
exactly zero: the controller is then the open-loop one, bit for bit.
"""
from __future__ import annotations

import math
import os
from dataclasses import dataclass, field, replace
from typing import Any, Mapping, Optional, Sequence

import numpy as np

from .config import load_yaml
from .errors import CpgConfigError, finite
from .network import TWO_PI
from .profile import RobotProfile

ROLES = ("j1", "j2", "j3")
TERMS = ("phase", "posture")
MAX_TILT_RAD = math.pi / 2   # a roll or pitch beyond this is not a trunk attitude the reflex can act on
POSTURE_GAINS = ("roll_gain", "roll_rate_gain", "pitch_gain", "pitch_rate_gain")
PHASE_GAINS = ("sigma_rad_s", "gait_sigma_rad_s")   # the fields the file's one `sigma_rad_s` key sets
SECTION_KEYS = {"phase": ("sigma_rad_s", "max_rate_fraction", "liftoff_phase_cycles"),
                "posture": POSTURE_GAINS + ("tilt_deadband_rad", "rate_deadband_rad_s", "max_correction_rad",
                                            "rate_limit_rad_s")}
MAX_LOAD = 1e4               # N (or any unit: loads are normalised to shares); beyond this a reading is garbage


@dataclass(frozen=True)
class FeedbackConfig:
    """config/feedback.yaml, validated (see that file for the meaning of every field)."""
    enabled: bool = True
    timeout_s: float = 0.25
    fade_s: float = 0.5
    sigma_rad_s: float = 0.0
    # gaits with a load gain of their own (the file's `sigma_rad_s: {<gait>: ..., default: ...}`); others: sigma_rad_s
    gait_sigma_rad_s: Mapping[str, float] = field(default_factory=dict)
    max_rate_fraction: float = 0.5
    liftoff_phase_cycles: Mapping[str, Mapping[str, float]] = field(
        default_factory=lambda: {"default": {"front": 0.75, "hind": 0.25}})
    roll_gain: Mapping[str, float] = field(default_factory=lambda: dict.fromkeys(ROLES, 0.0))
    roll_rate_gain: Mapping[str, float] = field(default_factory=lambda: dict.fromkeys(ROLES, 0.0))
    pitch_gain: Mapping[str, float] = field(default_factory=lambda: dict.fromkeys(ROLES, 0.0))
    pitch_rate_gain: Mapping[str, float] = field(default_factory=lambda: dict.fromkeys(ROLES, 0.0))
    max_correction_rad: float = 0.25
    rate_limit_rad_s: float = 5.0
    tilt_deadband_rad: float = 0.0
    rate_deadband_rad_s: float = 0.0
    # a mapping profile's own values of some phase/posture fields (`mappings.<name>` in the file), by field name
    mapping_overrides: Mapping[str, Mapping[str, Any]] = field(default_factory=dict)

    def scaled(self, phase: float = 1.0, posture: float = 1.0) -> "FeedbackConfig":
        """The same config with the phase gain times ``phase`` and every posture gain times ``posture`` (the
        mappings' own gains too)."""
        def times(fields: Mapping[str, Any]) -> dict[str, Any]:
            out = dict(fields)
            for names, k in ((PHASE_GAINS, phase), (POSTURE_GAINS, posture)):
                for name in set(names) & set(out):
                    value = out[name]   # a gain, or gains by gait / joint role
                    out[name] = {g: v * k for g, v in value.items()} if isinstance(value, Mapping) else value * k
            return out
        own = times({name: getattr(self, name) for name in PHASE_GAINS + POSTURE_GAINS})
        return replace(self, **own, mapping_overrides={m: times(o) for m, o in self.mapping_overrides.items()})

    def for_mapping(self, mapping: str | None) -> "FeedbackConfig":
        """The config in force for a controller with this mapping profile: its own values where it has them."""
        own = self.mapping_overrides.get(mapping or "")
        return replace(self, **own, mapping_overrides={}) if own else self

    def liftoff_table(self, mapping: str | None) -> Mapping[str, Mapping[str, float]]:
        """The lift-off phases per gait (and `default`) for a mapping profile: its own, else the common ones."""
        return self.for_mapping(mapping).liftoff_phase_cycles

    def sigma_for(self, gait: str) -> float:
        """The load gain sigma (rad/s) of a gait: its own, else the common one."""
        return self.gait_sigma_rad_s.get(gait, self.sigma_rad_s)

    @property
    def posture_gains(self) -> tuple[Mapping[str, float], ...]:
        return self.roll_gain, self.roll_rate_gain, self.pitch_gain, self.pitch_rate_gain


def _role_gains(where: str, value: Any) -> dict[str, float]:
    if not isinstance(value, Mapping) or set(value) - set(ROLES):
        raise CpgConfigError(where, value, f"a mapping of joint roles {list(ROLES)} to gains")
    return {r: finite(f"{where}.{r}", value.get(r, 0.0), -10.0, 10.0) for r in ROLES}


def _liftoff(where: str, value: Any) -> dict[str, dict[str, float]]:
    if not isinstance(value, Mapping) or "default" not in value:
        raise CpgConfigError(where, value, "a mapping of gait names (and `default`) to {front: cycles, hind: cycles}")
    out = {}
    for gait, ends in value.items():
        if not isinstance(ends, Mapping) or set(ends) != {"front", "hind"}:
            raise CpgConfigError(f"{where}.{gait}", ends, "{front: cycles, hind: cycles}")
        out[str(gait)] = {e: finite(f"{where}.{gait}.{e}", ends[e], 0.0, 1.0, hi_open=True) for e in ("front", "hind")}
    return out


def _sigma(where: str, value: Any) -> tuple[float, dict[str, float]]:
    """`sigma_rad_s`: one gain for every gait, or `{<gait>: gain, ..., default: gain}`."""
    if not isinstance(value, Mapping):
        return finite(where, value, 0.0, 100.0, unit="rad/s"), {}
    if "default" not in value:
        raise CpgConfigError(where, value, "a gain in rad/s, or a mapping of gait names (and `default`) to gains")
    gains = {str(g): finite(f"{where}.{g}", v, 0.0, 100.0, unit="rad/s") for g, v in value.items()}
    return gains.pop("default"), gains


def _mapping_overrides(where: str, data: Mapping[str, Any]) -> dict[str, dict[str, Any]]:
    """`mappings: {<profile>: {phase: {...}, posture: {...}}}`: each validated as the common file with those
    keys replaced, and kept as the fields it names."""
    value = data.get("mappings", {}) or {}
    allowed = "a mapping of mapping profile names to {phase: {...}, posture: {...}} with keys of those sections"
    if not isinstance(value, Mapping):
        raise CpgConfigError(f"{where}.mappings", value, allowed)
    out: dict[str, dict[str, Any]] = {}
    for name, sections in value.items():
        at = f"{where}.mappings.{name}"
        if not isinstance(sections, Mapping) or not sections or set(sections) - {"phase", "posture"}:
            raise CpgConfigError(at, sections, allowed)
        merged: dict[str, Any] = {k: v for k, v in data.items() if k != "mappings"}
        names: list[str] = []
        for section, keys in sections.items():
            if not isinstance(keys, Mapping) or not keys or set(keys) - set(SECTION_KEYS[section]):
                raise CpgConfigError(f"{at}.{section}", keys, f"a mapping of keys among {list(SECTION_KEYS[section])}")
            merged[section] = {**(data.get(section) or {}), **keys}
            names += [f for key in keys for f in (PHASE_GAINS if key == "sigma_rad_s" else (key,))]
        resolved = feedback_config_from_dict(merged, at)
        out[str(name)] = {n: getattr(resolved, n) for n in names}
    return out


def feedback_config_from_dict(data: Mapping[str, Any], where: str = "feedback") -> FeedbackConfig:
    """Validate a feedback config (the content of config/feedback.yaml)."""
    if not isinstance(data, Mapping):
        raise CpgConfigError(where, data, "a mapping with enabled, timeout_s, fade_s, phase, posture and mappings")
    unknown = sorted(set(data) - {"enabled", "timeout_s", "fade_s", "phase", "posture", "mappings"})
    if unknown:
        raise CpgConfigError(f"{where}.{unknown[0]}", data[unknown[0]],
                             "one of the keys enabled, timeout_s, fade_s, phase, posture, mappings")
    enabled = data.get("enabled", True)
    if not isinstance(enabled, bool):
        raise CpgConfigError(f"{where}.enabled", enabled, "true or false")
    phase, posture = data.get("phase", {}) or {}, data.get("posture", {}) or {}
    for name, section in (("phase", phase), ("posture", posture)):
        if not isinstance(section, Mapping):
            raise CpgConfigError(f"{where}.{name}", section, "a mapping")
        extra = sorted(set(section) - set(SECTION_KEYS[name]))
        if extra:   # e.g. phase.mappings of the older files: now top-level `mappings`
            raise CpgConfigError(f"{where}.{name}.{extra[0]}", section[extra[0]],
                                 f"one of the keys {list(SECTION_KEYS[name])} (a mapping's own values go under "
                                 f"the top-level `mappings`)")
    sigma, gait_sigma = _sigma(f"{where}.phase.sigma_rad_s", phase.get("sigma_rad_s", 0.0))
    return FeedbackConfig(
        enabled=enabled,
        timeout_s=finite(f"{where}.timeout_s", data.get("timeout_s", 0.25), 0.0, 60.0, lo_open=True, unit="s"),
        fade_s=finite(f"{where}.fade_s", data.get("fade_s", 0.5), 0.0, 60.0, lo_open=True, unit="s"),
        sigma_rad_s=sigma,
        gait_sigma_rad_s=gait_sigma,
        max_rate_fraction=finite(f"{where}.phase.max_rate_fraction", phase.get("max_rate_fraction", 0.5), 0.0, 1.0,
                                 hi_open=True),
        liftoff_phase_cycles=_liftoff(f"{where}.phase.liftoff_phase_cycles",
                                      phase.get("liftoff_phase_cycles", {"default": {"front": 0.75, "hind": 0.25}})),
        roll_gain=_role_gains(f"{where}.posture.roll_gain", posture.get("roll_gain", {})),
        roll_rate_gain=_role_gains(f"{where}.posture.roll_rate_gain", posture.get("roll_rate_gain", {})),
        pitch_gain=_role_gains(f"{where}.posture.pitch_gain", posture.get("pitch_gain", {})),
        pitch_rate_gain=_role_gains(f"{where}.posture.pitch_rate_gain", posture.get("pitch_rate_gain", {})),
        max_correction_rad=finite(f"{where}.posture.max_correction_rad", posture.get("max_correction_rad", 0.25),
                                  0.0, 1.0, unit="rad"),
        rate_limit_rad_s=finite(f"{where}.posture.rate_limit_rad_s", posture.get("rate_limit_rad_s", 5.0), 0.0,
                                1000.0, lo_open=True, unit="rad/s"),
        tilt_deadband_rad=finite(f"{where}.posture.tilt_deadband_rad", posture.get("tilt_deadband_rad", 0.0),
                                 0.0, 1.0, unit="rad"),
        rate_deadband_rad_s=finite(f"{where}.posture.rate_deadband_rad_s", posture.get("rate_deadband_rad_s", 0.0),
                                   0.0, 100.0, unit="rad/s"),
        mapping_overrides=_mapping_overrides(where, data))


def load_feedback_config(name_or_path: "str | os.PathLike | FeedbackConfig" = "feedback.yaml") -> FeedbackConfig:
    """config/feedback.yaml (or any file / an already built config)."""
    if isinstance(name_or_path, FeedbackConfig):
        return name_or_path
    return feedback_config_from_dict(load_yaml(name_or_path), f"feedback ({name_or_path})")


class _Term:
    """One feedback term's input freshness and fade weight (0 = no effect, 1 = full gain)."""

    def __init__(self) -> None:
        self.stamp: Optional[float] = None   # feedback clock of the last input
        self.weight = 0.0
        self.enabled = True

    def state(self, now: float, timeout_s: float, gain: bool) -> str:
        if not (self.enabled and gain):
            return "off"
        if self.stamp is None:
            return "waiting"
        return "stale" if now - self.stamp > timeout_s else "active"

    def advance(self, now: float, h: float, timeout_s: float, fade_s: float, gain: bool) -> None:
        target = 1.0 if self.state(now, timeout_s, gain) == "active" else 0.0
        if self.weight != target:
            step = h / fade_s
            self.weight = min(target, self.weight + step) if target > self.weight else max(target, self.weight - step)


@dataclass(frozen=True)
class TermStatus:
    state: str        # off (gain 0 or switched off) | waiting (no input yet) | active | stale (input too old)
    weight: float     # fade weight in force, 0..1
    age_s: float      # s since the last input (inf: none yet)


class SensoryFeedback:
    """The feedback state of one controller (profile order of legs and joints). See the module docstring."""

    def __init__(self, profile: RobotProfile, config: FeedbackConfig | str | os.PathLike = "feedback.yaml",
                 mapping: str | None = None) -> None:
        self.profile = profile
        self.mapping = mapping                   # the controller's mapping profile: whose lift-off phases apply
        self.legs = profile.legs
        n = len(profile.joints)
        self._leg_of = np.array([self.legs.index(j.leg) for j in profile.joints])
        self._j1 = np.array([profile.index(profile.joint(leg, "j1").name) for leg in self.legs])
        self._front = np.array([profile.is_front(leg) for leg in self.legs])
        side = np.array([profile.side_sign(j.leg) for j in profile.joints])
        fore = np.array([profile.fore_sign(j.leg) for j in profile.joints])
        self._side, self._fore = side, fore
        self._role = [j.role for j in profile.joints]
        self.time = 0.0
        self.terms = {t: _Term() for t in TERMS}
        self._loads = np.zeros(len(self.legs))
        self._tilt = np.zeros(4)                 # roll, pitch, roll rate, pitch rate
        self._has_rates = False
        self.phase_rate = np.zeros(n)            # rad/s added to each oscillator in the last sub-step
        self.correction = np.zeros(n)            # rad added to each joint centre
        self.phase_engaged = False
        self._gait = "default"
        self.configure(load_feedback_config(config))

    # ---- configuration -------------------------------------------------------------------------------------
    def configure(self, config: FeedbackConfig) -> None:
        """New gains (cpg_node's run-time parameters); the state and the fade weights carry over. The values in
        force are the controller's mapping's own where the config has them (`mappings` in feedback.yaml)."""
        self.config = config = config.for_mapping(self.mapping)
        n = len(self.profile.joints)
        gains = np.zeros((4, n))
        for row, g in enumerate(config.posture_gains):
            gains[row] = [g[role] for role in self._role]
        gains[:2] *= self._side
        gains[2:] *= self._fore
        self._posture_gains = gains              # (4, n): per joint, applied to (roll, roll rate, pitch, pitch rate)
        self._has_posture_gain = bool(np.any(gains != 0.0)) and config.max_correction_rad > 0
        tilt_band, rate_band = config.tilt_deadband_rad, config.rate_deadband_rad_s
        self._deadband = np.array([tilt_band, rate_band, tilt_band, rate_band])   # the gains' row order
        self.set_gait(self._gait)

    def set_gait(self, gait: str) -> None:
        table = self.config.liftoff_phase_cycles
        ends = table.get(gait, table["default"])
        self._gait = gait
        self.sigma_rad_s = self.config.sigma_for(gait)   # the load gain in force
        self._psi = TWO_PI * np.where(self._front, ends["front"], ends["hind"])

    @property
    def liftoff_phases(self) -> dict[str, float]:
        """The lift-off phase psi (cycles) per leg in force: the controller's mapping's own, for its gait."""
        return {leg: float(p / TWO_PI) for leg, p in zip(self.legs, self._psi)}

    def set_enabled(self, enabled: bool) -> None:
        """Switch every term on or off (the weights fade over fade_s either way)."""
        for term in self.terms.values():
            term.enabled = bool(enabled)

    @property
    def enabled(self) -> bool:
        return self.config.enabled and all(t.enabled for t in self.terms.values())

    def _gain(self, term: str) -> bool:
        if not self.config.enabled:
            return False
        return self.sigma_rad_s > 0 if term == "phase" else self._has_posture_gain

    # ---- inputs (validated; a rejected input changes nothing) ---------------------------------------------
    def set_loads(self, loads: Sequence[float] | np.ndarray) -> None:
        """Foot loads in the profile's leg order: normal forces (N) or 1/0 contact switches; >= 0 each."""
        arr = np.asarray(loads, dtype=float) if _is_numeric_sequence(loads) else None
        if arr is None or arr.shape != (len(self.legs),):
            raise CpgConfigError("foot loads", loads, f"{len(self.legs)} numbers in leg order {list(self.legs)}")
        bad = ~np.isfinite(arr) | (arr < 0) | (arr > MAX_LOAD)
        if bad.any():
            names = [leg for leg, b in zip(self.legs, bad) if b]
            raise CpgConfigError(f"foot loads of {names}", arr[bad].tolist(),
                                 f"finite loads in [0, {MAX_LOAD:g}] (N, or 1/0 for a switch)")
        total = float(arr.sum())
        self._loads = arr / total if total > 0 else np.zeros_like(arr)
        self.terms["phase"].stamp = self.time

    def set_attitude(self, roll: float, pitch: float, roll_rate: float | None = None,
                     pitch_rate: float | None = None) -> None:
        """Trunk roll and pitch (rad, REP 103) and, if the sensor has them, their rates (rad/s)."""
        lim = MAX_TILT_RAD
        values = [finite("trunk roll", roll, -lim, lim, unit="rad"),
                  finite("trunk pitch", pitch, -lim, lim, unit="rad")]
        rates = (roll_rate, pitch_rate)
        if (roll_rate is None) != (pitch_rate is None):
            raise CpgConfigError("trunk rates", rates, "both roll_rate and pitch_rate, or neither")
        if roll_rate is None:
            values += [0.0, 0.0]
        else:
            values += [finite("trunk roll rate", roll_rate, -100.0, 100.0, unit="rad/s"),
                       finite("trunk pitch rate", pitch_rate, -100.0, 100.0, unit="rad/s")]
        self._has_rates = roll_rate is not None
        self._tilt = np.array([values[0], values[2], values[1], values[3]])   # gains' row order
        self.terms["posture"].stamp = self.time

    # ---- time ------------------------------------------------------------------------------------------------
    def advance(self, h: float, theta: np.ndarray, omega: float, held: Optional[np.ndarray] = None) -> bool:
        """One controller sub-step of h seconds: fade weights, move the correction, and add the phase term to
        ``theta`` (the network's phases, in place; not to the oscillators ``held`` marks, which a perturbation
        holds still). True if ``theta`` was changed."""
        self.time += h
        cfg = self.config
        for name, term in self.terms.items():
            term.advance(self.time, h, cfg.timeout_s, cfg.fade_s, self._gain(name))
        self._advance_posture(h)
        w = self.terms["phase"].weight
        self.phase_engaged = w > 0.0 and self.sigma_rad_s > 0.0
        if not self.phase_engaged:
            if self.phase_rate.any():
                self.phase_rate[:] = 0.0
            return False
        per_leg = -w * self.sigma_rad_s * self._loads * np.cos(theta[self._j1] - self._psi)
        cap = cfg.max_rate_fraction * abs(omega)
        np.clip(per_leg, -cap, cap, out=per_leg)
        self.phase_rate = per_leg[self._leg_of]
        if held is not None:
            self.phase_rate[held] = 0.0
        theta += h * self.phase_rate
        np.remainder(theta, TWO_PI, out=theta)
        return True

    def _advance_posture(self, h: float) -> None:
        w = self.terms["posture"].weight
        if w == 0.0 and not self.correction.any():
            return
        lim = self.config.max_correction_rad
        band = self._deadband
        tilt = np.sign(self._tilt) * np.maximum(np.abs(self._tilt) - band, 0.0)   # the gait's own sway is no error
        target = np.clip(w * (tilt @ self._posture_gains), -lim, lim)
        step = self.config.rate_limit_rad_s * h
        self.correction = self.correction + np.clip(target - self.correction, -step, step)

    # ---- reporting -------------------------------------------------------------------------------------------
    def status(self) -> dict[str, TermStatus]:
        cfg = self.config
        out = {}
        for name, term in self.terms.items():
            age = math.inf if term.stamp is None else self.time - term.stamp
            out[name] = TermStatus(term.state(self.time, cfg.timeout_s, self._gain(name)), term.weight, age)
        return out

    @property
    def has_rates(self) -> bool:
        """Whether the last attitude input carried roll/pitch rates (the ERS-7's accelerometer does not)."""
        return self._has_rates


def _is_numeric_sequence(value: Any) -> bool:
    if isinstance(value, np.ndarray):
        return value.dtype.kind in "biuf"
    return isinstance(value, (list, tuple)) and all(
        isinstance(v, (int, float, np.integer, np.floating)) and not isinstance(v, bool) for v in value)


def tilt_from_gravity(accel: Sequence[float]) -> tuple[float, float]:
    """Roll and pitch (rad) of a trunk at rest from its accelerometer's specific force (body frame, +g on z
    level): what a sensor without orientation (the ERS-7) gives the posture reflex."""
    ax, ay, az = (finite(f"linear_acceleration.{a}", v, unit="m/s^2") for a, v in zip("xyz", accel))
    if math.hypot(ax, ay, az) < 1.0:
        raise CpgConfigError("linear_acceleration", [ax, ay, az], "a specific force of at least 1 m/s^2 (gravity)")
    return math.atan2(ay, az), math.atan2(-ax, math.hypot(ay, az))


def roll_pitch_of_quaternion(x: float, y: float, z: float, w: float) -> tuple[float, float]:
    """Roll and pitch (rad, ZYX Euler as PyBullet and tf2) of a unit quaternion."""
    q = [finite(f"orientation.{a}", v) for a, v in zip("xyzw", (x, y, z, w))]
    norm = math.sqrt(sum(v * v for v in q))
    if not 0.5 < norm < 1.5:
        raise CpgConfigError("orientation", q, "a unit quaternion (x, y, z, w)")
    x, y, z, w = (v / norm for v in q)
    roll = math.atan2(2.0 * (w * x + y * z), 1.0 - 2.0 * (x * x + y * y))
    pitch = math.asin(max(-1.0, min(1.0, 2.0 * (w * y - z * x))))
    return roll, pitch
