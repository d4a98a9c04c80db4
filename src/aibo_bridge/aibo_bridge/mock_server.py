"""mock_urbi_server: a URBI 1 AIBO ERS-7 server on asyncio sockets, for rehearsing without the robot.

Usage:  ros2 run aibo_bridge mock_urbi_server [--port 0] [--servo instant] [--drop-after 5] ...
On start it prints exactly one line ``mock_urbi_server listening on HOST:PORT`` (the bound port, useful with
``--port 0``), then serves any number of clients until Ctrl-C (exit 0). Defaults: config/mock_urbi_server.yaml.
Faults (CLI flags, or the `Faults` object of a running `MockUrbiServer` / `ServerThread` in tests): drop
connections after a time, add latency, stop answering, send a garbled line. Body sensors (accelerometer, paw
switches, see mock.body): `--tilt ROLL PITCH` holds the trunk tilted (degrees), `world.set_tilt` in tests.
"""
from __future__ import annotations

import argparse
import asyncio
import math
import signal
import sys
import threading
from dataclasses import dataclass
from typing import Any, Callable, Optional

from cpg_core.config import load_yaml
from cpg_core.profile import load_robot_profile

from .mock.session import Session
from .mock.world import World, world_from_config

LISTENING_LINE = "mock_urbi_server listening on {host}:{port}"


@dataclass
class Faults:
    """Fault settings, read by the server at every action; change them any time (from the loop's thread)."""
    drop_after_s: Optional[float] = None
    latency_ms: float = 0.0
    silent: bool = False
    garbage: bytes = b"\xff\xfe[garbled:line \x00 not URBI"


class _Client:
    def __init__(self, session: Session, writer: asyncio.StreamWriter) -> None:
        self.session = session
        self.writer = writer
        self.queue: asyncio.Queue = asyncio.Queue()
        self.closed = False


