"""The two error kinds of the URBI layer (as in h11): our own misuse versus the robot's bad output."""
from __future__ import annotations


class UrbiError(Exception):
    """Base class of the URBI protocol layer's errors."""


class LocalProtocolError(UrbiError, ValueError):
    """The local side asked for something the protocol layer refuses (unknown joint, non-finite value,
    feeding data after end of input, an invalid tag). Nothing was sent; fix the caller."""


class RemoteProtocolError(UrbiError):
    """The server sent bytes that are not valid URBI 1 output (garbage, overlong or non-UTF-8 line,
    truncated BIN payload). The parser reports these as `MalformedLine` events; `.as_error()` gives this type."""
