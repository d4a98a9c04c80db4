"""Typed events produced by `UrbiParser`, one per server line (or per BIN payload), as frozen dataclasses.

A URBI 1 server line is ``[%08d:tag] body``; liburbi classifies the body by its first character:
``"`` string, ``*`` system message, ``!`` error, ``[`` list, ``BIN n`` binary, otherwise a number (``%lf``).
"""
from __future__ import annotations

import re
from dataclasses import dataclass
from typing import Union

from .errors import RemoteProtocolError

TAG_PATTERN = re.compile(r"[A-Za-z0-9_]+\Z")


class _Sentinel:
    def __init__(self, name: str) -> None:
        self._name = name

    def __repr__(self) -> str:
        return self._name


NEED_DATA = _Sentinel("NEED_DATA")        # next_event(): no complete event buffered; feed more bytes
END_OF_INPUT = _Sentinel("END_OF_INPUT")  # next_event(): end of input was fed and everything was returned


@dataclass(frozen=True)
class Event:
    """A server line: server time in ms since the server started, and the tag (``notag`` if none was given)."""
    time_ms: int
    tag: str

    def __post_init__(self) -> None:
        if not isinstance(self.time_ms, int) or isinstance(self.time_ms, bool) or self.time_ms < 0:
            raise ValueError(f"time_ms = {self.time_ms!r}: expected a non-negative int")
        if not isinstance(self.tag, str) or not TAG_PATTERN.match(self.tag):
            raise ValueError(f"tag = {self.tag!r}: expected [A-Za-z0-9_]+")


@dataclass(frozen=True)
class NumberEvent(Event):
    """A numeric value, e.g. ``[00123456:notag] 10.000000``."""
    value: float

    def __post_init__(self) -> None:
        super().__post_init__()
        if not isinstance(self.value, float):
            raise ValueError(f"value = {self.value!r}: expected a float")


@dataclass(frozen=True)
class StringEvent(Event):
    """A string value, ``"..."``; `text` is the unquoted content."""
    text: str


@dataclass(frozen=True)
class ListEvent(Event):
    """A list value, ``[1.000000,2.000000]``; numeric items become floats, quoted items strings."""
    items: tuple[Union[float, str], ...]


@dataclass(frozen=True)
class SystemEvent(Event):
    """A system message, ``*** ...`` (banner, ident, pong); `text` is the body without the stars."""
    text: str

    @property
    def ident(self) -> str | None:
        """The connection id ``U<number>`` if this is the banner's ident line, else None."""
        m = re.match(r"ID: (U\d+)\s*\Z", self.text)
        return m.group(1) if self.tag == "ident" and m else None


@dataclass(frozen=True)
class ServerError(Event):
    """An error reported by the server, ``!!! ...`` (runtime errors: the command's tag; parse errors: ``error``)."""
    message: str


@dataclass(frozen=True)
class BinaryEvent(Event):
    """A ``BIN n header...`` line and the n raw bytes that followed it."""
    header: str
    payload: bytes


@dataclass(frozen=True)
class MalformedLine:
    """Bytes from the server that are not valid URBI 1 output (remote bad input). The parser resynchronises
    at the next newline. `raw` is a prefix of the offending bytes (at most 80). `tag` is the line's tag when its
    ``[time:tag]`` prefix was valid and only the body was not (e.g. ``[..:accelZ] nan``), else None."""
    reason: str
    raw: bytes
    tag: str | None = None

    def as_error(self) -> RemoteProtocolError:
        return RemoteProtocolError(f"{self.reason}: {self.raw!r}")


AnyEvent = Union[NumberEvent, StringEvent, ListEvent, SystemEvent, ServerError, BinaryEvent, MalformedLine]

