"""The simulator's model of a robot beyond its joints: URDF, foot links and physics overrides.

Read from the robot profile's ``simulation:`` section (config/<profile>.yaml); a profile without one is the
generated-URDF case (``<name>.urdf`` from share/sim_bridge/urdf, foot ball on the shank link):

    simulation:
      urdf: {pybullet_data: a1/a1.urdf}     # or {file: aibo_ers7.urdf} (share/sim_bridge/urdf, or a path)
      foot_links: {LF: FL_toe, RF: FR_toe, RH: RR_toe, LH: RL_toe}
      leg_length_m: 0.4                     # hip to foot, for Froude numbers v^2 / (g * leg length)
      physics:                              # replaces keys of config/sim_physics.yaml, section by section
        servo: {bandwidth_per_s: 40.0}
        reset: {stand_pose_deg: {front: {j1: 45, j2: 0, j3: -90}, hind: {j1: 45, j2: 0, j3: -90}}}
        runner: {mapping: a1}
"""
from __future__ import annotations

import copy
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from cpg_core.errors import CpgConfigError, finite
from cpg_core.profile import RobotProfile, load_robot_profile

URDF_SOURCES = ("file", "pybullet_data")


@dataclass(frozen=True)
class SimModel:
    urdf: str                           # file name (share/sim_bridge/urdf) or absolute path
    foot_links: dict[str, str] | None   # leg -> URDF link holding the foot ball; None: found by convention
    physics: dict[str, Any]             # overrides of the physics config's sections
    leg_length_m: float | None = None   # hip to foot, m (dimensionless speeds); None: not given


def pybullet_data_path(relative: str) -> Path:
    """A file shipped in the pybullet_data package (installed with PyBullet)."""
    import pybullet_data

    path = Path(pybullet_data.getDataPath()) / relative
    if not path.is_file():
        raise CpgConfigError("profile simulation.urdf.pybullet_data", relative,
                             f"a file inside pybullet_data ({pybullet_data.getDataPath()})")
    return path


def sim_model(profile: RobotProfile) -> SimModel:
    """The profile's ``simulation`` section, validated."""
    sim = profile.simulation
    unknown = set(sim) - {"urdf", "foot_links", "physics", "leg_length_m"}
    if unknown:
        raise CpgConfigError("profile simulation keys", sorted(unknown),
                             "only urdf, foot_links, physics, leg_length_m")
    spec = sim.get("urdf", {"file": f"{profile.name}.urdf"})
    if not isinstance(spec, dict) or len(spec) != 1 or next(iter(spec)) not in URDF_SOURCES:
        raise CpgConfigError("profile simulation.urdf", spec, f"one of {{source: path}} with source in "
                                                              f"{list(URDF_SOURCES)}")
    source, where = next(iter(spec.items()))
    urdf = str(pybullet_data_path(str(where))) if source == "pybullet_data" else str(where)
    feet = sim.get("foot_links")
    if feet is not None and (not isinstance(feet, dict) or set(feet) != set(profile.legs)
                             or not all(isinstance(v, str) and v for v in feet.values())):
        raise CpgConfigError("profile simulation.foot_links", feet, f"one URDF link name per leg of "
                                                                    f"{list(profile.legs)}")
    physics = sim.get("physics") or {}
    if not isinstance(physics, dict) or not all(isinstance(v, dict) for v in physics.values()):
        raise CpgConfigError("profile simulation.physics", physics, "a mapping of physics config sections "
                                                                    "(physics, servo, reset, fall, runner) -> keys")
    leg = sim.get("leg_length_m")
    leg_length = None if leg is None else finite("profile simulation.leg_length_m", leg, 0.0,
                                                 allowed="a positive length in m", lo_open=True)
    return SimModel(urdf, None if feet is None else {str(k): str(v) for k, v in feet.items()}, physics, leg_length)


def robot_urdf(profile: RobotProfile | str) -> Path:
    """The URDF file the simulator loads for a profile (share/sim_bridge/urdf, a path or pybullet_data)."""
    from .physics import find_urdf  # physics imports this module

    prof = profile if isinstance(profile, RobotProfile) else load_robot_profile(profile)
    return find_urdf(sim_model(prof).urdf)


def robot_description(profile: RobotProfile | str) -> str:
    """The profile's URDF as robot_state_publisher's ``robot_description``: relative mesh file names (as in
    pybullet_data's robots) made absolute ``file://`` URIs, which RViz resolves from anywhere."""
    import xml.etree.ElementTree as ET

    urdf = robot_urdf(profile)
    tree = ET.parse(urdf)
    for mesh in tree.getroot().iter("mesh"):
        name = mesh.get("filename", "")
        if name and "://" not in name and not Path(name).is_absolute():
            mesh.set("filename", (urdf.parent / name).resolve().as_uri())
    return ET.tostring(tree.getroot(), encoding="unicode")


def with_overrides(config: dict[str, Any], overrides: dict[str, Any], source: str = "sim_physics.yaml") -> dict:
    """A copy of a physics config with the profile's overrides: each given key replaces the config's (a nested
    mapping as a whole), and only keys the config has may be given (a typo is an error, not a silent default)."""
    out = copy.deepcopy(config)
    for section, keys in overrides.items():
        if section not in out:
            raise CpgConfigError("profile simulation.physics", section, f"a section of {source}: {sorted(out)}")
        for key, value in keys.items():
            if key not in out[section]:
                raise CpgConfigError(f"profile simulation.physics.{section}", key,
                                     f"a key of {source} {section}: {sorted(out[section])}")
            out[section][key] = copy.deepcopy(value)
    return out


def runner_overrides(profile: RobotProfile | str) -> dict[str, Any]:
    """The profile's overrides of the runner section (its default mapping...), {} for none."""
    prof = profile if isinstance(profile, RobotProfile) else load_robot_profile(profile)
    return dict(sim_model(prof).physics.get("runner", {}))
