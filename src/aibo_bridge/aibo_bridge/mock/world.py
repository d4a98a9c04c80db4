"""The simulated ERS-7 behind the mock server: joints with ranges and a speed limit, and read-only sensors.

Time is passed in (`step(now_ms)`), never read here. Every `cycle_ms` (32 ms, the ERS-7's servo buffer) each
joint with its motor on moves toward its target by at most max_velocity * dt; a timed assignment
(``time:``) moves the target itself linearly. Motors off: the joint goes limp and holds where it is. Then the
body sensors (accelerometer, paw switches: `mock.body`) read the new state; the other sensors are constants.
"""
from __future__ import annotations

import functools
import math
from dataclasses import dataclass, field
from typing import Optional

from ..urbi.sensors import SensorMap, load_sensor_map
from .body import BodySensors


@dataclass
class Device:
    name: str
    settable: bool                      # joints: True; sensors: False
    range_deg: tuple[float, float]
    max_speed_deg_s: float = 0.0        # joints only
    position: float = 0.0               # what `.val` reads (degrees, or sensor units)
    target: float = 0.0
    load: float = 0.0                   # 1 = motor on (blocked), 0 = loose
    gains: dict = field(default_factory=lambda: {"PGain": 0.0, "IGain": 0.0, "DGain": 0.0})
    ramp: Optional[tuple[float, float, float, float]] = None  # (t0_ms, t1_ms, start, end) of a timed assignment

    def clamp(self, value: float) -> float:
        lo, hi = self.range_deg
        return min(max(value, lo), hi)


class World:
    """All devices, the servo simulation and the server clock (ms since start)."""

    def __init__(self, devices: dict[str, Device], cycle_ms: float, servo_model: str = "rate_limited",
                 body: Optional[BodySensors] = None) -> None:
        if servo_model not in ("rate_limited", "instant"):
            raise ValueError(f"servo_model = {servo_model!r}: expected 'rate_limited' or 'instant'")
        self.devices = devices
        self.body = body        # sets the accelerometer's and paws' values after every servo update
        self.cycle_ms = cycle_ms
        self.servo_model = servo_model
        self.now_ms = 0.0       # server clock: stamps output lines (set on input and at every cycle)
        self._stepped_ms = 0.0  # time of the last servo update
        self.statements = 0   # statements executed by all sessions (throughput benchmark)

    def device(self, name: str) -> Optional[Device]:
        return self.devices.get(name)

    @property
    def joints(self) -> list[Device]:
        return [d for d in self.devices.values() if d.settable]

    def set_motors(self, on: bool) -> None:
        for d in self.joints:
            d.load = 1.0 if on else 0.0
            d.target, d.ramp = d.position, None   # on: hold where it is; off: limp, stays put

    def set_tilt(self, roll_deg: float, pitch_deg: float) -> None:
        """Hold the simulated trunk at this roll and pitch (degrees) from now on; the accelerometer reads it at once."""
        if self.body is None:
            raise ValueError("this world simulates no body sensors (no accelerometer to tilt)")
        self.body.set_tilt(roll_deg, pitch_deg)
        self.body.update(self.devices, self.now_ms)

    def set_load(self, dev: Device, value: float) -> None:
        dev.load = 1.0 if value >= 0.5 else 0.0
        dev.target, dev.ramp = dev.position, None

    def assign(self, dev: Device, value: float, duration_ms: float | None = None) -> None:
        """Set a joint's target (clamped to its range); with a duration, ramp it there linearly."""
        value = dev.clamp(value)
        if duration_ms and duration_ms > 0:
            dev.ramp = (self.now_ms, self.now_ms + duration_ms, dev.target, value)
        else:
            dev.ramp = None
            dev.target = value
        if self.servo_model == "instant" and dev.ramp is None:
            dev.position = value

    def set_clock(self, now_ms: float) -> None:
        """Advance the server clock without moving the servos (they move only in `step`, once a cycle).

        The clock runs in whole milliseconds, like the stamps of the output lines: the servos then move by exactly
        the time the stamps show (a fractional clock made a short cycle under load look up to 1 ms too short).
        """
        self.now_ms = max(self.now_ms, float(math.floor(now_ms)))

    def step(self, now_ms: float) -> None:
        """One server cycle: advance the servos to server time `now_ms`."""
        self.set_clock(now_ms)
        dt = max(0.0, self.now_ms - self._stepped_ms) / 1000.0
        self._stepped_ms = self.now_ms
        now_ms = self.now_ms
        for d in self.joints:
            if d.ramp is not None:
                t0, t1, a, b = d.ramp
                frac = 1.0 if now_ms >= t1 else (now_ms - t0) / (t1 - t0)
                d.target = a + (b - a) * frac
                if frac >= 1.0:
                    d.ramp = None
            if d.load < 0.5:
                continue
            if self.servo_model == "instant":
                d.position = d.target
                continue
            max_step = d.max_speed_deg_s * dt
            err = d.target - d.position
            d.position = d.target if abs(err) <= max_step else d.position + math.copysign(max_step, err)
        if self.body is not None:
            self.body.update(self.devices, now_ms)


def world_from_config(profile, cfg: dict, servo_model: str | None = None) -> World:
    """Devices: the profile's 12 leg joints (ranges, speed limit) plus the other joints and sensors of cfg."""
    devices: dict[str, Device] = {}
    for j in profile.joints:
        if j.urbi is None:
            continue
        devices[j.urbi.device] = Device(j.urbi.device, True, tuple(j.urbi.range_deg),
                                        math.degrees(j.max_velocity))
    for name, spec in (cfg.get("other_joints") or {}).items():
        lo, hi = spec["range_deg"]
        start = min(max(0.0, lo), hi)
        devices[name] = Device(name, True, (float(lo), float(hi)), math.degrees(float(spec["max_velocity"])),
                               position=start, target=start)
    sensor_map = _sensor_map(cfg.get("profile", "aibo_ers7"))
    for name, value in (cfg.get("sensors") or {}).items():
        if sensor_map.is_sensor(name) or name in devices:
            raise ValueError(f"sensors.{name} in the mock's config: {name} is simulated (mock.body) or a joint; "
                             f"expected only constant sensors such as distanceNear")
        devices[name] = Device(name, False, (-math.inf, math.inf), position=float(value), target=float(value))
    for name in sensor_map.accel_devices:
        devices[name] = Device(name, False, sensor_map.accel_range)
    for name in sensor_map.paws:
        devices[name] = Device(name, False, sensor_map.paw_range)
    for d in devices.values():
        if d.settable:
            d.gains = dict(cfg.get("default_gains") or d.gains)
    body = BodySensors(profile, sensor_map, cfg.get("body") or {})
    body.update(devices, 0.0)
    return World(devices, float(cfg["cycle_ms"]), servo_model or cfg.get("servo_model", "rate_limited"), body)


@functools.lru_cache(maxsize=8)
def _sensor_map(profile: str) -> SensorMap:
    """The profile's sensors, read once per process and profile (SensorMap is immutable)."""
    return load_sensor_map(profile)
