"""The ERS-7's streamed sensors at the URBI boundary, sans-I/O: device values in, checked REP 103 quantities out.

The robot profile's ``sensors:`` section (config/aibo_ers7.yaml) says which URBI device feeds which trunk axis,
with which sign and scale, and which values are possible. `SensorMap` is the ONE place where accelerometer
readings become REP 103 trunk-frame values (x forward, y left, z up, m/s^2, gravity included: +9.81 on z
standing still) and back (`device_values`, for the mock server). A value the sensor cannot produce (outside
its range, or not a finite number) raises `SensorValueError` naming the device, the value and the allowed range.
"""
from __future__ import annotations

import math
import numbers
import os
from dataclasses import dataclass
from typing import Any, Mapping, Sequence

from cpg_core.config import load_yaml
from cpg_core.errors import CpgConfigError

from .encoder import _IDENT
from .errors import RemoteProtocolError

TRUNK_AXES = ("x", "y", "z")


class SensorValueError(RemoteProtocolError):
    """The robot streamed a sensor value it cannot produce (NaN, infinite, out of range, not a number)."""


@dataclass(frozen=True)
class AccelAxis:
    """One trunk axis of the accelerometer: trunk value (m/s^2) = sign * scale * device value."""
    axis: str
    device: str
    sign: float


@dataclass(frozen=True)
class SensorMap:
    accel: tuple[AccelAxis, AccelAxis, AccelAxis]   # x, y, z
    accel_scale: float                               # device unit -> m/s^2
    accel_range: tuple[float, float]                 # device units
    accel_noise_mps2: float                          # standard deviation at rest
    legs: tuple[str, ...]                            # profile leg order
    paws: tuple[str, ...]                            # paw switch device of each leg, in that order
    paw_range: tuple[float, float]
    paw_pressed_at: float

    @property
    def accel_devices(self) -> tuple[str, ...]:
        return tuple(a.device for a in self.accel)

    @property
    def devices(self) -> tuple[str, ...]:
        """Every streamed sensor device: the accelerometer's (x, y, z), then the paws (profile leg order)."""
        return self.accel_devices + self.paws

    def is_sensor(self, device: str) -> bool:
        return device in self.accel_devices or device in self.paws

    def check(self, device: str, value: Any) -> float:
        """The device's value as a float, or SensorValueError if the sensor cannot have produced it."""
        if device in self.accel_devices:
            lo, hi = self.accel_range
        elif device in self.paws:
            lo, hi = self.paw_range
        else:
            raise SensorValueError(f"{device!r} is not a sensor of the profile: expected one of {list(self.devices)}")
        if isinstance(value, bool) or not isinstance(value, numbers.Real) or not math.isfinite(value):
            raise SensorValueError(f"{device} = {value!r} rejected: expected a finite number in [{lo:g}, {hi:g}]")
        if not lo <= float(value) <= hi:
            raise SensorValueError(f"{device} = {value!r} rejected: outside the sensor's range [{lo:g}, {hi:g}]")
        return float(value)

    def acceleration(self, values: Mapping[str, float]) -> tuple[float, float, float]:
        """Trunk-frame (REP 103) specific force in m/s^2 from the accelerometer devices' (checked) values."""
        x, y, z = (a.sign * self.accel_scale * float(values[a.device]) for a in self.accel)
        return x, y, z

    def device_values(self, trunk_mps2: Sequence[float]) -> dict[str, float]:
        """The inverse of `acceleration`: what each device reads for a trunk-frame specific force, saturated
        at the sensor's range (the mock server's accelerometer)."""
        lo, hi = self.accel_range
        return {a.device: min(max(a.sign * float(v) / self.accel_scale, lo), hi)
                for a, v in zip(self.accel, trunk_mps2)}

    def pressed(self, value: float) -> bool:
        return value >= self.paw_pressed_at


def _number(where: str, value: Any) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise CpgConfigError(where, value, "a finite number")
    return float(value)


