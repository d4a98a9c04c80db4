"""The latest streamed sensor values of the robot (accelerometer, paw switches), thread-safe, no ROS, no sockets.

The link thread `offer`s every parsed line; lines tagged with a sensor device are taken here: a valid value is
stored, a bad one (not a number, NaN, out of range) is counted, its reason kept, and never stored. The node then
`take`s complete samples: an accelerometer sample once every axis got a new valid value since the last sample,
a contact sample once every paw did, so a rejected value is never published, not even as a stale repeat.
"""
from __future__ import annotations

import threading
from typing import Optional

from .urbi import BinaryEvent, ListEvent, MalformedLine, NumberEvent, StringEvent
from .urbi.sensors import SensorMap, SensorValueError

_VALUE_LINES = (NumberEvent, MalformedLine, StringEvent, ListEvent, BinaryEvent)


class SensorReadback:
    def __init__(self, sensors: SensorMap) -> None:
        self.sensors = sensors
        self._lock = threading.Lock()
        self._values: dict[str, float] = {}
        self._fresh: set[str] = set()
        self.accepted = 0
        self.rejected = 0
        self.last_rejection = ""

    def offer(self, ev) -> Optional[str]:
        """Take a parsed line if it is a sensor's value line. Returns None if the line is not one (the caller
        handles it), "" if its value was stored, or the reason it was rejected."""
        tag = getattr(ev, "tag", None)
        if not isinstance(ev, _VALUE_LINES) or tag is None or not self.sensors.is_sensor(tag):
            return None             # robot errors and system messages stay the link's
        try:
            if isinstance(ev, MalformedLine):
                raise SensorValueError(f"{tag} sent {ev.raw!r}: {ev.reason}")
            if not isinstance(ev, NumberEvent):
                raise SensorValueError(f"{tag} sent a {type(ev).__name__}: expected a number")
            value = self.sensors.check(tag, ev.value)
        except SensorValueError as exc:
            with self._lock:
                self.rejected += 1
                self.last_rejection = str(exc)
            return str(exc)
        with self._lock:
            self._values[tag] = value
            self._fresh.add(tag)
            self.accepted += 1
        return ""

    def _take(self, devices: tuple[str, ...]) -> Optional[dict[str, float]]:
        with self._lock:
            if not self._fresh.issuperset(devices):
                return None
            self._fresh.difference_update(devices)
            return {d: self._values[d] for d in devices}

    def take_acceleration(self) -> Optional[tuple[float, float, float]]:
        """Trunk-frame specific force (m/s^2, REP 103) if every axis has a new valid value, else None."""
        values = self._take(self.sensors.accel_devices)
        return None if values is None else self.sensors.acceleration(values)

    def take_contacts(self) -> Optional[tuple[bool, ...]]:
        """Paw pressed per leg (profile leg order) if every paw has a new valid value, else None."""
        values = self._take(self.sensors.paws)
        return None if values is None else tuple(self.sensors.pressed(values[d]) for d in self.sensors.paws)
