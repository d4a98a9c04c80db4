"""Test-side tools for cpg_node: record its JointState streams, read/write its parameters, analyse gaits.

`JointStream` records every message of a JointState topic (receive time, header stamp, positions,
velocities) from a `Probe`; `ParamClient` talks to a node's real parameter services
(rcl_interfaces Get/SetParameters); `j1_lags` fits the J1 joints' sinusoids and returns each leg's lag.
"""
from __future__ import annotations

import time
from dataclasses import dataclass
from typing import Any, Optional, Sequence

import numpy as np
from rcl_interfaces.msg import Parameter as ParameterMsg
from rcl_interfaces.msg import ParameterType, ParameterValue
from rcl_interfaces.srv import DescribeParameters, GetParameters, SetParameters
from rclpy.qos import QoSProfile, ReliabilityPolicy
from sensor_msgs.msg import JointState

from .rosgraph import Probe


@dataclass
class Samples:
    """Recorded messages as arrays: recv (monotonic s), stamp (s), position/velocity (n, joints)."""
    names: tuple[str, ...]
    recv: np.ndarray
    stamp: np.ndarray
    position: np.ndarray
    velocity: np.ndarray
    effort: np.ndarray

    def __len__(self) -> int:
        return len(self.stamp)

    def column(self, name: str) -> np.ndarray:
        return self.position[:, self.names.index(name)]


class JointStream:
    """Records a JointState topic seen from the probe (reliable, deep queue so nothing is lost to the test)."""

    def __init__(self, probe: Probe, topic: str, depth: int = 1000) -> None:
        self.probe = probe
        self.topic = topic
        self._rows: list[tuple] = []
        self.names: tuple[str, ...] = ()
        qos = QoSProfile(depth=depth, reliability=ReliabilityPolicy.RELIABLE)
        self.sub = probe.node.create_subscription(JointState, topic, self._on_msg, qos)

    def _on_msg(self, msg: JointState) -> None:
        self.names = tuple(msg.name)
        self._rows.append((time.monotonic(), msg.header.stamp.sec + msg.header.stamp.nanosec * 1e-9,
                           tuple(msg.position), tuple(msg.velocity), tuple(msg.effort)))

    @property
    def count(self) -> int:
        return len(self._rows)

    def clear(self) -> None:
        self._rows = []

    def wait_for(self, count: int, timeout: float) -> Samples:
        """Spin until `count` messages arrived since the last clear(); return them."""
        self.probe.spin_until(lambda: len(self._rows) >= count, timeout, f"{count} messages on {self.topic}")
        return self.samples()

    def collect(self, count: int, timeout: float) -> Samples:
        """Clear, then record `count` fresh messages."""
        self.clear()
        return self.wait_for(count, timeout)

    def samples(self) -> Samples:
        rows = list(self._rows)

        def arr(k: int) -> np.ndarray:
            width = max((len(r[k]) for r in rows), default=0)
            return np.array([r[k] if len(r[k]) == width else (np.nan,) * width for r in rows], dtype=float)
        return Samples(self.names, np.array([r[0] for r in rows]), np.array([r[1] for r in rows]),
                       arr(2), arr(3), arr(4))

    def destroy(self) -> None:
        self.probe.node.destroy_subscription(self.sub)


def _to_value(value: Any) -> ParameterValue:
    if isinstance(value, bool):
        return ParameterValue(type=ParameterType.PARAMETER_BOOL, bool_value=value)
    if isinstance(value, int):
        return ParameterValue(type=ParameterType.PARAMETER_INTEGER, integer_value=value)
    if isinstance(value, float):
        return ParameterValue(type=ParameterType.PARAMETER_DOUBLE, double_value=value)
    if isinstance(value, str):
        return ParameterValue(type=ParameterType.PARAMETER_STRING, string_value=value)
    raise TypeError(f"unsupported parameter value {value!r}")


