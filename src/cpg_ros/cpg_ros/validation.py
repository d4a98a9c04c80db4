"""Checks for the commands a user sends (topics, services, parameters): one reason text for every channel.

Pure functions, no ROS: each returns the accepted value or raises `CpgConfigError` naming the value and what is
allowed, so a topic command, `ros2 param set` and /diagnostics all report the same sentence.
"""
from __future__ import annotations

import math
from typing import Any, Sequence

from cpg_core import CpgConfigError


def check_range(name: str, value: Sequence[Any]) -> tuple[float, float]:
    """A ``[min, max]`` pair from the params file: finite numbers with min < max."""
    try:
        lo, hi = (float(v) for v in value)
    except (TypeError, ValueError):
        raise CpgConfigError(name, value, "[min, max], two numbers") from None
    if not (math.isfinite(lo) and math.isfinite(hi) and lo < hi):
        raise CpgConfigError(name, list(value), "[min, max] with finite min < max")
    return lo, hi


def check_number(name: str, value: Any, allowed: tuple[float, float], unit: str = "") -> float:
    """A finite real number inside the inclusive range ``allowed``."""
    lo, hi = allowed
    what = f"a finite number in [{lo:g}, {hi:g}]" + (f" {unit}" if unit else "")
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise CpgConfigError(name, value, what)
    if not math.isfinite(value) or not lo <= value <= hi:
        raise CpgConfigError(name, value, what)
    return float(value)


def check_gait(value: Any, allowed: Sequence[str]) -> str:
    """One of the gait names of the gait table (exact, case-sensitive)."""
    if not isinstance(value, str) or value not in allowed:
        raise CpgConfigError("gait", value, f"one of {list(allowed)}")
    return value
