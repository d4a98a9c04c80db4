"""URBI 1 command text for the bridge: joint frames, motors, tagged queries, streamed read-back, stop.

Security rule: nothing a caller passes is ever copied into URBI text. Joint names only SELECT a device from
the robot profile's whitelist (the profile's device names are checked against a strict ASCII identifier
pattern once, at construction); values must be finite real numbers and are printed with a fixed format;
tags must match ``[A-Za-z0-9_]+``. Anything else raises `LocalProtocolError` and nothing is produced.
"""
from __future__ import annotations

import math
import re
from dataclasses import dataclass
from typing import Iterable, Mapping

from cpg_core.errors import is_finite_real, quote

from .errors import LocalProtocolError

_IDENT = re.compile(r"[A-Za-z_][A-Za-z0-9_]*\Z")
_TAG = re.compile(r"[A-Za-z0-9_]{1,64}\Z")
STREAM_TAG = "readback"   # outer tag shared by every read-back loop: one `stop readback;` ends them all


@dataclass(frozen=True)
class DeviceMap:
    """One joint's URBI boundary: ROS joint name <-> URBI device, with URBI deg = sign*deg(rad) + offset."""
    joint: str
    device: str
    sign: float
    offset_deg: float
    range_deg: tuple[float, float]

    def to_urbi(self, radians: float) -> tuple[float, bool]:
        """Device value in degrees, clamped to the device range, and whether it was clamped."""
        deg = self.sign * math.degrees(radians) + self.offset_deg
        lo, hi = self.range_deg
        clamped = min(max(deg, lo), hi)
        return clamped, clamped != deg

    def to_radians(self, urbi_deg: float) -> float:
        return math.radians((urbi_deg - self.offset_deg) * self.sign)


def _finite(name: str, value) -> float:
    if not is_finite_real(value) or not math.isfinite(math.degrees(value)):   # 1e308 rad overflows in degrees
        raise LocalProtocolError(f"{name} = {value!r} is not allowed: expected a finite number (radians)")
    return float(value)


def check_tag(tag) -> str:
    if not isinstance(tag, str) or not _TAG.match(tag):
        raise LocalProtocolError(f"tag = {quote(tag)} is not allowed: expected 1-64 characters of [A-Za-z0-9_]")
    return tag


