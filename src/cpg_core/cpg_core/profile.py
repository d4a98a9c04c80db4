"""Robot profile: joint names, order, limits and the URBI boundary, read from config (e.g. aibo_ers7.yaml)."""
from __future__ import annotations

import os
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from .config import load_yaml
from .errors import CpgConfigError, finite

ROLES = ("j1", "j2", "j3")


@dataclass(frozen=True)
class UrbiDevice:
    """How one joint appears on the URBI wire: device name, sign and offset (degrees), device range."""
    device: str
    sign: float
    offset_deg: float
    range_deg: tuple[float, float]


@dataclass(frozen=True)
class Joint:
    name: str
    leg: str
    role: str            # j1 (rotator), j2 (abductor), j3 (knee)
    lower: float         # rad
    upper: float         # rad
    max_velocity: float  # rad/s
    urbi: UrbiDevice | None
    max_effort: float | None = None   # N m (None: the simulator's servo.torque_limit_nm)


@dataclass(frozen=True)
class RobotProfile:
    """The robot's leg joints in the order used on every JointState of the stack."""
    name: str
    legs: tuple[str, ...]
    joints: tuple[Joint, ...]
    leg_ends: dict[str, str] = field(default_factory=dict, hash=False)    # leg -> front | hind
    leg_sides: dict[str, str] = field(default_factory=dict, hash=False)   # leg -> left | right (REP 103)
    hardware_mapping: str = "paper"   # the mapping to drive the real robot with (the sim ones are tuned on PyBullet)
    leg_geometry: str | None = None   # link lengths file (cpg_core.kinematics): foot-path mappings need one
    # The simulator's model of the robot (URDF, feet, physics overrides), validated by sim_bridge.robot_model.
    simulation: dict[str, Any] = field(default_factory=dict, hash=False, compare=False)

    def is_front(self, leg: str) -> bool:
        return self.leg_ends[leg] == "front"

    def is_left(self, leg: str) -> bool:
        return self.leg_sides[leg] == "left"

    def fore_sign(self, leg: str) -> float:
        """+1 for a front leg, -1 for a hind leg (the body x of its hip)."""
        return 1.0 if self.is_front(leg) else -1.0

    def side_sign(self, leg: str) -> float:
        """+1 for a left leg, -1 for a right leg (the body y of its hip)."""
        return 1.0 if self.is_left(leg) else -1.0

    @property
    def front_legs(self) -> tuple[str, ...]:
        return tuple(leg for leg in self.legs if self.is_front(leg))

    @property
    def left_legs(self) -> tuple[str, ...]:
        return tuple(leg for leg in self.legs if self.is_left(leg))

    @property
    def joint_names(self) -> tuple[str, ...]:
        return tuple(j.name for j in self.joints)

    @property
    def lower(self) -> np.ndarray:
        return np.array([j.lower for j in self.joints])

    @property
    def upper(self) -> np.ndarray:
        return np.array([j.upper for j in self.joints])

    @property
    def max_velocity(self) -> np.ndarray:
        return np.array([j.max_velocity for j in self.joints])

    def index(self, joint_name: str) -> int:
        for i, j in enumerate(self.joints):
            if j.name == joint_name:
                return i
        raise CpgConfigError("joint name", joint_name, f"one of {list(self.joint_names)}")

    def joint(self, leg: str, role: str) -> Joint:
        for j in self.joints:
            if j.leg == leg and j.role == role:
                return j
        raise CpgConfigError("joint", f"{leg}/{role}", f"a leg in {list(self.legs)} and a role in {list(ROLES)}")


