"""Output mapping (paper eq. 4): oscillator outputs -> joint angles, from config/mapping_<name>.yaml.

Per joint: angle (rad) = radians(centre_deg + polarity * gain_deg * s), with the normalised output
s = r sin(theta) / R_ref (= sin(theta) at the nominal amplitude), so the swing is centre +- gain and an
amplitude command scales it around a fixed centre. ``lead_cycles`` is the phase lead of a joint's oscillator
over its leg's J1 oscillator (it sets the intra-leg offsets of the network). ``polarity`` -1 mirrors a joint
(paper Fig. 11: the hind J1 axis points the other way).

Layering of the YAML (later wins, field by field): ``joints`` (per role, every leg) < ``legs`` (per leg) <
``gaits.<gait>.joints`` < ``gaits.<gait>.legs``; ``gaits.<gait>.frequency_hz`` overrides ``frequency_hz``.

Schedules. Any field except ``polarity``, at any layer, may instead be a schedule over the command: values at
knots of the oscillator frequency (Hz) and optionally of the amplitude command (swing scale, 1.0 nominal):

    gain_deg: {frequency_hz: [1.5, 2.0, 2.5], values: [30, 28, 25]}
    centre_deg: {frequency_hz: [1.5, 2.5], amplitude: [0.8, 1.2], values: [[60, 62], [64, 66]]}

(2-D: one row of values per amplitude knot.) Between knots the value is interpolated linearly (bilinearly on
a grid); outside the knots it is clamped to the end value, so a schedule is continuous everywhere and constant
beyond its ends. A one-knot schedule is a constant. Each value obeys its field's rule (gain >= 0, lead within
[-1, 1]). ``ResolvedMapping.at(f, a)`` evaluates a gait's mapping; its plain arrays are the values at the
gait's ``frequency_hz`` and amplitude 1.0.
"""
from __future__ import annotations

import math
import os
from dataclasses import dataclass
from typing import Any, Callable, Mapping

import numpy as np

from .config import load_yaml
from .errors import CpgConfigError, finite
from .foot_path import FootPathMapper, ResolvedFootPath, resolve_foot_path
from .foot_path import check_field as check_foot_field
from .profile import ROLES, RobotProfile

FIELDS = ("centre_deg", "gain_deg", "lead_cycles", "polarity")


SCHEDULE_KEYS = ("frequency_hz", "amplitude", "values")


def _segment(knots: np.ndarray, x: float) -> tuple[int, float, float]:
    """(left knot index, weight of the right knot, d weight / dx) of x on clamped piecewise-linear knots."""
    n = len(knots)
    if n == 1 or x <= knots[0]:
        return 0, 0.0, 0.0
    if x >= knots[-1]:
        return n - 2, 1.0, 0.0
    i = int(np.searchsorted(knots, x, side="right")) - 1
    width = float(knots[i + 1] - knots[i])
    return i, (x - float(knots[i])) / width, 1.0 / width


@dataclass(frozen=True)
class Schedule:
    """A field's value at knots of frequency (and amplitude), interpolated linearly and clamped at the ends."""
    frequency_hz: tuple[float, ...]
    amplitude: tuple[float, ...] | None
    values: tuple[Any, ...]          # (F,) or, with amplitude knots, (A,) rows of (F,)

    def evaluate(self, frequency_hz: float, amplitude: float) -> tuple[float, float, float]:
        """(value, d value / d frequency per Hz, d value / d amplitude) at one command."""
        fk, v = np.asarray(self.frequency_hz), np.asarray(self.values, dtype=float)
        if len(fk) == 1:
            fi, fw, fd = 0, 0.0, 0.0
            v = v[..., [0, 0]] if v.ndim == 2 else v[[0, 0]]
        else:
            fi, fw, fd = _segment(fk, frequency_hz)
        if self.amplitude is None:
            a, b = float(v[fi]), float(v[fi + 1])
            return a + fw * (b - a), fd * (b - a), 0.0
        ak = np.asarray(self.amplitude)
        if len(ak) == 1:
            ai, aw, ad = 0, 0.0, 0.0
            v = v[[0, 0]]
        else:
            ai, aw, ad = _segment(ak, amplitude)
        lo = v[ai, fi] + fw * (v[ai, fi + 1] - v[ai, fi])          # along frequency, at the lower amplitude knot
        hi = v[ai + 1, fi] + fw * (v[ai + 1, fi + 1] - v[ai + 1, fi])
        dlo, dhi = fd * (v[ai, fi + 1] - v[ai, fi]), fd * (v[ai + 1, fi + 1] - v[ai + 1, fi])
        return float(lo + aw * (hi - lo)), float(dlo + aw * (dhi - dlo)), float(ad * (hi - lo))


