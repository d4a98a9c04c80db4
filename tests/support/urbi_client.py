"""A blocking test-side URBI 1 client over real TCP: send text, wait (with a deadline) for parsed events."""
from __future__ import annotations

import select
import socket
import time
from typing import Callable

from aibo_bridge.urbi import SystemEvent, UrbiParser


class UrbiTestClient:
    def __init__(self, port: int, host: str = "127.0.0.1", timeout: float = 5.0) -> None:
        self.sock = socket.create_connection((host, port), timeout=timeout)
        self.parser = UrbiParser()
        self.events: list = []
        self.raw = bytearray()
        self.closed = False
        try:
            self.banner = self.wait_for(lambda e: isinstance(e, SystemEvent) and e.ident, timeout, "ident line")
        except BaseException:   # no banner: close the socket instead of leaking it into the next test
            self.sock.close()
            raise
        self.ident = self.banner.ident

    def send(self, text: str | bytes) -> None:
        self.sock.sendall(text.encode() if isinstance(text, str) else text)

    def _pump(self, wait: float) -> None:
        ready, _, _ = select.select([self.sock], [], [], max(0.0, wait))
        if ready:
            data = self.sock.recv(65536)
            if not data:
                self.closed = True
                self.events += self.parser.feed(b"")
                return
            self.raw += data
            self.events += self.parser.feed(data)

    def wait_for(self, predicate: Callable, timeout: float = 5.0, what: str = "event"):
        """Return (and consume) the first buffered or arriving event matching predicate."""
        deadline = time.monotonic() + timeout
        while True:
            for i, ev in enumerate(self.events):
                if predicate(ev):
                    del self.events[:i + 1]
                    return ev
            if self.closed:
                raise ConnectionError(f"server closed the connection while waiting for {what}; got {self.events}")
            remaining = deadline - time.monotonic()
            if remaining <= 0:
                raise TimeoutError(f"no {what} within {timeout} s; got {self.events[-10:]}")
            self._pump(min(remaining, 0.05))

    def ask(self, text: str, tag: str = "notag", timeout: float = 5.0):
        """Send a statement and return the next event with `tag`."""
        self.send(text)
        return self.wait_for(lambda e: getattr(e, "tag", None) == tag, timeout, f"reply tagged {tag}")

    def wait_closed(self, timeout: float = 5.0) -> None:
        deadline = time.monotonic() + timeout
        while not self.closed:
            if time.monotonic() > deadline:
                raise TimeoutError("server did not close the connection")
            try:
                self._pump(0.05)
            except OSError:
                self.closed = True

    def close(self) -> None:
        try:
            self.sock.close()
        except OSError:
            pass