def load_robot_profile(name_or_path: str | os.PathLike = "aibo_ers7") -> RobotProfile:
    """Load and validate a robot profile: a name (``'aibo_ers7'`` -> ``aibo_ers7.yaml``) or a path."""
    ref = str(name_or_path)
    data = load_yaml(ref if ref.endswith((".yaml", ".yml")) else ref + ".yaml")
    legs = tuple(data.get("legs") or ())
    if len(legs) == 0 or len(set(legs)) != len(legs):
        raise CpgConfigError("profile legs", list(legs), "a non-empty list of distinct leg names")
    joints = []
    for k, raw in enumerate(data.get("joints") or ()):
        where = f"joints[{k}]"
        if not isinstance(raw, dict) or "name" not in raw:
            raise CpgConfigError(where, raw, "a mapping with name, leg, role, lower, upper, max_velocity")
        if raw.get("leg") not in legs:
            raise CpgConfigError(f"{where}.leg", raw.get("leg"), f"one of {list(legs)}")
        if raw.get("role") not in ROLES:
            raise CpgConfigError(f"{where}.role", raw.get("role"), f"one of {list(ROLES)}")
        lower, upper = finite(f"{where}.lower", raw.get("lower")), finite(f"{where}.upper", raw.get("upper"))
        if not lower < upper:
            raise CpgConfigError(f"{where}.lower/upper", (lower, upper), "lower < upper (radians)")
        vmax = finite(f"{where}.max_velocity", raw.get("max_velocity"))
        if vmax <= 0:
            raise CpgConfigError(f"{where}.max_velocity", vmax, "a positive speed in rad/s")
        urbi = None
        if raw.get("urbi") is not None:
            u = raw["urbi"]
            rng = tuple(finite(f"{where}.urbi.range_deg", v) for v in u.get("range_deg", ()))
            if len(rng) != 2 or not rng[0] < rng[1]:
                raise CpgConfigError(f"{where}.urbi.range_deg", u.get("range_deg"), "[min, max] degrees, min < max")
            sign = finite(f"{where}.urbi.sign", u.get("sign", 1.0))
            if sign not in (-1.0, 1.0):
                raise CpgConfigError(f"{where}.urbi.sign", sign, "+1 or -1")
            device = str(u.get("device", ""))
            if not device.isidentifier():
                raise CpgConfigError(f"{where}.urbi.device", device, "a URBI identifier such as legLF1")
            urbi = UrbiDevice(device, sign, finite(f"{where}.urbi.offset_deg", u.get("offset_deg", 0.0)), rng)
        effort = None
        if raw.get("max_effort") is not None:
            effort = finite(f"{where}.max_effort", raw["max_effort"], 0.0, allowed="a positive torque in N m",
                            lo_open=True)
        joints.append(Joint(str(raw["name"]), raw["leg"], raw["role"], lower, upper, vmax, urbi, effort))
    names = [j.name for j in joints]
    if len(set(names)) != len(names):
        raise CpgConfigError("profile joint names", names, "distinct names")
    for leg in legs:
        for role in ROLES:
            if sum(1 for j in joints if j.leg == leg and j.role == role) != 1:
                raise CpgConfigError("profile joints", f"{leg}/{role}", "exactly one joint per leg and role")
    layout = data.get("leg_layout")
    if not isinstance(layout, dict) or set(layout) != set(legs):
        raise CpgConfigError("profile leg_layout", layout, f"one entry {{end: front|hind, side: left|right}} per leg "
                                                           f"of {list(legs)}")
    ends, sides = {}, {}
    for leg in legs:
        entry = layout[leg] if isinstance(layout[leg], dict) else {}
        if entry.get("end") not in ("front", "hind") or entry.get("side") not in ("left", "right"):
            raise CpgConfigError(f"profile leg_layout.{leg}", layout[leg], "{end: front|hind, side: left|right}")
        ends[leg], sides[leg] = entry["end"], entry["side"]
    hardware_mapping = data.get("hardware_mapping", "paper")
    if not isinstance(hardware_mapping, str) or not hardware_mapping:
        raise CpgConfigError("profile hardware_mapping", hardware_mapping, "a mapping name such as paper")
    simulation = data.get("simulation") or {}
    if not isinstance(simulation, dict):
        raise CpgConfigError("profile simulation", simulation, "a mapping (urdf, foot_links, physics)")
    leg_geometry = data.get("leg_geometry")
    if leg_geometry is not None and (not isinstance(leg_geometry, str) or not leg_geometry):
        raise CpgConfigError("profile leg_geometry", leg_geometry,
                             "a geometry file name such as aibo_ers7_geometry.yaml")
    return RobotProfile(str(data.get("name", ref)), legs, tuple(joints), ends, sides, hardware_mapping,
                        leg_geometry, simulation)