def from_value(v: ParameterValue) -> Any:
    """A ParameterValue as a Python value, with its type kept visible (int vs float)."""
    return {
        ParameterType.PARAMETER_NOT_SET: lambda: None,
        ParameterType.PARAMETER_BOOL: lambda: v.bool_value,
        ParameterType.PARAMETER_INTEGER: lambda: v.integer_value,
        ParameterType.PARAMETER_DOUBLE: lambda: v.double_value,
        ParameterType.PARAMETER_STRING: lambda: v.string_value,
        ParameterType.PARAMETER_DOUBLE_ARRAY: lambda: list(v.double_array_value),
        ParameterType.PARAMETER_INTEGER_ARRAY: lambda: list(v.integer_array_value),
        ParameterType.PARAMETER_STRING_ARRAY: lambda: list(v.string_array_value),
    }[v.type]()


class ParamClient:
    """`ros2 param get/set` over the node's real parameter services."""

    def __init__(self, probe: Probe, node_fqn: str) -> None:
        self.probe = probe
        self.get_client = probe.node.create_client(GetParameters, f"{node_fqn}/get_parameters")
        self.set_client = probe.node.create_client(SetParameters, f"{node_fqn}/set_parameters")
        self.describe_client = probe.node.create_client(DescribeParameters, f"{node_fqn}/describe_parameters")

    def get(self, name: str) -> Any:
        resp = self.probe.call(self.get_client, GetParameters.Request(names=[name]), timeout=20.0, resend_after=3.0)
        return from_value(resp.values[0])

    def describe(self, name: str):
        """The ParameterDescriptor (`ros2 param describe`)."""
        return self.probe.call(self.describe_client, DescribeParameters.Request(names=[name]), timeout=20.0,
                               resend_after=3.0).descriptors[0]

    def set(self, name: str, value: Any):
        """Returns the SetParametersResult (successful, reason)."""
        req = SetParameters.Request(parameters=[ParameterMsg(name=name, value=_to_value(value))])
        return self.probe.call(self.set_client, req).results[0]


def fit_phase(t: np.ndarray, x: np.ndarray, frequency_hz: float) -> tuple[float, float, float]:
    """Least-squares fit x = offset + A sin(w t + phi); returns (offset, A, phi)."""
    w = 2.0 * np.pi * frequency_hz
    basis = np.column_stack([np.ones_like(t), np.sin(w * t), np.cos(w * t)])
    (offset, b, c), *_ = np.linalg.lstsq(basis, x, rcond=None)
    return float(offset), float(np.hypot(b, c)), float(np.arctan2(c, b))


def j1_lags(samples: Samples, j1_names: dict[str, str], polarity: dict[str, float],
            frequency_hz: float) -> dict[str, float]:
    """Lag of each leg's J1 oscillation behind LF's, in cycles [0, 1), with the mapping polarity undone."""
    t = samples.stamp - samples.stamp[0]
    phases = {}
    for leg, name in j1_names.items():
        _, _, phi = fit_phase(t, samples.column(name), frequency_hz)
        phases[leg] = phi + (np.pi if polarity[leg] < 0 else 0.0)
    return {leg: float(((phases["LF"] - phi) / (2 * np.pi)) % 1.0) for leg, phi in phases.items()}


def cyclic_error(a: float, b: float) -> float:
    """Distance between two lags on the unit circle of cycles."""
    d = (a - b) % 1.0
    return min(d, 1.0 - d)


def footfall_order(lags: dict[str, float]) -> list[str]:
    return sorted(lags, key=lambda leg: lags[leg])


def leg_polarity(mapping: dict, gait: str, legs: Sequence[str], role: str = "j1") -> dict[str, float]:
    """The mapping's polarity per leg for `role`; later layers win: joints < legs < gaits.<g>.joints < .legs."""
    def joint_field(section: Optional[dict]) -> Optional[float]:
        v = ((section or {}).get("joints") or {}).get(role, {}).get("polarity")
        return None if v is None else float(v)

    def leg_field(section: Optional[dict], leg: str) -> Optional[float]:
        v = (((section or {}).get("legs") or {}).get(leg) or {}).get(role, {}).get("polarity")
        return None if v is None else float(v)
    gait_section = (mapping.get("gaits") or {}).get(gait)
    out = {}
    for leg in legs:
        layers = (leg_field(gait_section, leg), joint_field(gait_section), leg_field(mapping, leg),
                  joint_field(mapping))
        out[leg] = next((v for v in layers if v is not None), 1.0)
    return out
