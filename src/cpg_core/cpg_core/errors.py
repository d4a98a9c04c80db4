"""The one error type of cpg_core (a bad parameter, named with its value and what is allowed), `quote`, the
one way every node echoes a rejected value (a short prefix, never the whole of a hostile 1 MB string), and
`is_finite_real`, `finite`, `integer`, `finite_range`: the one check of a number from a file, a parameter or a
message."""
from __future__ import annotations

import math
import numbers
from typing import Any, Optional

QUOTE_MAX_CHARS = 60   # longest repr of a rejected value put into a log line, a reason or /diagnostics


def quote(value: Any, max_chars: int = QUOTE_MAX_CHARS) -> str:
    """``repr(value)``, or its first `max_chars` characters + ``…`` and the full length when it is longer.

    repr escapes control characters (NUL, newlines, terminal escapes), so a quoted value cannot forge log lines.
    Long sized values (str, bytes, list) are sliced before repr, so a 1 MB string costs no 1 MB repr."""
    if isinstance(value, (str, bytes, bytearray, list, tuple)) and len(value) > max_chars:
        head = repr(value[:max_chars])[:max_chars]
        unit = "characters" if isinstance(value, str) else "bytes" if not isinstance(value, (list, tuple)) \
            else "items"
        return f"{head}… ({len(value)} {unit})"
    text = repr(value)
    return text if len(text) <= max_chars else f"{text[:max_chars]}… ({len(text)} characters of repr)"


class CpgConfigError(ValueError):
    """A parameter, command or config value was rejected.

    The message always names the parameter, the offending value (quoted, see `quote`) and what is allowed, e.g.
    ``frequency_hz = nan is not allowed: expected a finite number in [0.1, 5.0]``.
    """

    def __init__(self, parameter: str, value: Any, allowed: str) -> None:
        self.parameter = parameter
        self.value = value
        self.allowed = allowed
        # the parameter's name comes from code or a file path, never from a peer: only the value is shortened
        super().__init__(f"{parameter} = {quote(value)} is not allowed: expected {allowed}")


def undeclared_parameter_reason(parameters: list, declared: list[str], settable: Optional[list[str]] = None) -> str:
    """The reason a node returns for ``ros2 param set`` of a parameter it does not have (rclpy's names none):
    the first of `parameters` (objects with a ``.name``) not in `declared`, and the settable ones (default all)."""
    name = next((p.name for p in parameters if p.name not in declared), "?")
    return (f"parameter {quote(name)} is not declared by this node: expected one of "
            f"{sorted(declared if settable is None else settable)}")


def _bounds_text(lo: float, hi: float, lo_open: bool, hi_open: bool) -> str:
    if lo == -math.inf and hi == math.inf:
        return ""
    if hi == math.inf:
        return f" {'>' if lo_open else '>='} {lo:g}"
    if lo == -math.inf:
        return f" {'<' if hi_open else '<='} {hi:g}"
    return f" in {'(' if lo_open else '['}{lo:g}, {hi:g}{')' if hi_open else ']'}"


def is_finite_real(value: Any) -> bool:
    """True for a finite real number: int, float or a numpy scalar, not a bool, not a string, not inf/nan (an int
    beyond the float range, 10**400, is not finite here either)."""
    if type(value) is float:       # the common case first: this check runs on every controller tick
        return math.isfinite(value)
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        return False
    try:
        return math.isfinite(value)
    except OverflowError:
        return False


def finite(where: str, value: Any, lo: float = -math.inf, hi: float = math.inf, allowed: str = "", *,
           lo_open: bool = False, hi_open: bool = False, unit: str = "") -> float:
    """`value` as a float if it is a finite real number (int, float or numpy scalar; not a bool, not a string)
    within [lo, hi] (an end excluded with `lo_open` / `hi_open`); else CpgConfigError naming `where`, the value
    and `allowed` (default: "a finite number in [lo, hi] unit", from the bounds)."""
    allowed = allowed or f"a finite number{_bounds_text(lo, hi, lo_open, hi_open)}" + (f" {unit}" if unit else "")
    if not is_finite_real(value):
        raise CpgConfigError(where, value, allowed)
    v = float(value)
    if v < lo or v > hi or (lo_open and v == lo) or (hi_open and v == hi):
        raise CpgConfigError(where, value, allowed)
    return v


def integer(where: str, value: Any, lo: float = -math.inf, hi: float = math.inf, allowed: str = "") -> int:
    """`value` as an int if it is an integer (int or numpy integer, not a bool) in [lo, hi]; else
    CpgConfigError naming `where`, the value and `allowed` (default: "an integer in [lo, hi]")."""
    allowed = allowed or f"an integer{_bounds_text(lo, hi, False, False)}"
    if isinstance(value, bool) or not isinstance(value, numbers.Integral) or not lo <= int(value) <= hi:
        raise CpgConfigError(where, value, allowed)
    return int(value)


def finite_range(where: str, value: Any, minimum: float = -math.inf, *, strict: bool = False) -> tuple[float, float]:
    """`value` as ``(low, high)`` if it is a pair (list or tuple) of finite real numbers with low < high and
    low >= `minimum` (> with `strict`); else CpgConfigError naming `where`, the whole pair and what is allowed."""
    floor = "" if minimum == -math.inf else f" and min {'>' if strict else '>='} {minimum:g}"
    allowed = f"[min, max], two finite numbers with min < max{floor}"
    try:   # any sequence of two (list, tuple, numpy array, a ROS double array); not a string or a mapping
        pair = [] if isinstance(value, (str, bytes, dict)) else list(value)
    except TypeError:
        pair = []
    if len(pair) != 2:
        raise CpgConfigError(where, value, allowed)
    try:
        lo, hi = (finite(where, v) for v in pair)
    except CpgConfigError:
        raise CpgConfigError(where, pair, allowed) from None
    if not minimum <= lo < hi or (strict and lo == minimum):
        raise CpgConfigError(where, pair, allowed)
    return lo, hi
