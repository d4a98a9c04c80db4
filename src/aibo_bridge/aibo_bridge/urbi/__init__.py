"""URBI 1 protocol, sans-I/O: bytes in, typed events out (parser); joint targets in, URBI text out (encoder).

Nothing here opens a socket or imports ROS; the bridge node's transport and the mock server own the sockets.
"""
from .encoder import DeviceMap, UrbiEncoder
from .errors import LocalProtocolError, RemoteProtocolError, UrbiError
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
from .parser import MAX_BINARY_BYTES, MAX_LINE_BYTES, UrbiParser

__all__ = [
    "UrbiEncoder", "DeviceMap", "LocalProtocolError", "RemoteProtocolError", "UrbiError",
    "NEED_DATA", "END_OF_INPUT", "Event", "NumberEvent", "StringEvent", "ListEvent", "SystemEvent", "ServerError",
    "BinaryEvent", "MalformedLine", "UrbiParser", "MAX_LINE_BYTES", "MAX_BINARY_BYTES",
]