@dataclass(frozen=True)
class MappingPoint:
    """A gait's mapping evaluated at one (frequency, amplitude), with its sensitivities (profile order)."""
    centre: np.ndarray           # rad
    signed_gain: np.ndarray      # rad, polarity * gain
    lead_cycles: np.ndarray      # cycles
    dcentre_df: np.ndarray       # rad per Hz
    dgain_df: np.ndarray         # rad per Hz (of the signed gain)
    dcentre_da: np.ndarray       # rad per unit amplitude
    dgain_da: np.ndarray


_SCALE = {"centre_deg": math.pi / 180.0, "gain_deg": math.pi / 180.0, "lead_cycles": 1.0}


@dataclass(frozen=True)
class ResolvedMapping:
    """The mapping of one gait, as arrays in the profile's joint order (schedules evaluated at frequency_hz, 1.0)."""
    frequency_hz: float
    centre: np.ndarray       # rad
    gain: np.ndarray         # rad (>= 0)
    polarity: np.ndarray     # +1 / -1
    lead_cycles: np.ndarray  # cycles (0 for J1)
    schedules: tuple[tuple[str, int, Schedule], ...] = ()   # (field, joint index, schedule)
    # A foot-path mapping (cpg_core.foot_path) drives the joints through its feet instead; centre is then its
    # stance pose and gain zero.
    foot_path: ResolvedFootPath | None = None

    @property
    def signed_gain(self) -> np.ndarray:
        return self.polarity * self.gain

    @property
    def scheduled(self) -> bool:
        return bool(self.schedules)

    @property
    def lead_scheduled(self) -> bool:
        return any(f == "lead_cycles" for f, _, _ in self.schedules)

    def at(self, frequency_hz: float, amplitude: float) -> MappingPoint:
        """This gait's mapping at an oscillator frequency (Hz) and amplitude command, with its derivatives."""
        cols = {"centre_deg": self.centre.copy(), "gain_deg": self.gain.copy(),
                "lead_cycles": self.lead_cycles.copy()}
        d_df = {f: np.zeros_like(self.centre) for f in cols}
        d_da = {f: np.zeros_like(self.centre) for f in cols}
        for field, k, schedule in self.schedules:
            v, df, da = schedule.evaluate(frequency_hz, amplitude)
            scale = _SCALE[field]
            cols[field][k], d_df[field][k], d_da[field][k] = v * scale, df * scale, da * scale
        p = self.polarity
        return MappingPoint(cols["centre_deg"], p * cols["gain_deg"], cols["lead_cycles"],
                            d_df["centre_deg"], p * d_df["gain_deg"], d_da["centre_deg"], p * d_da["gain_deg"])


@dataclass(frozen=True)
class MappingProfile:
    name: str
    description: str
    resolved: Mapping[str | None, ResolvedMapping]   # None = no gait override

    def for_gait(self, gait: str | None) -> ResolvedMapping:
        return self.resolved.get(gait, self.resolved[None])

    @property
    def frequency_hz(self) -> float:
        return self.resolved[None].frequency_hz


