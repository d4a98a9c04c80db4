"""Typed, validated view of config/cpg_network.yaml (integration, body network, AIBO network, transitions)."""
from __future__ import annotations

import math
import os
from dataclasses import dataclass
from typing import Any, Mapping

from .config import load_yaml
from .errors import CpgConfigError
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


def _num(where: str, value: Any, *, minimum: float = -math.inf, strict: bool = False) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise CpgConfigError(where, value, "a finite number")
    if value < minimum or (strict and value == minimum):
        raise CpgConfigError(where, value, f"a number {'>' if strict else '>='} {minimum}")
    return float(value)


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
    amplitude_rate_per_s: float = 2.0


def network_config_from_dict(data: Mapping[str, Any]) -> NetworkConfig:
    integ = _section(data, "integration", ("method", "max_step_s", "max_dt_s"))
    method = get_method(integ["method"]).name
    max_step = _num("integration.max_step_s", integ["max_step_s"], minimum=0.0, strict=True)
    max_dt = _num("integration.max_dt_s", integ["max_dt_s"], minimum=max_step)
    b = _section(data, "body_network", ("omega", "amplitude", "coupling", "mu", "damping"))
    body = BodyNetworkSpec(
        _num("body_network.omega", b["omega"]),
        _num("body_network.amplitude", b["amplitude"], minimum=0.0),
        _num("body_network.coupling", b["coupling"], minimum=0.0),
        _num("body_network.mu", b["mu"], minimum=0.0, strict=True),
        _num("body_network.damping", b["damping"], minimum=0.0))
    a = _section(data, "aibo_network", ("amplitude_ref", "mu", "damping", "body_coupling", "leg_coupling",
                                        "leg_coupling_direction"))
    if a["leg_coupling_direction"] not in LEG_COUPLING_DIRECTIONS:
        raise CpgConfigError("aibo_network.leg_coupling_direction", a["leg_coupling_direction"],
                             f"one of {list(LEG_COUPLING_DIRECTIONS)}")
    aibo = AiboNetworkSpec(
        _num("aibo_network.amplitude_ref", a["amplitude_ref"], minimum=0.0, strict=True),
        _num("aibo_network.mu", a["mu"], minimum=0.0, strict=True),
        _num("aibo_network.damping", a["damping"], minimum=0.0),
        _num("aibo_network.body_coupling", a["body_coupling"], minimum=0.0, strict=True),
        _num("aibo_network.leg_coupling", a["leg_coupling"], minimum=0.0, strict=True),
        str(a["leg_coupling_direction"]))
    transition = TransitionSettings.from_dict(data.get("transition"))
    cmd = _section(data, "commands", ("frequency_rate_hz_per_s",), {"amplitude_rate_per_s": 2.0})
    rate = _num("commands.frequency_rate_hz_per_s", cmd["frequency_rate_hz_per_s"], minimum=0.0, strict=True)
    amplitude_rate = _num("commands.amplitude_rate_per_s", cmd["amplitude_rate_per_s"], minimum=0.0, strict=True)
    return NetworkConfig(method, max_step, max_dt, body, aibo, transition, rate, amplitude_rate)


def load_network_config(name_or_path: str | os.PathLike | NetworkConfig = "cpg_network.yaml") -> NetworkConfig:
    """Load and validate config/cpg_network.yaml (or another file in its schema)."""
    if isinstance(name_or_path, NetworkConfig):
        return name_or_path
    return network_config_from_dict(load_yaml(name_or_path))
