"""The one error type of cpg_core: a bad parameter, named with its value and what is allowed."""
from __future__ import annotations

from typing import Any


class CpgConfigError(ValueError):
    """A parameter, command or config value was rejected.

    The message always names the parameter, the offending value and what is allowed, e.g.
    ``frequency_hz = nan is not allowed: expected a finite number in [0.1, 5.0]``.
    """

    def __init__(self, parameter: str, value: Any, allowed: str) -> None:
        self.parameter = parameter
        self.value = value
        self.allowed = allowed
        super().__init__(f"{parameter} = {value!r} is not allowed: expected {allowed}")