class MockUrbiServer:
    """The server: one `World` shared by every client, one `Session` per client, a 32 ms cycle task."""

    def __init__(self, cfg: dict, host: Optional[str] = None, port: Optional[int] = None,
                 servo_model: Optional[str] = None, faults: Optional[Faults] = None) -> None:
        self.cfg = cfg
        self.host = host or cfg["host"]
        self.requested_port = int(cfg["port"] if port is None else port)
        self.profile = load_robot_profile(cfg.get("profile", "aibo_ers7"))
        self.world: World = world_from_config(self.profile, cfg, servo_model)
        f = cfg.get("faults") or {}
        self.faults = faults or Faults(f.get("drop_after_s"), float(f.get("latency_ms") or 0.0), False,
                                       str(f.get("garbage", "garbage")).encode("latin-1", "replace"))
        self.clients: list[_Client] = []
        self.connections_accepted = 0
        self._server: Optional[asyncio.base_events.Server] = None
        self._tasks: list[asyncio.Task] = []
        self._t0 = 0.0
        self.port = 0

    def now_ms(self) -> float:
        return (asyncio.get_running_loop().time() - self._t0) * 1000.0

    async def start(self) -> int:
        loop = asyncio.get_running_loop()
        self._t0 = loop.time()
        self._server = await asyncio.start_server(self._handle, self.host, self.requested_port,
                                                  reuse_address=True)
        self.port = self._server.sockets[0].getsockname()[1]
        self._tasks.append(asyncio.create_task(self._cycles()))
        return self.port

    async def close(self) -> None:
        if self._server is not None:
            self._server.close()
        self.drop_all()
        for t in self._tasks:
            t.cancel()
        await asyncio.gather(*self._tasks, return_exceptions=True)
        if self._server is not None:
            await self._server.wait_closed()

    # -- faults ---------------------------------------------------------------------------------------------
    def drop_all(self) -> None:
        """Close every client connection now (the robot went away)."""
        for c in list(self.clients):
            self._close_client(c)

    def send_garbage(self, data: Optional[bytes] = None) -> None:
        """Send one garbled line (`data`, newline added) to every client."""
        for c in self.clients:
            self._send(c, (data if data is not None else self.faults.garbage) + b"\n")

    def schedule_faults(self, silent_after_s: Optional[float], garble_after_s: Optional[float]) -> None:
        loop = asyncio.get_running_loop()
        if silent_after_s is not None:
            loop.call_later(silent_after_s, setattr, self.faults, "silent", True)
        if garble_after_s is not None:
            loop.call_later(garble_after_s, self.send_garbage)

    # -- I/O ------------------------------------------------------------------------------------------------
    def _send(self, client: _Client, data: bytes) -> None:
        if data and not client.closed and not self.faults.silent:
            client.queue.put_nowait((asyncio.get_running_loop().time() + self.faults.latency_ms / 1000.0, data))

    async def _writer(self, client: _Client) -> None:
        loop = asyncio.get_running_loop()
        try:
            while not client.closed:
                due, data = await client.queue.get()
                delay = due - loop.time()
                if delay > 0:
                    await asyncio.sleep(delay)
                client.writer.write(data)
                if client.writer.transport.get_write_buffer_size() > 1 << 20:
                    await client.writer.drain()        # a client that stops reading slows only itself
        except (ConnectionError, asyncio.CancelledError):
            pass
        finally:
            self._close_client(client)

    def _close_client(self, client: _Client) -> None:
        if client.closed:
            return
        client.closed = True
        client.writer.close()
        if client in self.clients:
            self.clients.remove(client)

    async def _handle(self, reader: asyncio.StreamReader, writer: asyncio.StreamWriter) -> None:
        n = self.connections_accepted
        self.connections_accepted += 1
        self.world.set_clock(self.now_ms())
        session = Session(self.world, f"U{int(self.cfg['ident_base']) + n}", list(self.cfg.get("banner") or []))
        client = _Client(session, writer)
        self.clients.append(client)
        writer_task = asyncio.create_task(self._writer(client))
        self._tasks.extend(t for t in (asyncio.current_task(), writer_task) if t is not None)
        if self.faults.drop_after_s is not None:
            asyncio.get_running_loop().call_later(self.faults.drop_after_s, self._close_client, client)
        self._send(client, session.greeting())
        try:
            while not client.closed:
                data = await reader.read(65536)
                if not data:
                    break
                if self.faults.silent:
                    continue
                self.world.set_clock(self.now_ms())
                self._send(client, session.feed(data))
        except (ConnectionError, OSError, asyncio.CancelledError):
            pass
        finally:
            self._close_client(client)
            writer_task.cancel()
            for t in (asyncio.current_task(), writer_task):
                if t in self._tasks:
                    self._tasks.remove(t)

    async def _cycles(self) -> None:
        loop = asyncio.get_running_loop()
        period = self.world.cycle_ms / 1000.0
        k = 0
        while True:
            k += 1
            delay = self._t0 + k * period - loop.time()
            if delay > 0:
                await asyncio.sleep(delay)
            else:
                k = int((loop.time() - self._t0) / period)  # overloaded: skip cycles, never burst
            self.world.step(self.now_ms())
            for c in list(self.clients):
                if not self.faults.silent:
                    self._send(c, c.session.cycle())


class ServerThread:
    """Run a MockUrbiServer on its own event loop in a background thread (tests and benchmarks).

    with ServerThread(port=0) as srv: srv.port, srv.call(lambda s: s.drop_all()), srv.world
    """

    def __init__(self, cfg: Optional[dict] = None, **kwargs) -> None:
        self.cfg = cfg or load_yaml("mock_urbi_server.yaml")
        self.kwargs = kwargs
        self.loop = asyncio.new_event_loop()
        self.server: Optional[MockUrbiServer] = None
        self._ready = threading.Event()
        self._error: Optional[BaseException] = None
        self._thread = threading.Thread(target=self._run, daemon=True, name="mock_urbi_server")

    def _run(self) -> None:
        asyncio.set_event_loop(self.loop)
        try:
            self.server = MockUrbiServer(self.cfg, **self.kwargs)
            self.loop.run_until_complete(self.server.start())
        except BaseException as exc:  # reported to the starting thread
            self._error = exc
            self.loop.close()          # nothing runs on it any more: release its selector and sockets
            self._ready.set()
            return
        self._ready.set()
        self.loop.run_forever()
        self.loop.run_until_complete(self.server.close())
        self.loop.close()

    def start(self) -> "ServerThread":
        self._thread.start()
        if not self._ready.wait(10) or self._error:
            raise RuntimeError(f"mock URBI server did not start: {self._error!r}")
        return self

    def _started(self) -> MockUrbiServer:
        if self.server is None:
            raise RuntimeError("mock URBI server not started: call start() first")
        return self.server

    @property
    def port(self) -> int:
        return self._started().port

    @property
    def world(self) -> World:
        return self._started().world

    def call(self, fn: Callable[[MockUrbiServer], Any], timeout: float = 5.0) -> Any:
        """Run fn(server) on the server's loop and return its result (thread-safe)."""
        async def run():
            return fn(self.server)
        return asyncio.run_coroutine_threadsafe(run(), self.loop).result(timeout)

    def stop(self) -> None:
        if self._thread.is_alive():
            self.loop.call_soon_threadsafe(self.loop.stop)
            self._thread.join(10)

    def __enter__(self) -> "ServerThread":
        return self.start()

    def __exit__(self, *exc) -> None:
        self.stop()


