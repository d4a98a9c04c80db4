"""The mock ERS-7's body sensors, sans-I/O: an accelerometer reading gravity in a tilted trunk, and paw switches
following the simulated legs. Updated by `World.step` once a server cycle (after the servos moved).

Accelerometer: the trunk stands still at a roll and pitch (degrees, REP 103 senses: positive roll lifts the left
side, positive pitch puts the nose down) that are constant (`set_tilt`) or follow a script of keyframes
(``tilt_script``: server time -> roll, pitch, linear in between, held after the last key). It reads gravity only,
the specific force f = g (-sin p, sin r cos p, cos r cos p) in the trunk frame, which the robot profile's sensor
map turns into device values (OPEN-R's convention: accelZ = -9.81 standing level, accelX > 0 nose down),
saturated at the sensor's range. Walking accelerations are not simulated.

Paw switches: a paw reads 1.0 (pressed) when the lowest point of its foot ball, by the forward kinematics of its
leg's simulated J1/J2/J3 (servo positions, not targets), is at least ``paw_stance_height_m`` below the J1/J2 axes,
measured in the trunk frame with the trunk taken as level (the tilt does not move the floor); else 0.0. That
presses every paw in the stance pose and releases a paw whose leg swings up.
"""
from __future__ import annotations

import bisect
import functools
import math
from typing import Mapping, Optional, Sequence

import numpy as np

from cpg_core.config import load_yaml
from cpg_core.errors import CpgConfigError, finite
from cpg_core.kinematics import GEOMETRY_FILE, LegGeometry, forward_kinematics, load_leg_geometries, pitch_first_legs

from ..urbi.encoder import DeviceMap, UrbiEncoder
from ..urbi.sensors import SensorMap

ROLES = ("j1", "j2", "j3")




def parse_tilt_script(raw: Optional[Sequence]) -> list[tuple[float, float, float]]:
    """``[{t_s, roll_deg, pitch_deg}, ...]`` -> [(t_ms, roll_deg, pitch_deg)] with strictly increasing times."""
    keys: list[tuple[float, float, float]] = []
    for k, key in enumerate(raw or ()):
        if not isinstance(key, Mapping):
            raise CpgConfigError(f"body.tilt_script[{k}]", key, "{t_s: s, roll_deg: deg, pitch_deg: deg}")
        t_ms = finite(f"body.tilt_script[{k}].t_s", key.get("t_s")) * 1000.0
        if keys and t_ms <= keys[-1][0]:
            raise CpgConfigError(f"body.tilt_script[{k}].t_s", key.get("t_s"), "times in increasing order")
        keys.append((t_ms, finite(f"body.tilt_script[{k}].roll_deg", key.get("roll_deg", 0.0)),
                     finite(f"body.tilt_script[{k}].pitch_deg", key.get("pitch_deg", 0.0))))
    return keys


class BodySensors:
    """Sets the accelerometer's and paws' device values of a `World` from its clock, tilt and joints."""

    def __init__(self, profile, sensors: SensorMap, cfg: Mapping) -> None:
        self.sensors = sensors
        self.gravity = finite("body.gravity_mps2", cfg.get("gravity_mps2"))
        self.stance_height_m = finite("body.paw_stance_height_m", cfg.get("paw_stance_height_m"))
        tilt = cfg.get("tilt") or {}
        self._tilt = (finite("body.tilt.roll_deg", tilt.get("roll_deg", 0.0)),
                      finite("body.tilt.pitch_deg", tilt.get("pitch_deg", 0.0)))
        self._script = parse_tilt_script(cfg.get("tilt_script"))
        geometry_cfg = _geometry_config()
        geometry = pitch_first_legs(load_leg_geometries(geometry_cfg, profile))
        self._foot_radius = finite("foot.radius", (geometry_cfg.get("foot") or {}).get("radius"))
        self._pressed: dict[str, tuple[tuple[float, ...], bool]] = {}   # paw -> (its leg's degrees, pressed)
        by_joint = UrbiEncoder(profile).by_joint
        # per paw: its leg's geometry and the J1, J2, J3 device maps (URBI degrees -> profile radians)
        self._legs: list[tuple[str, LegGeometry, tuple[DeviceMap, ...]]] = [
            (paw, geometry[leg], tuple(by_joint[profile.joint(leg, role).name] for role in ROLES))
            for leg, paw in zip(sensors.legs, sensors.paws)]

    def set_tilt(self, roll_deg: float, pitch_deg: float) -> None:
        """Hold the trunk at this roll and pitch from now on (replaces the script)."""
        self._tilt = (finite("roll_deg", roll_deg), finite("pitch_deg", pitch_deg))
        self._script = []

    def tilt_at(self, now_ms: float) -> tuple[float, float]:
        """(roll, pitch) in degrees at server time `now_ms`."""
        if not self._script:
            return self._tilt
        times = [k[0] for k in self._script]
        i = bisect.bisect_right(times, now_ms)
        if i == 0:
            return self._script[0][1:]
        if i == len(self._script):
            return self._script[-1][1:]
        (t0, r0, p0), (t1, r1, p1) = self._script[i - 1], self._script[i]
        f = (now_ms - t0) / (t1 - t0)
        return r0 + (r1 - r0) * f, p0 + (p1 - p0) * f

    def specific_force(self, now_ms: float) -> tuple[float, float, float]:
        """Gravity's specific force in the trunk frame (REP 103, m/s^2) at the tilt of `now_ms`."""
        roll, pitch = (math.radians(a) for a in self.tilt_at(now_ms))
        g = self.gravity
        return (-g * math.sin(pitch), g * math.sin(roll) * math.cos(pitch), g * math.cos(roll) * math.cos(pitch))

    def paw_pressed(self, devices: Mapping) -> dict[str, bool]:
        out = {}
        for paw, geom, maps in self._legs:
            degrees = tuple(devices[m.device].position for m in maps)
            cached = self._pressed.get(paw)
            if cached is None or cached[0] != degrees:       # kinematics only for a leg that moved
                angles = np.array([m.to_radians(d) for m, d in zip(maps, degrees)])
                lowest = float(forward_kinematics(geom, angles)[2]) - self._foot_radius
                cached = self._pressed[paw] = (degrees, lowest <= -self.stance_height_m)
            out[paw] = cached[1]
        return out

    def update(self, devices: Mapping, now_ms: float) -> None:
        for name, value in self.sensors.device_values(self.specific_force(now_ms)).items():
            devices[name].position = value
        lo, hi = self.sensors.paw_range
        for paw, pressed in self.paw_pressed(devices).items():
            devices[paw].position = hi if pressed else lo


@functools.lru_cache(maxsize=None)
def _geometry_config() -> dict:
    """The leg geometry file, read once per process (a world is built per connection test; YAML is slow)."""
    return load_yaml(GEOMETRY_FILE)
