"""Output mapping (paper eq. 4): oscillator outputs -> joint angles, from config/mapping_<name>.yaml.

Per joint: angle (rad) = radians(centre_deg + polarity * gain_deg * s), with the normalised output
s = r sin(theta) / R_ref (= sin(theta) at the nominal amplitude), so the swing is centre +- gain and an
amplitude command scales it around a fixed centre. ``lead_cycles`` is the phase lead of a joint's oscillator
over its leg's J1 oscillator (it sets the intra-leg offsets of the network). ``polarity`` -1 mirrors a joint
(paper Fig. 11: the hind J1 axis points the other way).

Layering of the YAML (later wins, field by field): ``joints`` (per role, every leg) < ``legs`` (per leg) <
``gaits.<gait>.joints`` < ``gaits.<gait>.legs``; ``gaits.<gait>.frequency_hz`` overrides ``frequency_hz``.
"""
from __future__ import annotations

import math
import os
from dataclasses import dataclass
from typing import Any, Mapping

import numpy as np

from .config import load_yaml
from .errors import CpgConfigError
from .profile import ROLES, RobotProfile

FIELDS = ("centre_deg", "gain_deg", "lead_cycles", "polarity")


@dataclass(frozen=True)
class ResolvedMapping:
    """The mapping of one gait, as arrays in the profile's joint order."""
    frequency_hz: float
    centre: np.ndarray       # rad
    gain: np.ndarray         # rad (>= 0)
    polarity: np.ndarray     # +1 / -1
    lead_cycles: np.ndarray  # cycles (0 for J1)

    @property
    def signed_gain(self) -> np.ndarray:
        return self.polarity * self.gain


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


def _number(where: str, value: Any) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise CpgConfigError(where, value, "a finite number")
    return float(value)


def _check_field(where: str, field: str, value: Any) -> float:
    v = _number(where, value)
    if field == "gain_deg" and v < 0:
        raise CpgConfigError(where, v, "a gain >= 0 degrees (use polarity -1 to mirror)")
    if field == "polarity" and v not in (-1.0, 1.0):
        raise CpgConfigError(where, v, "+1 or -1")
    if field == "lead_cycles" and not -1.0 <= v <= 1.0:
        raise CpgConfigError(where, v, "a phase lead in cycles, within [-1, 1]")
    return v


def _apply_roles(where: str, spec: Any, roles: Mapping[str, dict[str, float]]) -> None:
    if spec is None:
        return
    if not isinstance(spec, Mapping) or not set(spec) <= set(ROLES):
        raise CpgConfigError(where, spec, f"a mapping of joint roles {list(ROLES)} -> fields")
    for role, fields in spec.items():
        if not isinstance(fields, Mapping) or not set(fields) <= set(FIELDS):
            raise CpgConfigError(f"{where}.{role}", fields, f"a mapping with keys among {list(FIELDS)}")
        for field, value in fields.items():
            roles[role][field] = _check_field(f"{where}.{role}.{field}", field, value)


def _apply_legs(where: str, spec: Any, per_leg: Mapping[str, Mapping[str, dict[str, float]]]) -> None:
    if spec is None:
        return
    if not isinstance(spec, Mapping) or not set(spec) <= set(per_leg):
        raise CpgConfigError(where, spec, f"a mapping of legs {list(per_leg)} -> joint roles")
    for leg, roles in spec.items():
        _apply_roles(f"{where}.{leg}", roles, per_leg[leg])


def _frequency(where: str, value: Any) -> float:
    v = _number(where, value)
    if v <= 0:
        raise CpgConfigError(where, v, "a frequency > 0 Hz")
    return v


def mapping_from_dict(data: Mapping[str, Any], profile: RobotProfile, source: str = "mapping") -> MappingProfile:
    """Validate a mapping dict (schema in the module docstring) against a robot profile."""
    unknown = set(data) - {"name", "description", "frequency_hz", "joints", "legs", "gaits"}
    if unknown:
        raise CpgConfigError(f"{source} keys", sorted(unknown),
                             "only name, description, frequency_hz, joints, legs, gaits")
    joints = data.get("joints")
    if not isinstance(joints, Mapping) or set(joints) != set(ROLES):
        raise CpgConfigError(f"{source}.joints", joints, f"one entry per joint role {list(ROLES)}")
    base_roles: dict[str, dict[str, float]] = {r: {} for r in ROLES}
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
        for k, j in enumerate(profile.joints):
            for f in FIELDS:
                cols[f][k] = per_leg[j.leg][j.role][f]
            if j.role == "j1" and cols["lead_cycles"][k] != 0.0:
                raise CpgConfigError(f"{source} {j.leg}.j1.lead_cycles", cols["lead_cycles"][k],
                                     "0 (J1 is the reference of its leg; leg lags come from the gait table)")
        arrays = {f: v.copy() for f, v in cols.items()}
        for a in arrays.values():
            a.setflags(write=False)
        return ResolvedMapping(freq, np.radians(arrays["centre_deg"]), np.radians(arrays["gain_deg"]),
                               arrays["polarity"], arrays["lead_cycles"])

    resolved: dict[str | None, ResolvedMapping] = {None: resolve(None, None)}
    gaits = data.get("gaits") or {}
    if not isinstance(gaits, Mapping):
        raise CpgConfigError(f"{source}.gaits", gaits, "a mapping of gait name -> overrides")
    for gait, spec in gaits.items():
        resolved[str(gait)] = resolve(str(gait), spec)
    return MappingProfile(str(data.get("name", source)), str(data.get("description", "")), resolved)


def load_mapping(name_or_path: str | os.PathLike, profile: RobotProfile) -> MappingProfile:
    """Load a mapping profile: a name (``'paper'`` -> ``mapping_paper.yaml``) or a path to a YAML file."""
    if isinstance(name_or_path, MappingProfile):
        return name_or_path
    ref = str(name_or_path)
    if not isinstance(name_or_path, (str, os.PathLike)) or not ref:
        raise CpgConfigError("mapping", name_or_path, "a mapping profile name (e.g. 'paper') or a YAML path")
    file = ref if ref.endswith((".yaml", ".yml")) or os.sep in ref else f"mapping_{ref}.yaml"
    return mapping_from_dict(load_yaml(file), profile, source=os.path.basename(file))


def map_outputs(s: np.ndarray, mapping: ResolvedMapping) -> np.ndarray:
    """Joint angles (rad) for normalised outputs ``s`` (profile order): centre + polarity * gain * s."""
    return mapping.centre + mapping.signed_gain * np.asarray(s)
