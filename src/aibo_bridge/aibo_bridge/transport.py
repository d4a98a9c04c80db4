"""The socket side of the bridge: one thread owns the TCP connection to the robot and the frame clock.

The thread connects (with a timeout), drains the banner up to the ident line, switches the motors on, starts
the read-back streams, then every `frame_period` writes ONE frame with the latest joint targets (older targets
are overwritten, never queued), feeds received bytes to the sans-I/O `UrbiParser` and keeps the latest
read-back. A refused, lost or silent connection is retried with exponential back-off up to a cap. `close()`
stops the streams, optionally switches the motors off, and closes the socket. Nothing here imports ROS.
"""
from __future__ import annotations

import collections
import math
import os
import select
import socket
import threading
import time
from dataclasses import dataclass
from typing import Optional

from .urbi import (MalformedLine, NumberEvent, ServerError, SystemEvent, UrbiEncoder, UrbiParser,
                   LocalProtocolError)

PING_TAG = "rtt"


@dataclass(frozen=True)
class LinkConfig:
    host: str
    port: int
    frame_period: float
    connect_timeout: float
    reconnect_backoff_initial: float
    reconnect_backoff_max: float
    silence_timeout: float
    ping_period: float
    motors_off_on_shutdown: bool
    realtime_priority: int = 0        # > 0: run the link thread SCHED_FIFO at this priority (needs CAP_SYS_NICE)

    def __post_init__(self) -> None:
        from cpg_core.errors import CpgConfigError
        if not self.host or not isinstance(self.host, str):
            raise CpgConfigError("host", self.host, "a host name or IP address")
        if isinstance(self.port, bool) or not isinstance(self.port, int) or not 1 <= self.port <= 65535:
            raise CpgConfigError("port", self.port, "an int in 1..65535")
        for name in ("frame_period", "connect_timeout", "reconnect_backoff_initial", "reconnect_backoff_max",
                     "silence_timeout", "ping_period"):
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v) or v <= 0:
                raise CpgConfigError(name, v, "a finite number of seconds > 0")
        if isinstance(self.realtime_priority, bool) or not isinstance(self.realtime_priority, int) \
                or not 0 <= self.realtime_priority <= 99:
            raise CpgConfigError("realtime_priority", self.realtime_priority, "an int in 0..99 (0 = normal)")
        if self.reconnect_backoff_max < self.reconnect_backoff_initial:
            raise CpgConfigError("reconnect_backoff_max", self.reconnect_backoff_max,
                                 f">= reconnect_backoff_initial ({self.reconnect_backoff_initial})")


class LinkLost(Exception):
    """The connection failed; the message says why. The link thread reconnects."""