def _knots(where: str, value: Any) -> tuple[float, ...]:
    allowed = "a non-empty list of finite numbers > 0, strictly increasing"
    if not isinstance(value, (list, tuple)) or not value:
        raise CpgConfigError(where, value, allowed)
    knots = tuple(finite(where, x) for x in value)
    if knots[0] <= 0 or any(b <= a for a, b in zip(knots, knots[1:])):
        raise CpgConfigError(where, value, allowed)
    return knots


def _schedule(where: str, field: str, spec: Mapping[str, Any],
              check: "Callable[[str, str, Any], Any] | None" = None) -> Schedule:
    """A schedule over the command whose values each pass ``check(where, field, value)`` (default: the joint
    fields' rules)."""
    check = check or _check_field
    if field == "polarity":
        raise CpgConfigError(where, dict(spec), "+1 or -1 (polarity cannot be scheduled)")
    if not set(spec) <= set(SCHEDULE_KEYS) or "frequency_hz" not in spec or "values" not in spec:
        raise CpgConfigError(where, dict(spec), "a schedule {frequency_hz: [knots], values: [one per knot]} "
                                                "with an optional amplitude: [knots] (then values: one row per "
                                                "amplitude knot)")
    fk = _knots(f"{where}.frequency_hz", spec["frequency_hz"])
    ak = None if spec.get("amplitude") is None else _knots(f"{where}.amplitude", spec["amplitude"])
    values = spec["values"]
    shape = f"{len(fk)} values (one per frequency knot)"
    rows = [values]
    if ak is not None:
        shape = f"{len(ak)} rows (one per amplitude knot) of {len(fk)} values (one per frequency knot)"
        if not isinstance(values, (list, tuple)) or len(values) != len(ak):
            raise CpgConfigError(f"{where}.values", values, shape)
        rows = list(values)
    checked = []
    for row in rows:
        if not isinstance(row, (list, tuple)) or len(row) != len(fk):
            raise CpgConfigError(f"{where}.values", values, shape)
        checked.append(tuple(check(f"{where}.values", field, x) for x in row))
    return Schedule(fk, ak, tuple(checked) if ak is not None else checked[0])


def _check_field(where: str, field: str, value: Any) -> float | Schedule:
    if isinstance(value, Mapping):
        return _schedule(where, field, value)
    v = finite(where, value)
    if field == "gain_deg" and v < 0:
        raise CpgConfigError(where, v, "a gain >= 0 degrees (use polarity -1 to mirror)")
    if field == "polarity" and v not in (-1.0, 1.0):
        raise CpgConfigError(where, v, "+1 or -1")
    if field == "lead_cycles" and not -1.0 <= v <= 1.0:
        raise CpgConfigError(where, v, "a phase lead in cycles, within [-1, 1]")
    return v


def _apply_roles(where: str, spec: Any, roles: Mapping[str, dict[str, Any]]) -> None:
    if spec is None:
        return
    if not isinstance(spec, Mapping) or not set(spec) <= set(ROLES):
        raise CpgConfigError(where, spec, f"a mapping of joint roles {list(ROLES)} -> fields")
    for role, fields in spec.items():
        if not isinstance(fields, Mapping) or not set(fields) <= set(FIELDS):
            raise CpgConfigError(f"{where}.{role}", fields, f"a mapping with keys among {list(FIELDS)}")
        for field, value in fields.items():
            roles[role][field] = _check_field(f"{where}.{role}.{field}", field, value)


def _apply_legs(where: str, spec: Any, per_leg: Mapping[str, Mapping[str, dict[str, Any]]]) -> None:
    if spec is None:
        return
    if not isinstance(spec, Mapping) or not set(spec) <= set(per_leg):
        raise CpgConfigError(where, spec, f"a mapping of legs {list(per_leg)} -> joint roles")
    for leg, roles in spec.items():
        _apply_roles(f"{where}.{leg}", roles, per_leg[leg])


def _frequency(where: str, value: Any) -> float:
    v = finite(where, value)
    if v <= 0:
        raise CpgConfigError(where, v, "a frequency > 0 Hz")
    return v


