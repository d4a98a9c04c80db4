"""Checks for the commands a user sends (topics, services, parameters): one reason text for every channel.

Pure functions, no ROS: each returns the accepted value or raises `CpgConfigError` naming the value and what is
allowed, so a topic command, `ros2 param set` and /diagnostics all report the same sentence.
"""
from __future__ import annotations

import re
import struct
from typing import Any, Optional, Sequence

from cpg_core import CpgConfigError, finite
from cpg_core.auto_gait import AUTO
from cpg_core.steering import Steering

# CDR encapsulation ids of a serialized message (big/little endian, XCDR1 and XCDR2 plain): byte order of lengths
_CDR_BYTE_ORDER = {0: ">", 1: "<", 6: ">", 7: "<"}
_CONTROL_CHARACTER = re.compile(r"[\x00-\x1f\x7f]")


def check_number(name: str, value: Any, allowed: tuple[float, float], unit: str = "") -> float:
    """A finite real number inside the inclusive range ``allowed``."""
    return finite(name, value, *allowed, unit=unit)


def check_gait(value: Any, allowed: Sequence[str]) -> str:
    """One of the gait names of the gait table (exact, case-sensitive, no control characters)."""
    if isinstance(value, str) and _CONTROL_CHARACTER.search(value):
        raise CpgConfigError("gait", value, f"a gait name without control characters (NUL, newline...): "
                                            f"one of {list(allowed)}")
    if not isinstance(value, str) or value not in allowed:
        raise CpgConfigError("gait", value, f"one of {list(allowed)}")
    return value


def gait_choices(names: Sequence[str], steering: Steering) -> list[str]:
    """What a gait command may be: the gait table's names, and ``auto`` where it can work (an auto_gait section
    in the steering file and speed maps for its gaits)."""
    return list(names) + ([AUTO] if steering.auto is not None else [])


def check_gait_command(value: Any, names: Sequence[str], steering: Steering) -> str:
    """A gait name, or ``auto`` where it can work (else refused with the reason it cannot)."""
    if value == AUTO and steering.auto is None:
        raise CpgConfigError("gait", AUTO, steering.auto_reason)
    return check_gait(value, gait_choices(names, steering))


def cdr_string(serialized: bytes) -> Optional[str]:
    """The text of a serialized std_msgs/String exactly as it was on the wire, NUL and all; None if the
    encapsulation is not plain CDR. (rclpy's own conversion ends a string at its first NUL: 'walk\\0trot'
    would arrive as 'walk'.) Bytes that are not UTF-8 become U+FFFD."""
    if len(serialized) < 8:
        return None
    order = _CDR_BYTE_ORDER.get(serialized[1]) if serialized[0] == 0 else None
    if order is None:
        return None
    (length,) = struct.unpack_from(order + "I", serialized, 4)
    data = serialized[8:8 + length]
    if data.endswith(b"\0"):
        data = data[:-1]                     # the terminator CDR counts in the length
    return data.decode("utf-8", errors="replace")
