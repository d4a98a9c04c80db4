"""The socket side of the bridge: one thread owns the TCP connection to the robot and the frame clock.

The thread connects (with a timeout), drains the banner up to the ident line, switches the motors on, starts
the read-back streams, then every `frame_period_s` writes ONE frame with the latest joint targets (older targets
are overwritten, never queued), feeds received bytes to the sans-I/O `UrbiParser` and keeps the latest
read-back. A refused, lost or silent connection is retried with exponential back-off up to a cap; the back-off
starts afresh only after a connection proved healthy (up for `reconnect_backoff_reset_after_s` with read-back).
Targets older than `targets_timeout_s` (the CPG node is gone) are not sent: the servos hold the last frame. `close()`
stops the streams, optionally switches the motors off, and closes the socket. Nothing here imports ROS.

Motors-off guarantee: once `motors on` has been written on any connection, the thread does not end without
writing `motors off` (with `motors_off_on_shutdown`): on the live connection at a clean stop, or, if that
connection was lost or the thread failed, on one last bounded connection made only for that. `close()` waits
for this as long as the timeouts can make it take (see `shutdown_budget_s`).
"""
from __future__ import annotations

import collections
import math
import os
import select
import socket
import threading
import time
from typing import Optional

from cpg_core.errors import quote
from cpg_node_kit.stats import summarise_ms

from .link_config import LinkConfig
from .link_session import LinkSession
from .sensor_readback import SensorReadback
from .urbi import LocalProtocolError, MalformedLine, NumberEvent, ServerError, SystemEvent, UrbiEncoder, UrbiParser

__all__ = ["LinkConfig", "LinkLost", "UrbiLink"]

PING_TAG = "rtt"


class LinkLost(Exception):
    """The connection failed; the message says why. The link thread reconnects."""