def mapping_from_dict(data: Mapping[str, Any], profile: RobotProfile, source: str = "mapping") -> MappingProfile:
    """Validate a mapping dict (schema in the module docstring) against a robot profile."""
    unknown = set(data) - {"name", "description", "profile", "frequency_hz", "joints", "legs", "gaits", "foot_path"}
    if unknown:
        raise CpgConfigError(f"{source} keys", sorted(unknown),
                             "only name, description, profile, frequency_hz, joints, legs, gaits, foot_path")
    if data.get("profile", profile.name) != profile.name:   # angles written for another robot's joints
        raise CpgConfigError(f"{source}.profile", data["profile"], f"{profile.name!r} (the robot profile in use)")
    if "foot_path" in data:
        return _foot_path_mapping(data, profile, source)
    joints = data.get("joints")
    if not isinstance(joints, Mapping) or set(joints) != set(ROLES):
        raise CpgConfigError(f"{source}.joints", joints, f"one entry per joint role {list(ROLES)}")
    base_roles: dict[str, dict[str, Any]] = {r: {} for r in ROLES}
    _apply_roles(f"{source}.joints", joints, base_roles)
    for role in ROLES:
        missing = [f for f in ("centre_deg", "gain_deg") if f not in base_roles[role]]
        if missing:
            raise CpgConfigError(f"{source}.joints.{role}", joints[role], f"the fields {missing} as well")
        base_roles[role].setdefault("lead_cycles", 0.0)
        base_roles[role].setdefault("polarity", 1.0)
    base_freq = _frequency(f"{source}.frequency_hz", data.get("frequency_hz"))

    def resolve(gait: str | None, gait_spec: Mapping[str, Any] | None) -> ResolvedMapping:
        per_leg = {leg: {r: dict(base_roles[r]) for r in ROLES} for leg in profile.legs}
        _apply_legs(f"{source}.legs", data.get("legs"), per_leg)
        freq = base_freq
        if gait_spec is not None:
            where = f"{source}.gaits.{gait}"
            if not isinstance(gait_spec, Mapping) or not set(gait_spec) <= {"frequency_hz", "joints", "legs"}:
                raise CpgConfigError(where, gait_spec, "a mapping with keys among frequency_hz, joints, legs")
            for leg in profile.legs:
                _apply_roles(f"{where}.joints", gait_spec.get("joints"), per_leg[leg])
            _apply_legs(f"{where}.legs", gait_spec.get("legs"), per_leg)
            if "frequency_hz" in gait_spec:
                freq = _frequency(f"{where}.frequency_hz", gait_spec["frequency_hz"])
        cols = {f: np.zeros(len(profile.joints)) for f in FIELDS}
        schedules = []
        for k, j in enumerate(profile.joints):
            for f in FIELDS:
                value = per_leg[j.leg][j.role][f]
                if isinstance(value, Schedule):
                    schedules.append((f, k, value))
                    value = value.evaluate(freq, 1.0)[0]
                cols[f][k] = value
            if j.role == "j1" and (cols["lead_cycles"][k] != 0.0 or any(
                    f == "lead_cycles" and i == k for f, i, _ in schedules)):
                raise CpgConfigError(f"{source} {j.leg}.j1.lead_cycles", per_leg[j.leg][j.role]["lead_cycles"],
                                     "0 (J1 is the reference of its leg; leg lags come from the gait table)")
        arrays = {f: v.copy() for f, v in cols.items()}
        arrays["centre_deg"], arrays["gain_deg"] = np.radians(arrays["centre_deg"]), np.radians(arrays["gain_deg"])
        for a in arrays.values():
            a.setflags(write=False)
        return ResolvedMapping(freq, arrays["centre_deg"], arrays["gain_deg"], arrays["polarity"],
                               arrays["lead_cycles"], tuple(schedules))

    return _mapping_profile(data, source, resolve)