def _range(where: str, value: Any) -> tuple[float, float]:
    if not isinstance(value, (list, tuple)) or len(value) != 2:
        raise CpgConfigError(where, value, "[min, max]")
    lo, hi = (_number(where, v) for v in value)
    if not lo < hi:
        raise CpgConfigError(where, value, "[min, max] with min < max")
    return lo, hi


def _device(where: str, value: Any) -> str:
    if not isinstance(value, str) or not _IDENT.match(value):
        raise CpgConfigError(where, value, "an ASCII URBI identifier such as accelX")
    return value


def sensor_map_from_config(data: Mapping, legs: Sequence[str]) -> SensorMap:
    """Validate a profile's ``sensors:`` mapping (see config/aibo_ers7.yaml) for the profile's `legs`."""
    if not isinstance(data, Mapping):
        raise CpgConfigError("profile sensors", data, "a mapping with accelerometer and paws")
    acc = data.get("accelerometer")
    if not isinstance(acc, Mapping):
        raise CpgConfigError("sensors.accelerometer", acc, "a mapping with x, y, z, scale, range, noise_mps2")
    axes = []
    for axis in TRUNK_AXES:
        raw = acc.get(axis)
        if not isinstance(raw, Mapping):
            raise CpgConfigError(f"sensors.accelerometer.{axis}", raw, "{device: <name>, sign: +1 or -1}")
        sign = _number(f"sensors.accelerometer.{axis}.sign", raw.get("sign", 1.0))
        if sign not in (-1.0, 1.0):
            raise CpgConfigError(f"sensors.accelerometer.{axis}.sign", sign, "+1 or -1")
        axes.append(AccelAxis(axis, _device(f"sensors.accelerometer.{axis}.device", raw.get("device")), sign))
    scale = _number("sensors.accelerometer.scale", acc.get("scale", 1.0))
    if scale <= 0:
        raise CpgConfigError("sensors.accelerometer.scale", scale, "a positive factor (device unit -> m/s^2)")
    noise = _number("sensors.accelerometer.noise_mps2", acc.get("noise_mps2"))
    if noise <= 0:
        raise CpgConfigError("sensors.accelerometer.noise_mps2", noise,
                             "a positive standard deviation in m/s^2 (a covariance of 0 means 'unknown')")
    paws = data.get("paws")
    if not isinstance(paws, Mapping) or not isinstance(paws.get("devices"), Mapping):
        raise CpgConfigError("sensors.paws", paws, "a mapping with devices {leg: device}, range, pressed_at")
    by_leg = paws["devices"]
    if set(by_leg) != set(legs):
        raise CpgConfigError("sensors.paws.devices", sorted(by_leg), f"one paw device for each leg of {list(legs)}")
    paw_devices = tuple(_device(f"sensors.paws.devices.{leg}", by_leg[leg]) for leg in legs)
    paw_range = _range("sensors.paws.range", paws.get("range"))
    pressed_at = _number("sensors.paws.pressed_at", paws.get("pressed_at"))
    if not paw_range[0] < pressed_at <= paw_range[1]:
        raise CpgConfigError("sensors.paws.pressed_at", pressed_at, f"a threshold inside {list(paw_range)}")
    every = [a.device for a in axes] + list(paw_devices)
    if len(set(every)) != len(every):
        raise CpgConfigError("sensor devices", every, "a different device for every axis and paw")
    ax, ay, az = axes
    return SensorMap((ax, ay, az), scale, _range("sensors.accelerometer.range", acc.get("range")), noise,
                     tuple(legs), paw_devices, paw_range, pressed_at)


def load_sensor_map(name_or_path: str | os.PathLike = "aibo_ers7") -> SensorMap:
    """The ``sensors:`` section of a robot profile: a name (``'aibo_ers7'`` -> ``aibo_ers7.yaml``) or a path."""
    ref = str(name_or_path)
    data = load_yaml(ref if ref.endswith((".yaml", ".yml")) else ref + ".yaml")
    if "sensors" not in data:
        raise CpgConfigError("profile sensors", ref, "a robot profile with a sensors: section (see aibo_ers7.yaml)")
    return sensor_map_from_config(data["sensors"], tuple(data.get("legs") or ()))
