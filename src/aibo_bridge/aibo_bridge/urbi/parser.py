"""Incremental parser of URBI 1 server output: bytes in (any chunking), typed events out.

Contract (h11 style): `receive_data(chunk)` buffers bytes (``b""`` = end of input); `next_event()` returns an
event, `NEED_DATA` (feed more) or `END_OF_INPUT` (closed and drained). It never raises on server bytes: garbage,
lines longer than `max_line_bytes`, non-UTF-8 bytes and truncated BIN payloads become `MalformedLine` events and
parsing resumes after the next newline. Only local misuse (feeding after end of input) raises
`LocalProtocolError`. The events do not depend on how the bytes were split across reads.
"""
from __future__ import annotations

import re
from typing import Union

from .errors import LocalProtocolError
from .events import (
    END_OF_INPUT,
    NEED_DATA,
    BinaryEvent,
    Event,
    ListEvent,
    MalformedLine,
    NumberEvent,
    ServerError,
    StringEvent,
    SystemEvent,
)

MAX_LINE_BYTES = 16 * 1024        # longest accepted line, newline excluded (a robot line is < 200 bytes)
MAX_BINARY_BYTES = 16 * 1024 * 1024  # largest accepted BIN payload (an ERS-7 camera frame is ~ 100 KiB)
_PREVIEW = 80

_LINE = re.compile(r"\[(\d{1,10}):([A-Za-z0-9_]+)\] ?(.*)\Z", re.DOTALL)
_BIN = re.compile(r"BIN (\d{1,10})(?: (.*))?\Z", re.DOTALL)
# %lf accepts what C's strtod accepts; we take the finite decimal forms a URBI server prints.
_NUMBER = re.compile(r"[+-]?(\d+(\.\d*)?|\.\d+)([eE][+-]?\d+)?\Z")
# what C's printf("%f") prints for NaN and infinities: a number the robot cannot mean (never passed on)
_NON_FINITE = re.compile(r"[+-]?(nan|inf|infinity)(\(\w*\))?\Z", re.IGNORECASE)