class UrbiLink:
    """Drive one URBI robot from a background thread. Thread-safe: `set_targets`, `readback`, `frame_stats`, `notices`."""

    def __init__(self, config: LinkConfig, encoder: UrbiEncoder, clock=time.monotonic,
                 keep_write_latencies: int = 64) -> None:
        self.config = config
        self.encoder = encoder
        self.clock = clock
        self._lock = threading.Lock()
        self._targets: Optional[dict[str, float]] = None
        self._readback: dict[str, float] = {}
        self._readback_seq = 0
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._run, name="urbi_link", daemon=True)
        self.notices: collections.deque = collections.deque(maxlen=1000)
        # (kind, text) for the node's log; kind: info (link up), link (down/retrying), robot (errors, garbage)
        # statistics (written by the link thread only)
        self.connected = False
        self.connections = 0
        self.frames_sent = 0
        self.frames_missed = 0
        self.values_clamped = 0
        self.robot_errors = 0
        self.malformed_lines = 0
        self.rtt_s: Optional[float] = None
        self.last_error = ""
        self.retry_in_s: Optional[float] = None
        self._established = False
        self._last_rx = 0.0
        # the last frames: (tick -> write returned) latency and write time, for /diagnostics and the benchmark
        self.write_latencies: collections.deque = collections.deque(maxlen=max(1, keep_write_latencies))
        self.frame_times: collections.deque = collections.deque(maxlen=max(1, keep_write_latencies))

    # -- API ------------------------------------------------------------------------------------------------
    def start(self) -> "UrbiLink":
        self._thread.start()
        return self

    def set_targets(self, targets: dict[str, float]) -> None:
        """Replace the targets sent from the next frame on (validated by the caller with the encoder)."""
        with self._lock:
            self._targets = dict(targets)

    def readback(self) -> tuple[int, dict[str, float]]:
        """(sequence number, {joint: radians}) of the latest streamed read-back."""
        with self._lock:
            return self._readback_seq, dict(self._readback)

    def frame_stats(self, window_s: float) -> dict:
        """Frames per second and tick-to-write latency p50/p99 (ms) over the last `window_s` seconds."""
        now = self.clock()
        with self._lock:   # both deques in one snapshot, so each time stays paired with its own latency
            samples = list(zip(self.frame_times, self.write_latencies))
        pairs = [(t, lat) for t, lat in samples if now - t <= window_s]
        if len(pairs) < 2:
            return {}
        lat = sorted(p[1] for p in pairs)
        pick = lambda q: lat[min(len(lat) - 1, int(round(q * (len(lat) - 1))))] * 1000.0
        return {"frame_rate_hz": (len(pairs) - 1) / (pairs[-1][0] - pairs[0][0]),
                "write_latency_p50_ms": pick(0.5), "write_latency_p99_ms": pick(0.99)}

    def close(self, timeout: float = 5.0) -> None:
        """Stop the streams, optionally switch the motors off, close the socket and end the thread."""
        self._stop.set()
        if self._thread.is_alive():
            self._thread.join(timeout)

    # -- thread ---------------------------------------------------------------------------------------------
    def _notice(self, level: str, text: str) -> None:
        self.notices.append((level, text))

    def _run(self) -> None:
        cfg = self.config
        if cfg.realtime_priority > 0:
            try:   # pid 0 = this thread on Linux
                os.sched_setscheduler(0, os.SCHED_FIFO, os.sched_param(cfg.realtime_priority))
                self._notice("info", f"frame thread runs SCHED_FIFO priority {cfg.realtime_priority}")
            except (OSError, AttributeError) as exc:
                self._notice("link", f"realtime_priority {cfg.realtime_priority} not applied ({exc}); "
                                     f"running with normal priority")
        backoff = cfg.reconnect_backoff_initial
        while not self._stop.is_set():
            self.retry_in_s = None
            try:
                sock = socket.create_connection((cfg.host, cfg.port), timeout=cfg.connect_timeout)
            except OSError as exc:
                self.last_error = f"cannot connect to {cfg.host}:{cfg.port}: {exc}"
            else:
                try:
                    self._serve(sock)
                    return                               # clean stop
                except (LinkLost, OSError) as exc:
                    self.last_error = f"connection to {cfg.host}:{cfg.port} lost: {exc}"
                    if self._established:                # it worked for a while: start the back-off afresh
                        backoff = cfg.reconnect_backoff_initial
                finally:
                    self.connected = False
                    try:
                        sock.close()
                    except OSError:
                        pass
            self.retry_in_s = backoff
            self._notice("link", f"{self.last_error}; retrying in {backoff:.2f} s")
            if self._stop.wait(backoff):
                return
            backoff = min(backoff * 2.0, cfg.reconnect_backoff_max)

    def _recv(self, sock: socket.socket, parser: UrbiParser, wait: float) -> list:
        ready, _, _ = select.select([sock], [], [], max(0.0, wait))
        if not ready:
            return []
        try:
            data = sock.recv(65536)
        except (BlockingIOError, InterruptedError, socket.timeout):
            return []
        if not data:
            raise LinkLost("closed by the robot")
        self._last_rx = self.clock()
        return parser.feed(data)

    def _serve(self, sock: socket.socket) -> None:
        cfg = self.config
        self._established = False
        sock.settimeout(cfg.connect_timeout)         # bounds a blocked write
        sock.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)
        parser = UrbiParser()
        self._last_rx = self.clock()
        deadline = self._last_rx + cfg.connect_timeout
        ident = None
        while ident is None:
            now = self.clock()
            if now > deadline:
                raise LinkLost(f"no ident line in the banner within {cfg.connect_timeout} s")
            if self._stop.is_set():
                return
            for ev in self._recv(sock, parser, min(deadline - now, 0.05)):
                if isinstance(ev, SystemEvent) and ev.ident:
                    ident = ev.ident
                else:
                    self._on_event(ev)
        sock.sendall(self.encoder.motors(True) + self.encoder.start_streams())
        self.connected = True
        self._established = True
        self.connections += 1
        self._notice("info", f"connected to {cfg.host}:{cfg.port} as {ident}; motors on, streaming read-back")
        period = cfg.frame_period
        next_frame = self.clock()
        next_ping = next_frame
        ping_sent: Optional[float] = None
        while not self._stop.is_set():
            now = self.clock()
            for ev in self._recv(sock, parser, next_frame - now):
                if isinstance(ev, NumberEvent) and ev.tag == PING_TAG and ping_sent is not None:
                    self.rtt_s = self.clock() - ping_sent
                    ping_sent = None
                else:
                    self._on_event(ev)
            now = self.clock()
            if now >= next_frame:
                late = now - next_frame
                if late >= period:                    # woke up too late: skip the lost ticks, never burst
                    skipped = int(late // period)
                    self.frames_missed += skipped
                    next_frame += skipped * period
                self._send_frame(sock, next_frame)
                next_frame += period
            if now - self._last_rx > cfg.silence_timeout:
                raise LinkLost(f"robot silent for {now - self._last_rx:.2f} s (limit {cfg.silence_timeout} s)")
            if ping_sent is not None and now - ping_sent > cfg.silence_timeout:
                ping_sent = None                      # lost reply; try again
            if ping_sent is None and now >= next_ping:
                sock.sendall(self.encoder.query(PING_TAG, self.encoder.joint_names[0]))
                ping_sent = self.clock()
                next_ping = now + cfg.ping_period
        # clean shutdown
        bye = self.encoder.stop()
        if cfg.motors_off_on_shutdown:
            bye += self.encoder.motors(False)
        try:
            sock.sendall(bye)
            sock.shutdown(socket.SHUT_WR)
            # Read until the robot closes its side: closing with unread input would send a reset, and a reset
            # can make the robot drop our last commands (motors off) before executing them.
            deadline = self.clock() + min(cfg.connect_timeout, 1.0)
            while self.clock() < deadline:
                ready, _, _ = select.select([sock], [], [], 0.05)
                if ready and not sock.recv(65536):
                    break
        except OSError:
            pass

    def _send_frame(self, sock: socket.socket, tick: float) -> None:
        with self._lock:
            targets = self._targets
        if not targets:
            return
        try:
            frame, clamped = self.encoder.joint_frame(targets)
        except LocalProtocolError as exc:            # cannot happen with validated targets; never crash
            self._notice("robot", f"frame not sent: {exc}")
            return
        sock.sendall(frame)
        done = self.clock()
        self.frames_sent += 1
        self.values_clamped += clamped
        with self._lock:
            self.write_latencies.append(done - tick)
            self.frame_times.append(done)

    def _on_event(self, ev) -> None:
        if isinstance(ev, NumberEvent):
            dev = self.encoder.by_device.get(ev.tag)
            if dev is not None:
                with self._lock:
                    self._readback[dev.joint] = dev.to_radians(ev.value)
                    self._readback_seq += 1
        elif isinstance(ev, ServerError):
            self.robot_errors += 1
            self.last_error = f"robot error [{ev.tag}]: {ev.message}"
            self._notice("robot", self.last_error)
        elif isinstance(ev, MalformedLine):
            self.malformed_lines += 1
            self.last_error = f"malformed line from the robot: {ev.reason}: {ev.raw!r}"
            self._notice("robot", self.last_error)