def parse_args(argv: Optional[list[str]], cfg: dict) -> argparse.Namespace:
    f = cfg.get("faults") or {}
    p = argparse.ArgumentParser(prog="mock_urbi_server", description=__doc__.splitlines()[0])
    p.add_argument("--config", default=None, help="YAML file instead of mock_urbi_server.yaml")
    p.add_argument("--host", default=cfg["host"], help="bind address (default %(default)s)")
    p.add_argument("--port", type=int, default=int(cfg["port"]), help="TCP port, 0 = any free (default %(default)s)")
    p.add_argument("--servo", choices=("rate_limited", "instant"), default=cfg.get("servo_model", "rate_limited"),
                   help="servo model (default %(default)s)")
    p.add_argument("--drop-after", type=float, default=f.get("drop_after_s"), metavar="S",
                   help="close every connection S seconds after accepting it")
    p.add_argument("--latency-ms", type=float, default=float(f.get("latency_ms") or 0.0), metavar="MS",
                   help="delay every line sent by MS milliseconds")
    p.add_argument("--silent-after", type=float, default=f.get("silent_after_s"), metavar="S",
                   help="stop answering S seconds after start")
    p.add_argument("--garble-after", type=float, default=f.get("garble_after_s"), metavar="S",
                   help="send one garbled line to every client S seconds after start")
    p.add_argument("--tilt", type=float, nargs=2, default=None, metavar=("ROLL", "PITCH"),
                   help="hold the trunk at this roll and pitch, degrees (REP 103 senses; default: body.tilt, "
                        "body.tilt_script of the config)")
    args = p.parse_args(argv)
    if args.tilt is not None and not all(math.isfinite(a) and abs(a) <= 180.0 for a in args.tilt):
        p.error(f"--tilt {args.tilt[0]} {args.tilt[1]}: expected two finite angles in [-180, 180] degrees")
    if not 0 <= args.port <= 65535:
        p.error(f"--port {args.port}: expected 0..65535")
    if args.latency_ms < 0 or (args.drop_after is not None and args.drop_after <= 0):
        p.error("--latency-ms must be >= 0 and --drop-after > 0")
    return args


async def _serve(cfg: dict, args: argparse.Namespace) -> None:
    faults = Faults(args.drop_after, args.latency_ms, False,
                    str((cfg.get("faults") or {}).get("garbage", "garbage")).encode("latin-1", "replace"))
    server = MockUrbiServer(cfg, args.host, args.port, args.servo, faults)
    if args.tilt is not None:
        server.world.set_tilt(*args.tilt)
    port = await server.start()
    server.schedule_faults(args.silent_after, args.garble_after)
    print(LISTENING_LINE.format(host=args.host, port=port), flush=True)
    stop = asyncio.Event()
    loop = asyncio.get_running_loop()
    for sig in (signal.SIGINT, signal.SIGTERM):
        loop.add_signal_handler(sig, stop.set)
    await stop.wait()
    await server.close()


def main(argv: Optional[list[str]] = None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    pre = argparse.ArgumentParser(add_help=False)
    pre.add_argument("--config", default="mock_urbi_server.yaml")
    known, _ = pre.parse_known_args(argv)
    cfg = load_yaml(known.config)
    args = parse_args(argv, cfg)
    try:
        asyncio.run(_serve(cfg, args))
    except OSError as exc:
        print(f"mock_urbi_server: cannot listen on {args.host}:{args.port}: {exc}", file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        pass
    return 0


if __name__ == "__main__":
    sys.exit(main())
