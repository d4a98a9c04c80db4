"""A hostile-peer URBI server for fault injection: real TCP on 127.0.0.1, records every byte each client sends.

It speaks just enough URBI 1 for the bridge to go through its connect sequence (banner lines, then the ident
line) and can then misbehave on purpose (`mode`):
  - "keepalive": stream one number line every 50 ms (the bridge sees a live robot) and read everything;
  - "close_after_motors_on": close a connection as soon as `motors on;` arrived on it (a link that drops);
  - "banner_then_close": send the banner and ident, then close at once, on every connection;
  - "silent": accept and never send anything (no banner);
  - "never_read": send the banner, keep streaming, never read (the bridge's writes block once buffers fill;
    the receive buffer is made small so that happens within a second at a fast frame rate). `drain()` reads
    what the kernel still holds, so the test can judge the wire afterwards;
  - "garbage": send the banner, then stream garbage (no newline for 20 kB, binary, bad headers) and read all;
  - "readback": like keepalive, but the streamed line is a joint read-back (`legLF1`), as a robot's stream.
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
READBACK = b"[00000010:legLF1] 0.000000\n"
GARBAGE = (b"\xff\xfe\x00garbage\n", b"x" * 20000 + b"\n", b"[0000:bad header\n", b"[00000011:error] !!! nope\n")
SMALL_RCVBUF = 4096


@dataclass
class Connection:
    received: bytearray = field(default_factory=bytearray)
    opened_at: float = 0.0
    closed: bool = False


class RecordingUrbiServer:
    def __init__(self, mode: str = "keepalive", port: int = 0) -> None:
        self.mode = mode
        self._listener = socket.create_server(("127.0.0.1", port))
        if mode == "never_read":    # accepted sockets inherit it: the bridge's writes block soon
            self._listener.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, SMALL_RCVBUF)
        self.port = self._listener.getsockname()[1]
        self.connections: list[Connection] = []
        self._socks: dict[socket.socket, Connection] = {}
        self._lock = threading.Lock()
        self.motors_on_seen = threading.Event()
        self._stop = threading.Event()
        self._sent = 0
        self._thread = threading.Thread(target=self._run, daemon=True)

    # -- what a test asks ---------------------------------------------------------------------------------
    def wire(self) -> bytes:
        """Everything every client sent, connections in the order they were opened."""
        with self._lock:
            return b"".join(bytes(c.received) for c in self.connections)

    def connection_count(self) -> int:
        with self._lock:
            return len(self.connections)

    def drain(self, timeout: float = 2.0) -> None:
        """Read everything the clients sent that is still in the kernel's buffers (never_read mode: after the
        bridge stopped), until each socket is closed by its peer or `timeout` passes."""
        self._stop.set()
        self._thread.join(5)
        deadline = time.monotonic() + timeout
        socks = list(self._socks)
        while socks and time.monotonic() < deadline:
            ready, _, _ = select.select(socks, [], [], 0.05)
            for s in ready:
                if self._record(s) is None:
                    socks.remove(s)

    def _record(self, s: socket.socket):
        """Read what `s` has and append it to its connection's recording; None once the peer closed."""
        try:
            data = s.recv(65536)
        except OSError:
            data = b""
        if not data:
            return None
        conn = self._socks[s]
        with self._lock:
            conn.received += data
        return conn

    def motors_left_on(self) -> bool:
        """True if the last `motors on;` on the wire has no `motors off;` after it."""
        w = self.wire()
        return w.rfind(b"motors on;") > w.rfind(b"motors off;")

    # -- server -------------------------------------------------------------------------------------------
    def __enter__(self) -> "RecordingUrbiServer":
        self._thread.start()
        return self

    def close(self) -> None:
        """Stop serving and close every socket (a robot that dies); the recording stays readable."""
        self._stop.set()
        if self._thread.is_alive():
            self._thread.join(5)
        for s in list(self._socks):
            s.close()
        self._listener.close()

    def __exit__(self, *exc) -> None:
        self.close()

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
                conn = self._record(s)
                if conn is None:
                    self._close(s)
                    continue
                if b"motors on;" in conn.received:
                    self.motors_on_seen.set()
                    if self.mode == "close_after_motors_on" and b"motors off;" not in conn.received:
                        self._close(s)
            now = time.monotonic()
            if self.mode in ("keepalive", "never_read", "garbage", "readback") and now >= next_keepalive:
                next_keepalive = now + 0.05
                self._sent += 1
                line = GARBAGE[self._sent % len(GARBAGE)] if self.mode == "garbage" else \
                    READBACK if self.mode == "readback" else KEEPALIVE
                for s in list(self._socks):
                    try:
                        s.setblocking(False)
                        s.send(line)
                    except OSError:
                        pass
                    finally:
                        s.setblocking(True)
