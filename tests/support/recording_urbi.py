"""A hostile-peer URBI server for fault injection: real TCP on 127.0.0.1, records every byte each client sends.

It speaks just enough URBI 1 for the bridge to go through its connect sequence (banner lines, then the ident
line) and can then misbehave on purpose (`mode`):
  - "keepalive": stream one number line every 50 ms (the bridge sees a live robot) and read everything;
  - "close_after_motors_on": close a connection as soon as `motors on;` arrived on it (a link that drops);
  - "banner_then_close": send the banner and ident, then close at once, on every connection;
  - "silent": accept and never send anything (no banner);
  - "never_read": send the banner, keep streaming, never read (the bridge's writes block once buffers fill).
"""
from __future__ import annotations

import select
import socket
import threading
import time
from dataclasses import dataclass, field

BANNER = (b"[00000001:start] *** URBI Kernel version 1.0 (recording test server)\n"
          b"[00000002:ident] *** ID: U1\n")
KEEPALIVE = b"[00000010:notag] 0.000000\n"


@dataclass
class Connection:
    received: bytearray = field(default_factory=bytearray)
    opened_at: float = 0.0
    closed: bool = False


class RecordingUrbiServer:
    def __init__(self, mode: str = "keepalive", port: int = 0) -> None:
        self.mode = mode
        self._listener = socket.create_server(("127.0.0.1", port))
        self.port = self._listener.getsockname()[1]
        self.connections: list[Connection] = []
        self._socks: dict[socket.socket, Connection] = {}
        self._lock = threading.Lock()
        self.motors_on_seen = threading.Event()
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._run, daemon=True)

    # -- what a test asks ---------------------------------------------------------------------------------
    def wire(self) -> bytes:
        """Everything every client sent, connections in the order they were opened."""
        with self._lock:
            return b"".join(bytes(c.received) for c in self.connections)

    def connection_count(self) -> int:
        with self._lock:
            return len(self.connections)

    def motors_left_on(self) -> bool:
        """True if the last `motors on;` on the wire has no `motors off;` after it."""
        w = self.wire()
        return w.rfind(b"motors on;") > w.rfind(b"motors off;")

    # -- server -------------------------------------------------------------------------------------------
    def __enter__(self) -> "RecordingUrbiServer":
        self._thread.start()
        return self

    def __exit__(self, *exc) -> None:
        self._stop.set()
        self._thread.join(5)
        for s in list(self._socks):
            s.close()
        self._listener.close()

    def _close(self, s: socket.socket) -> None:
        with self._lock:
            self._socks.pop(s).closed = True
        s.close()

    def _run(self) -> None:
        next_keepalive = time.monotonic()
        while not self._stop.is_set():
            readable = [self._listener] + ([] if self.mode == "never_read" else list(self._socks))
            ready, _, _ = select.select(readable, [], [], 0.02)
            for s in ready:
                if s is self._listener:
                    client, _ = s.accept()
                    conn = Connection(opened_at=time.monotonic())
                    with self._lock:
                        self.connections.append(conn)
                        self._socks[client] = conn
                    if self.mode != "silent":
                        client.sendall(BANNER)
                    if self.mode == "banner_then_close":
                        self._close(client)
                    continue
                try:
                    data = s.recv(65536)
                except OSError:
                    data = b""
                if not data:
                    self._close(s)
                    continue
                conn = self._socks[s]
                with self._lock:
                    conn.received += data
                if b"motors on;" in conn.received:
                    self.motors_on_seen.set()
                    if self.mode == "close_after_motors_on" and b"motors off;" not in conn.received:
                        self._close(s)
            now = time.monotonic()
            if self.mode in ("keepalive", "never_read") and now >= next_keepalive:
                next_keepalive = now + 0.05
                for s in list(self._socks):
                    try:
                        s.setblocking(False)
                        s.send(KEEPALIVE)
                    except OSError:
                        pass
                    finally:
                        s.setblocking(True)