class UrbiLink:
    """Drive one URBI robot from a background thread.

    Thread-safe: `set_targets`, `readback`, `frame_stats`, `notices`."""

    def __init__(self, config: LinkConfig, encoder: UrbiEncoder, clock=time.monotonic,
                 keep_write_latencies: int = 64, sensors: Optional[SensorReadback] = None) -> None:
        self.config = config
        self.encoder = encoder
        self.sensors = sensors       # takes the sensor devices' stream lines (the encoder streams them)
        self.clock = clock
        self._lock = threading.Lock()
        self._targets: Optional[dict[str, float]] = None
        self._targets_at = -math.inf          # clock() of the last set_targets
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
        self.values_clamped = 0
        self.robot_errors = 0
        self.malformed_lines = 0
        self.rtt_s: Optional[float] = None
        self.last_error = ""
        self.retry_in_s: Optional[float] = None
        self.targets_stale = False       # targets older than targets_timeout_s: no frames sent (servos hold)
        self.frames_held = 0             # frame ticks without a frame because the targets were stale
        self.session = LinkSession(config)   # back-off, frame clock, silence, pings: pure state (link_session)
        self._motors_may_be_on = False   # `motors on` written and no `motors off` since (on any connection)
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
            self._targets_at = self.clock()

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
        latency = summarise_ms(p[1] for p in pairs)
        return {"frame_rate_hz": (len(pairs) - 1) / (pairs[-1][0] - pairs[0][0]),
                "write_latency_p50_ms": latency["p50_ms"], "write_latency_p99_ms": latency["p99_ms"]}

    @property
    def frames_missed(self) -> int:
        """Frame ticks skipped because the thread woke up more than a period late."""
        return self.session.frames_missed

    @property
    def started(self) -> bool:
        return self._thread.ident is not None

    @property
    def motors_may_be_on(self) -> bool:
        """True while `motors on` was written and `motors off` not yet (the robot may be powered)."""
        return self._motors_may_be_on

    def shutdown_budget_s(self) -> float:
        """The longest the thread can take to stop after `close()`: a blocked write, the goodbye write and its
        drain on the live connection, then a last connection for `motors off` (connect, banner, write, drain)."""
        t = self.config.connect_timeout_s
        return 3 * t + 2 * min(t, 1.0) + 1.0

    def close(self, timeout: Optional[float] = None) -> None:
        """Stop the streams, optionally switch the motors off, close the socket and end the thread.

        Waits `shutdown_budget_s()` by default: returning earlier could end the process (the thread is a
        daemon) before `motors off` was written."""
        self._stop.set()
        if self._thread.is_alive():
            self._thread.join(self.shutdown_budget_s() if timeout is None else timeout)

    # -- thread ---------------------------------------------------------------------------------------------
    def _notice(self, level: str, text: str) -> None:
        self.notices.append((level, text))

    def _run(self) -> None:
        try:
            self._connect_loop()
        except Exception as exc:     # a bug here must not leave the robot powered: report, then switch off
            self.last_error = f"link thread failed: {exc!r}"
            self._notice("link", self.last_error)
        finally:
            self.connected = False
            if self._motors_may_be_on and self.config.motors_off_on_shutdown:
                self._last_motors_off()

    def _last_motors_off(self) -> None:
        """One bounded connection made only to write `stop` + `motors off` (the connection that switched the
        motors on is gone). Best effort: a robot that cannot be reached cannot be switched off."""
        cfg = self.config
        try:
            with socket.create_connection((cfg.host, cfg.port), timeout=cfg.connect_timeout_s) as sock:
                sock.settimeout(cfg.connect_timeout_s)
                parser = UrbiParser()
                deadline = self.clock() + cfg.connect_timeout_s
                while self.clock() < deadline:      # wait for the ident line: the robot takes commands after it
                    if any(isinstance(ev, SystemEvent) and ev.ident
                           for ev in self._recv(sock, parser, deadline - self.clock())):
                        break
                self._goodbye(sock)
        except (OSError, LinkLost) as exc:
            self._notice("link", f"could not switch the motors off: {cfg.host}:{cfg.port}: {exc}")
        else:
            if not self._motors_may_be_on:
                self._notice("info", "motors off sent on a last connection (the previous one was lost)")

    def _goodbye(self, sock: socket.socket) -> None:
        """Write `stop` (+ `motors off`), half-close, and read until the robot closes its side: closing with
        unread input would send a reset, and a reset can make the robot drop our last commands."""
        cfg = self.config
        bye = self.encoder.stop()
        if cfg.motors_off_on_shutdown:
            bye += self.encoder.motors(False)
        sock.sendall(bye)
        if cfg.motors_off_on_shutdown:
            self._motors_may_be_on = False
        sock.shutdown(socket.SHUT_WR)
        deadline = self.clock() + min(cfg.connect_timeout_s, 1.0)
        while self.clock() < deadline:
            ready, _, _ = select.select([sock], [], [], 0.05)
            if ready and not sock.recv(65536):
                break

    def _connect_loop(self) -> None:
        cfg = self.config
        if cfg.realtime_priority > 0:
            try:   # pid 0 = this thread on Linux
                os.sched_setscheduler(0, os.SCHED_FIFO, os.sched_param(cfg.realtime_priority))
                self._notice("info", f"frame thread runs SCHED_FIFO priority {cfg.realtime_priority}")
            except (OSError, AttributeError) as exc:
                self._notice("link", f"realtime_priority {cfg.realtime_priority} not applied ({exc}); "
                                     f"running with normal priority")
        while not self._stop.is_set():
            self.retry_in_s = None
            try:
                sock = socket.create_connection((cfg.host, cfg.port), timeout=cfg.connect_timeout_s)
            except OSError as exc:
                self.last_error = f"cannot connect to {cfg.host}:{cfg.port}: {exc}"
            else:
                try:
                    self._serve(sock)
                    return                               # clean stop (motors off written if it could be)
                except (LinkLost, OSError) as exc:
                    self.last_error = f"connection to {cfg.host}:{cfg.port} lost: {exc}"
                finally:
                    self.connected = False
                    try:
                        sock.close()
                    except OSError:
                        pass
            backoff = self.session.failed()              # afresh only after a connection proved healthy
            self.retry_in_s = backoff
            self._notice("link", f"{self.last_error}; retrying in {backoff:.2f} s")
            if self._stop.wait(backoff):
                return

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
        self.session.received(self.clock())
        return parser.feed(data)

    def _serve(self, sock: socket.socket) -> None:
        cfg, session = self.config, self.session
        sock.settimeout(cfg.connect_timeout_s)         # bounds a blocked write
        sock.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)
        parser = UrbiParser()
        session.opened(self.clock())
        deadline = self.clock() + cfg.connect_timeout_s
        ident = None
        while ident is None:
            now = self.clock()
            if now > deadline:
                raise LinkLost(f"no ident line in the banner within {cfg.connect_timeout_s} s")
            if self._stop.is_set():
                return
            for ev in self._recv(sock, parser, min(deadline - now, 0.05)):
                if isinstance(ev, SystemEvent) and ev.ident:
                    ident = ev.ident
                else:
                    self._on_event(ev)
        self._motors_may_be_on = True            # before the write: a partial write may have reached the robot
        self._write(sock, self.encoder.motors(True) + self.encoder.start_streams())
        self.connected = True
        self.connections += 1
        self._notice("up", f"connected to {cfg.host}:{cfg.port} as {ident} (connection {self.connections}); "
                           f"motors on, streaming read-back")
        session.streaming(self.clock(), self._readback_seq)
        while not self._stop.is_set():
            for ev in self._recv(sock, parser, session.wait_s(self.clock())):
                rtt = session.ping_reply(self.clock()) if isinstance(ev, NumberEvent) and ev.tag == PING_TAG \
                    else None
                if rtt is not None:
                    self.rtt_s = rtt
                else:
                    self._on_event(ev)
            now = self.clock()
            tick = session.frame_due(now)
            if tick is not None:
                self._send_frame(sock, tick)
            session.check_health(now, self._readback_seq)
            silent = session.silence(now)
            if silent:
                raise LinkLost(silent)
            if session.ping_due(now):
                self._write(sock, self.encoder.query(PING_TAG, self.encoder.joint_names[0]))
                session.ping_sent(self.clock())
        try:
            self._goodbye(sock)       # clean shutdown
        except OSError:
            pass                      # _run tries `motors off` once more on a new connection

    def _write(self, sock: socket.socket, data: bytes) -> None:
        """sendall, with a blocked write (the robot stopped reading) reported as such, not as 'timed out'."""
        try:
            sock.sendall(data)
        except socket.timeout:
            raise LinkLost(f"a write was blocked for {self.config.connect_timeout_s} s: the robot is not reading "
                           f"(its receive buffer is full)") from None

    def _send_frame(self, sock: socket.socket, tick: float) -> None:
        with self._lock:
            targets, targets_at = self._targets, self._targets_at
        if not targets:
            return
        stale = self.session.targets_stale(self.clock(), targets_at)
        if stale != self.targets_stale:
            self.targets_stale = stale
            self._notice("link", f"no joint_targets for {self.config.targets_timeout_s} s: no frames sent, the "
                                 f"servos hold the last targets" if stale else "joint_targets resumed")
        if stale:
            self.frames_held += 1
            return
        try:
            frame, clamped = self.encoder.joint_frame(targets)
        except LocalProtocolError as exc:            # cannot happen with validated targets; never crash
            self._notice("robot", f"frame not sent: {exc}")
            return
        self._write(sock, frame)
        done = self.clock()
        self.frames_sent += 1
        self.values_clamped += clamped
        with self._lock:
            self.write_latencies.append(done - tick)
            self.frame_times.append(done)

    def _on_event(self, ev) -> None:
        if self.sensors is not None and self._on_sensor_line(ev):
            return
        if isinstance(ev, NumberEvent):
            dev = self.encoder.by_device.get(ev.tag)
            if dev is not None:
                with self._lock:
                    self._readback[dev.joint] = dev.to_radians(ev.value)
                    self._readback_seq += 1
        elif isinstance(ev, ServerError):
            self.robot_errors += 1
            self.last_error = f"robot error [{ev.tag}]: {quote(ev.message)}"
            self._notice("robot", self.last_error)
        elif isinstance(ev, MalformedLine):
            self.malformed_lines += 1
            self.last_error = f"malformed line from the robot: {ev.reason}: {ev.raw!r}"
            self._notice("robot", self.last_error)

    def _on_sensor_line(self, ev) -> bool:
        """A sensor device's stream line: stored by `sensors`, or rejected (counted there) and reported."""
        assert self.sensors is not None   # only called with sensors
        rejected = self.sensors.offer(ev)
        if rejected:
            self._notice("robot", f"sensor value rejected, not published: {rejected}")
        return rejected is not None
