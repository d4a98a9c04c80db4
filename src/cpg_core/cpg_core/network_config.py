"""Typed, validated view of config/cpg_network.yaml (integration, body network, AIBO network, transitions)."""
from __future__ import annotations

import os
from dataclasses import dataclass
from typing import Any, Mapping

from .config import load_yaml
from .errors import CpgConfigError, finite, finite_range
from .integrators import get_method
from .transitions import TransitionSettings

LEG_COUPLING_DIRECTIONS = ("two_way", "one_way")


def _section(data: Mapping[str, Any], name: str, keys: tuple[str, ...],
             optional: Mapping[str, Any] | None = None) -> dict[str, Any]:
    """A section with exactly ``keys``, plus any of ``optional`` (filled in with its default when absent)."""
    optional = dict(optional or {})
    sec = data.get(name)
    if not isinstance(sec, Mapping):
        raise CpgConfigError(f"cpg_network.{name}", sec, f"a mapping with keys {list(keys)}")
    unknown = set(sec) - set(keys) - set(optional)
    missing = set(keys) - set(sec)
    if unknown or missing:
        extra = f" (optional: {list(optional)})" if optional else ""
        raise CpgConfigError(f"cpg_network.{name}", dict(sec), f"exactly the keys {list(keys)}{extra}")
    return {**optional, **sec}


@dataclass(frozen=True)
class BodyNetworkSpec:
    omega: float
    amplitude: float
    coupling: float
    mu: float
    damping: float


@dataclass(frozen=True)
class AiboNetworkSpec:
    amplitude_ref: float
    mu: float
    damping: float
    body_coupling: float
    leg_coupling: float
    leg_coupling_direction: str


@dataclass(frozen=True)
class NetworkConfig:
    method: str
    max_step_s: float
    max_dt_s: float
    body: BodyNetworkSpec
    aibo: AiboNetworkSpec
    transition: TransitionSettings
    frequency_rate_hz_per_s: float
    amplitude_rate_per_s: float
    frequency_range_hz: tuple[float, float]   # allowed frequency commands, Hz (inclusive)
    amplitude_range: tuple[float, float]      # allowed amplitude commands (inclusive)


def network_config_from_dict(data: Mapping[str, Any]) -> NetworkConfig:
    integ = _section(data, "integration", ("method", "max_step_s", "max_dt_s"))
    method = get_method(integ["method"]).name
    max_step = finite("integration.max_step_s", integ["max_step_s"], lo=0.0, lo_open=True)
    max_dt = finite("integration.max_dt_s", integ["max_dt_s"], lo=max_step)
    b = _section(data, "body_network", ("omega", "amplitude", "coupling", "mu", "damping"))
    body = BodyNetworkSpec(
        finite("body_network.omega", b["omega"]),
        finite("body_network.amplitude", b["amplitude"], lo=0.0),
        finite("body_network.coupling", b["coupling"], lo=0.0),
        finite("body_network.mu", b["mu"], lo=0.0, lo_open=True),
        finite("body_network.damping", b["damping"], lo=0.0))
    a = _section(data, "aibo_network", ("amplitude_ref", "mu", "damping", "body_coupling", "leg_coupling",
                                        "leg_coupling_direction"))
    if a["leg_coupling_direction"] not in LEG_COUPLING_DIRECTIONS:
        raise CpgConfigError("aibo_network.leg_coupling_direction", a["leg_coupling_direction"],
                             f"one of {list(LEG_COUPLING_DIRECTIONS)}")
    aibo = AiboNetworkSpec(
        finite("aibo_network.amplitude_ref", a["amplitude_ref"], lo=0.0, lo_open=True),
        finite("aibo_network.mu", a["mu"], lo=0.0, lo_open=True),
        finite("aibo_network.damping", a["damping"], lo=0.0),
        finite("aibo_network.body_coupling", a["body_coupling"], lo=0.0, lo_open=True),
        finite("aibo_network.leg_coupling", a["leg_coupling"], lo=0.0, lo_open=True),
        str(a["leg_coupling_direction"]))
    transition = TransitionSettings.from_dict(data.get("transition"))
    cmd = _section(data, "commands", ("frequency_rate_hz_per_s", "amplitude_rate_per_s", "frequency_range_hz",
                                      "amplitude_range"))
    rate = finite("commands.frequency_rate_hz_per_s", cmd["frequency_rate_hz_per_s"], lo=0.0, lo_open=True)
    amplitude_rate = finite("commands.amplitude_rate_per_s", cmd["amplitude_rate_per_s"], lo=0.0, lo_open=True)
    frequency_range = finite_range("commands.frequency_range_hz", cmd["frequency_range_hz"], 0.0, strict=True)
    amplitude_range = finite_range("commands.amplitude_range", cmd["amplitude_range"], 0.0)
    return NetworkConfig(method, max_step, max_dt, body, aibo, transition, rate, amplitude_rate, frequency_range,
                         amplitude_range)


def load_network_config(name_or_path: str | os.PathLike | NetworkConfig = "cpg_network.yaml") -> NetworkConfig:
    """Load and validate config/cpg_network.yaml (or another file in its schema)."""
    if isinstance(name_or_path, NetworkConfig):
        return name_or_path
    return network_config_from_dict(load_yaml(name_or_path))