class UrbiEncoder:
    """Builds URBI 1 text for a robot profile's joints (`cpg_core.profile.RobotProfile` with `urbi:` fields).

    `decimals` is the fixed number of decimals of every value (3 -> 0.001 deg, below servo resolution).
    `sensor_devices` (the profile's, see `urbi.sensors.SensorMap.devices`) are streamed after the joints.
    """

    def __init__(self, profile, decimals: int = 3, sensor_devices: Iterable[str] = ()) -> None:
        if isinstance(decimals, bool) or not isinstance(decimals, int) or not 0 <= decimals <= 6:
            raise LocalProtocolError(f"decimals = {decimals!r} is not allowed: expected an int in 0..6")
        self.decimals = decimals
        maps = []
        for j in profile.joints:
            if j.urbi is None:
                continue
            if not _IDENT.match(j.urbi.device):
                raise LocalProtocolError(f"profile device {j.urbi.device!r} of {j.name!r}: expected an ASCII "
                                         f"URBI identifier [A-Za-z_][A-Za-z0-9_]*")
            lo, hi = j.urbi.range_deg
            maps.append(DeviceMap(j.name, j.urbi.device, float(j.urbi.sign), float(j.urbi.offset_deg),
                                  (float(lo), float(hi))))
        if not maps:
            raise LocalProtocolError(f"profile {profile.name!r} has no joint with an urbi: device")
        self.devices: tuple[DeviceMap, ...] = tuple(maps)
        self.by_joint: dict[str, DeviceMap] = {m.joint: m for m in maps}
        self.by_device: dict[str, DeviceMap] = {m.device: m for m in maps}
        self.sensor_devices: tuple[str, ...] = tuple(sensor_devices)
        for dev in self.sensor_devices:
            if not isinstance(dev, str) or not _IDENT.match(dev) or dev in self.by_device:
                raise LocalProtocolError(f"sensor device {dev!r}: expected an ASCII URBI identifier "
                                         f"[A-Za-z_][A-Za-z0-9_]* that is not a joint's device")

    @property
    def joint_names(self) -> tuple[str, ...]:
        return tuple(m.joint for m in self.devices)

    # -- validation (shared by the node's input check) -------------------------------------------------------
    def validate_targets(self, names: Iterable, positions: Iterable) -> dict[str, float]:
        """Check a JointState-like (names, positions) pair; return {joint: radians}. Raises LocalProtocolError."""
        names, positions = list(names), list(positions)
        if len(names) != len(positions):
            raise LocalProtocolError(f"{len(names)} joint names but {len(positions)} positions: "
                                     f"expected one position per name")
        if not names:
            raise LocalProtocolError("no joint targets: expected at least one of " + ", ".join(self.joint_names))
        out: dict[str, float] = {}
        for name, value in zip(names, positions):
            if not isinstance(name, str) or name not in self.by_joint:
                raise LocalProtocolError(f"joint name {quote(name)} is not allowed: expected one of "
                                         f"{list(self.joint_names)}")
            if name in out:
                raise LocalProtocolError(f"joint name {quote(name)} appears twice: expected each joint at most once")
            out[name] = _finite(f"position of {name}", value)
        return out

    # -- commands --------------------------------------------------------------------------------------------
    def joint_frame(self, targets: Mapping[str, float], duration_ms: int | None = None) -> tuple[bytes, int]:
        """One frame assigning every given joint at the same instant (``&``), in profile order.

        Returns the text and how many values were clamped to their device range. `duration_ms` makes each
        assignment a timed one (``time:32``): the device moves smoothly over that time.
        """
        checked = self.validate_targets(list(targets.keys()), list(targets.values()))
        suffix = ""
        if duration_ms is not None:
            if isinstance(duration_ms, bool) or not isinstance(duration_ms, int) or not 0 < duration_ms <= 60000:
                raise LocalProtocolError(f"duration_ms = {duration_ms!r} is not allowed: expected an int in 1..60000")
            suffix = f" time:{duration_ms}"
        parts, clamped = [], 0
        for m in self.devices:
            if m.joint in checked:
                deg, was_clamped = m.to_urbi(checked[m.joint])
                clamped += was_clamped
                parts.append(f"{m.device}.val = {deg:.{self.decimals}f}{suffix}")
        return (" & ".join(parts) + ";\n").encode("ascii"), clamped

    @staticmethod
    def motors(on: bool) -> bytes:
        if not isinstance(on, bool):
            raise LocalProtocolError(f"motors({on!r}): expected True or False")
        return b"motors on;\n" if on else b"motors off;\n"

    def query(self, tag: str, joint: str) -> bytes:
        """A tagged query of one joint's value, answered ``[time:tag] value`` (used as the latency ping)."""
        check_tag(tag)
        if joint not in self.by_joint:
            raise LocalProtocolError(f"joint name {quote(joint)} is not allowed: expected one of "
                                     f"{list(self.joint_names)}")
        return f"{tag}: {self.by_joint[joint].device}.val;\n".encode("ascii")

    def start_streams(self, stream_tag: str = STREAM_TAG) -> bytes:
        """Stream every joint's and sensor's value each server cycle, as the URBI 1.0 kernel parses it
        (``tag: loop tag: dev.val,``, not the later ``<<``). Each line comes tagged with the device name."""
        check_tag(stream_tag)
        devices = [m.device for m in self.devices] + list(self.sensor_devices)
        return "".join(f"{stream_tag}: loop {d}: {d}.val,\n" for d in devices).encode("ascii")

    @staticmethod
    def stop(tag: str = STREAM_TAG) -> bytes:
        return f"stop {check_tag(tag)};\n".encode("ascii")