def _mapping_profile(data: Mapping[str, Any], source: str,
                     resolve: Callable[[str | None, Mapping[str, Any] | None], ResolvedMapping]) -> MappingProfile:
    """The default mapping and one per gait of ``gaits``, each from ``resolve(gait, its section)``."""
    resolved: dict[str | None, ResolvedMapping] = {None: resolve(None, None)}
    gaits = data.get("gaits") or {}
    if not isinstance(gaits, Mapping):
        raise CpgConfigError(f"{source}.gaits", gaits, "a mapping of gait name -> overrides")
    for gait, spec in gaits.items():
        resolved[str(gait)] = resolve(str(gait), spec)
    return MappingProfile(str(data.get("name", source)), str(data.get("description", "")), resolved)


def _foot_field(where: str, field: str, value: Any) -> Any:
    """A foot-path value or schedule (resolve_foot_path has checked the field names)."""
    if isinstance(value, Mapping):
        return _schedule(where, field, value, check=check_foot_field)
    return check_foot_field(where, field, value)


def _foot_path_mapping(data: Mapping[str, Any], profile: RobotProfile, source: str) -> MappingProfile:
    """A foot-path mapping (cpg_core.foot_path): loci per gait, the joints by inverse kinematics."""
    for key in ("joints", "legs"):
        if key in data:
            raise CpgConfigError(f"{source}.{key}", data[key], "no joint fields in a foot_path mapping (its joints "
                                                               "come from the feet by inverse kinematics)")
    base_freq = _frequency(f"{source}.frequency_hz", data.get("frequency_hz"))
    mapper = FootPathMapper(profile, np.zeros(len(profile.legs), dtype=int))
    n = len(profile.joints)

    def resolve(gait: str | None, gait_spec: Mapping[str, Any] | None) -> ResolvedMapping:
        layers: list[tuple[str, Any]] = [(f"{source}.foot_path", data["foot_path"])]
        freq = base_freq
        if gait_spec is not None:
            where = f"{source}.gaits.{gait}"
            if not isinstance(gait_spec, Mapping) or not set(gait_spec) <= {"frequency_hz", "foot_path"}:
                raise CpgConfigError(where, gait_spec, "a mapping with keys among frequency_hz, foot_path")
            layers.append((f"{where}.foot_path", gait_spec.get("foot_path")))
            if "frequency_hz" in gait_spec:
                freq = _frequency(f"{where}.frequency_hz", gait_spec["frequency_hz"])
        path = resolve_foot_path(f"{source} gait {gait or 'default'}", layers, profile, freq, _foot_field)
        stance = mapper.stance_pose(path.values)
        stance.setflags(write=False)
        zeros = np.zeros(n)
        zeros.setflags(write=False)
        return ResolvedMapping(freq, stance, zeros, np.ones(n), zeros, (), path)

    return _mapping_profile(data, source, resolve)


def mapping_file(name_or_path: str | os.PathLike) -> str:
    """The file of a mapping profile: a name (``'paper'`` -> ``mapping_paper.yaml``) or a path as given."""
    ref = str(name_or_path)
    return ref if ref.endswith((".yaml", ".yml")) or os.sep in ref else f"mapping_{ref}.yaml"


def load_mapping(name_or_path: "MappingProfile | str | os.PathLike", profile: RobotProfile) -> MappingProfile:
    """Load a mapping profile: a name (``'paper'`` -> ``mapping_paper.yaml``) or a path to a YAML file."""
    if isinstance(name_or_path, MappingProfile):
        return name_or_path
    ref = str(name_or_path)
    if not isinstance(name_or_path, (str, os.PathLike)) or not ref:
        raise CpgConfigError("mapping", name_or_path, "a mapping profile name (e.g. 'paper') or a YAML path")
    file = mapping_file(ref)
    return mapping_from_dict(load_yaml(file), profile, source=os.path.basename(file))


def map_outputs(s: np.ndarray, mapping: ResolvedMapping) -> np.ndarray:
    """Joint angles (rad) for normalised outputs ``s`` (profile order): centre + polarity * gain * s."""
    return mapping.centre + mapping.signed_gain * np.asarray(s)
