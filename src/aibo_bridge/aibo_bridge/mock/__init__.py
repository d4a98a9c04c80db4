"""The mock URBI 1 AIBO server's sans-I/O parts: the simulated robot (`world`), the statement language
(`language`) and one client connection (`session`). `aibo_bridge.mock_server` puts them on asyncio sockets."""
from .language import ParseError, Statement, parse_statement, split_statements
from .session import Session
from .world import Device, World, world_from_config

__all__ = ["ParseError", "Statement", "parse_statement", "split_statements", "Session", "Device", "World",
           "world_from_config"]