class UrbiParser:
    """Turns the byte stream of one URBI 1 connection into events. One instance per connection."""

    def __init__(self, max_line_bytes: int = MAX_LINE_BYTES, max_binary_bytes: int = MAX_BINARY_BYTES) -> None:
        if max_line_bytes < 16:
            raise LocalProtocolError(f"max_line_bytes = {max_line_bytes!r}: expected >= 16")
        self.max_line_bytes = max_line_bytes
        self.max_binary_bytes = max_binary_bytes
        self._buf = bytearray()
        self._scan_from = 0          # bytes already searched for a newline
        self._skipping = False       # inside an overlong line: drop bytes through the next newline
        self._binary: tuple[int, str, int, str] | None = None  # (n, header, time, tag) awaiting payload
        self._eof = False
        self._eof_reported = False

    # -- input ---------------------------------------------------------------------------------------------
    def receive_data(self, data: bytes) -> None:
        """Buffer bytes read from the socket; ``b""`` means the server closed the connection."""
        if self._eof:
            raise LocalProtocolError("receive_data() after end of input (b'') was already fed")
        if not isinstance(data, (bytes, bytearray, memoryview)):
            raise LocalProtocolError(f"receive_data({type(data).__name__}): expected bytes")
        if len(data) == 0:
            self._eof = True
        else:
            self._buf += data

    def feed(self, data: bytes) -> list:
        """Convenience: `receive_data(data)` then every event now available (without the sentinels)."""
        self.receive_data(data)
        out: list = []
        while True:
            ev = self.next_event()
            if ev is NEED_DATA or ev is END_OF_INPUT:
                return out
            out.append(ev)

    @property
    def buffered(self) -> int:
        """Bytes held waiting for the rest of a line or payload."""
        return len(self._buf)

    # -- output --------------------------------------------------------------------------------------------
    def next_event(self) -> Union[Event, MalformedLine, object]:
        while True:
            if self._binary is not None:
                return self._next_binary()
            if self._skipping:
                nl = self._buf.find(b"\n")
                if nl < 0:
                    self._buf.clear()
                    self._scan_from = 0
                    return self._at_end(None)
                del self._buf[:nl + 1]
                self._skipping = False
                continue
            nl = self._buf.find(b"\n", self._scan_from)
            if nl < 0:
                if len(self._buf) > self.max_line_bytes:
                    preview = bytes(self._buf[:_PREVIEW])
                    self._skipping = True
                    return MalformedLine(f"line longer than {self.max_line_bytes} bytes", preview)
                self._scan_from = len(self._buf)
                return self._at_end(self._buf)
            line = bytes(self._buf[:nl])
            del self._buf[:nl + 1]
            self._scan_from = 0
            if len(line) > self.max_line_bytes:
                return MalformedLine(f"line longer than {self.max_line_bytes} bytes", line[:_PREVIEW])
            return self._parse_line(line)

    def _at_end(self, pending) -> object:
        if not self._eof:
            return NEED_DATA
        if pending and not self._eof_reported:
            self._eof_reported = True
            raw = bytes(pending[:_PREVIEW])
            pending.clear()
            return MalformedLine("connection closed in the middle of a line", raw)
        return END_OF_INPUT

    def _next_binary(self):
        n, header, time_ms, tag = self._binary
        if len(self._buf) >= n:
            payload = bytes(self._buf[:n])
            del self._buf[:n]
            self._binary = None
            return BinaryEvent(time_ms, tag, header, payload)
        if self._eof:
            got = len(self._buf)
            self._buf.clear()
            self._binary = None
            return MalformedLine(f"truncated BIN payload: got {got} of {n} bytes before end of input",
                                 f"BIN {n} {header}".encode())
        return NEED_DATA

    def _parse_line(self, raw: bytes):
        if raw.endswith(b"\r"):
            raw = raw[:-1]
        try:
            text = raw.decode("utf-8")
        except UnicodeDecodeError:
            return MalformedLine("line is not valid UTF-8", raw[:_PREVIEW])
        m = _LINE.match(text)
        if not m:
            return MalformedLine("not a URBI 1 line '[%08d:tag] body'", raw[:_PREVIEW])
        time_ms, tag, body = int(m.group(1)), m.group(2), m.group(3)
        event = self._parse_body(raw, time_ms, tag, body)
        if isinstance(event, MalformedLine):     # the prefix was valid: say whose line it was
            return MalformedLine(event.reason, event.raw, tag)
        return event

    def _parse_body(self, raw: bytes, time_ms: int, tag: str, body: str):
        first = body[:1]
        if first == "*":
            return SystemEvent(time_ms, tag, body.lstrip("*").lstrip(" "))
        if first == "!":
            return ServerError(time_ms, tag, body.lstrip("!").lstrip(" "))
        if first == '"':
            s = _unquote(body)
            return StringEvent(time_ms, tag, s) if s is not None else \
                MalformedLine("unterminated string", raw[:_PREVIEW])
        if first == "[":
            items = _parse_list(body)
            return ListEvent(time_ms, tag, items) if items is not None else \
                MalformedLine("malformed list", raw[:_PREVIEW])
        if body.startswith("BIN"):
            b = _BIN.match(body)
            if not b:
                return MalformedLine("malformed BIN header", raw[:_PREVIEW])
            n = int(b.group(1))
            if n > self.max_binary_bytes:
                return MalformedLine(f"BIN payload of {n} bytes exceeds {self.max_binary_bytes}", raw[:_PREVIEW])
            self._binary = (n, b.group(2) or "", time_ms, tag)
            return self._next_binary()
        number = body.strip()
        if _NUMBER.match(number):
            value = float(number)
            if value == float("inf") or value == float("-inf"):
                return MalformedLine("number out of range", raw[:_PREVIEW])
            return NumberEvent(time_ms, tag, value)
        if _NON_FINITE.match(number):
            return MalformedLine(f"non-finite number {number!r}", raw[:_PREVIEW])
        return MalformedLine("body is neither number, string, list, system, error nor BIN", raw[:_PREVIEW])


def _unquote(body: str) -> str | None:
    out, i = [], 1
    while i < len(body):
        c = body[i]
        if c == "\\" and i + 1 < len(body):
            out.append({"n": "\n", "t": "\t"}.get(body[i + 1], body[i + 1]))
            i += 2
            continue
        if c == '"':
            return "".join(out)
        out.append(c)
        i += 1
    return None


def _parse_list(body: str) -> tuple | None:
    body = body.strip()
    if not body.endswith("]"):
        return None
    inner = body[1:-1].strip()
    if not inner:
        return ()
    items: list = []
    for part in inner.split(","):
        part = part.strip()
        if _NUMBER.match(part):
            value = float(part)
            if value in (float("inf"), float("-inf")):
                return None
            items.append(value)
        elif len(part) >= 2 and part[0] == '"' and part[-1] == '"':
            items.append(part[1:-1])
        else:
            return None
    return tuple(items)
