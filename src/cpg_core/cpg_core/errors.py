"""The one error type of cpg_core (a bad parameter, named with its value and what is allowed) and `quote`, the
one way every node echoes a rejected value: a short prefix, never the whole of a hostile 1 MB string."""
from __future__ import annotations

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
