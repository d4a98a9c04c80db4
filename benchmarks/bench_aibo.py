"""Benchmark the AIBO bridge: URBI frame timing of the bridge's link and the mock server's throughput.

1. Frame timing: the bridge's `UrbiLink` (the transport aibo_node runs) drives a mock_urbi_server PROCESS over
   loopback TCP for 60 s (--quick: 2 s): frames per second, missed frames, and tick-to-socket-write latency
   (scheduled tick -> sendall() returned) p50/p99. Baseline, same run: a bare select()-timed loop with no
   socket, no encoding (the scheduler's own jitter), so the ratio shows what the bridge adds.
2. Mock throughput: one client sends joint frames (12 assignments each) as fast as the server takes them,
   then a tagged query; statements per second = statements / time until the query's reply.
Goals (issue 4): 31.25 Hz +- 1 %, zero missed frames, write latency p99 <= 1 ms.
Usage: python benchmarks/bench_aibo.py [--json PATH] [--quick]
"""
from __future__ import annotations

import platform
import re
import select
import socket
import sys
import time
from dataclasses import MISSING, fields, replace
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path[:0] = [str(ROOT / "scripts"), str(ROOT / "benchmarks")]   # the launcher; the benchmarks' helpers
from graph_processes import NodeProcess  # noqa: E402
from node_parameters import node_defaults  # noqa: E402
from results import bench_parser, write_json  # noqa: E402

from aibo_bridge.transport import LinkConfig, UrbiLink  # noqa: E402
from aibo_bridge.urbi import UrbiEncoder, UrbiParser  # noqa: E402
from cpg_core.config import load_yaml  # noqa: E402
from cpg_core.profile import load_robot_profile  # noqa: E402

RATE_GOAL_HZ = 31.25
RATE_TOLERANCE = 0.01
P99_GOAL_MS = 1.0


def percentile(xs, q):
    xs = sorted(xs)
    return xs[min(len(xs) - 1, int(round(q / 100.0 * (len(xs) - 1))))] if xs else float("nan")


def start_mock():
    mock = NodeProcess("aibo_bridge", "mock_urbi_server", ["--port", "0"])
    try:
        line = mock.wait_for_line("mock_urbi_server listening on", 15)
        return mock, int(re.search(r":(\d+)$", line).group(1))
    except BaseException:   # it never came up: don't leave it running
        mock.interrupt()
        raise


def baseline_timer(period: float, duration: float) -> dict:
    """select()-timed ticks with nothing to do: lateness of the wake-up itself."""
    late, t0 = [], time.monotonic()
    next_tick = t0
    while next_tick - t0 < duration:
        wait = next_tick - time.monotonic()
        if wait > 0:
            select.select([], [], [], wait)
        late.append(time.monotonic() - next_tick)
        next_tick += period
    return {"ticks": len(late), "p50_ms": percentile(late, 50) * 1e3, "p99_ms": percentile(late, 99) * 1e3}


def link_config(params: dict, port: int, realtime_priority: int) -> LinkConfig:
    """aibo_node's LinkConfig from its parameters: every field is the parameter of the same name (as in the
    node), so a renamed parameter or field is a KeyError here, not a silently different link."""
    values = {f.name: params[f.name] for f in fields(LinkConfig)
              if f.default is MISSING or f.name in params}
    return LinkConfig(**{**values, "host": "127.0.0.1", "port": port, "realtime_priority": realtime_priority})


def frame_timing(port: int, duration: float, realtime_priority: int = 0) -> dict:
    p = node_defaults("aibo_node")
    encoder = UrbiEncoder(load_robot_profile(p["profile"]), int(p["value_decimals"]))
    # the targets are set once below (a CPG would refresh them): they must not go stale within the window
    cfg = replace(link_config(p, port, realtime_priority), targets_timeout_s=duration + 60.0)
    period = cfg.frame_period_s
    expected = int(duration / period) + 100
    link = UrbiLink(cfg, encoder, keep_write_latencies=expected)
    link.set_targets({n: 0.2 for n in encoder.joint_names})
    link.start()
    try:
        deadline = time.monotonic() + 15
        while not link.connected:
            if time.monotonic() > deadline:
                raise RuntimeError(f"bridge did not connect: {link.last_error}")
            time.sleep(0.01)
        start_frames, start_missed = link.frames_sent, link.frames_missed
        t_start = time.monotonic()
        time.sleep(duration)                       # measurement window
        t_end = time.monotonic()
        frames = link.frames_sent - start_frames
        missed = link.frames_missed - start_missed
        rtt = link.rtt_s
    finally:
        link.close()                               # the thread has stopped: its sample deques are final
    # Each frame's write time with its own latency (frames written after the window are left out).
    window = [(t, lat) for t, lat in zip(link.frame_times, link.write_latencies) if t_start <= t <= t_end]
    times = [t for t, _ in window]
    lat = [lat for _, lat in window]
    gaps = [b - a for a, b in zip(times, times[1:])]
    rate = (len(times) - 1) / (times[-1] - times[0]) if len(times) > 1 else 0.0
    return {"duration_s": duration, "frames": frames, "frames_per_s": rate, "missed_frames": missed,
            "late_gaps_over_1.5_periods": sum(1 for g in gaps if g > 1.5 * period),
            "write_latency_p50_ms": percentile(lat, 50) * 1e3, "write_latency_p99_ms": percentile(lat, 99) * 1e3,
            "write_latency_max_ms": max(lat) * 1e3 if lat else float("nan"),
            "round_trip_ms": rtt * 1e3 if rtt is not None else None, "robot_errors": link.robot_errors,
            "link_notices": [text for _, text in link.notices]}


def mock_throughput(port: int, duration: float) -> dict:
    """Joint frames in batches of 50, each followed by a tagged query; at most two batches in flight, so the
    server's backlog (and the wait after the window) stays at two batches however slow the server is."""
    enc = UrbiEncoder(load_robot_profile(load_yaml("mock_urbi_server.yaml")["profile"]))   # the mock's joints
    frame, _ = enc.joint_frame({n: 0.1 for n in enc.joint_names})
    per_batch = 50 * len(enc.joint_names) + 1
    parser = UrbiParser()
    sent = acked = 0
    with socket.create_connection(("127.0.0.1", port), timeout=10) as sock:
        t0 = time.monotonic()
        while True:
            while sent - acked < 2 and time.monotonic() - t0 < duration:
                sock.sendall(frame * 50 + f"batch{sent}: 1;\n".encode())
                sent += 1
            if acked == sent:
                break
            data = sock.recv(1 << 20)
            if not data:
                raise RuntimeError("mock_urbi_server closed the connection during the throughput run")
            acked += sum(1 for e in parser.feed(data) if getattr(e, "tag", "").startswith("batch"))
        elapsed = time.monotonic() - t0
    return {"statements": acked * per_batch, "elapsed_s": elapsed, "statements_per_s": acked * per_batch / elapsed}


def main(argv=None) -> int:
    ap = bench_parser(__doc__, "2 s frame run instead of 60 s (a smoke check)")
    ap.add_argument("--realtime-priority", type=int, default=0, metavar="N",
                    help="run the frame thread SCHED_FIFO at priority N (as aibo_node's realtime_priority)")
    args = ap.parse_args(argv)
    duration = 2.0 if args.quick else 60.0
    period = float(node_defaults("aibo_node")["frame_period_s"])
    mock, port = start_mock()
    try:
        base = baseline_timer(period, min(duration, 10.0))
        timing = frame_timing(port, duration, args.realtime_priority)
        throughput = mock_throughput(port, 1.0 if args.quick else 5.0)
    finally:
        mock.interrupt()
    rate_ok = abs(timing["frames_per_s"] - RATE_GOAL_HZ) <= RATE_GOAL_HZ * RATE_TOLERANCE
    goals = {"rate_within_1pct": rate_ok, "zero_missed_frames": timing["missed_frames"] == 0,
             "p99_write_latency_le_1ms": timing["write_latency_p99_ms"] <= P99_GOAL_MS}
    rows = [
        ("frames per second", f"{timing['frames_per_s']:.3f}", f"{RATE_GOAL_HZ} +- 1 %", rate_ok),
        ("missed frames", str(timing["missed_frames"]), "0", goals["zero_missed_frames"]),
        ("tick->write latency p50 (ms)", f"{timing['write_latency_p50_ms']:.3f}", "", None),
        ("tick->write latency p99 (ms)", f"{timing['write_latency_p99_ms']:.3f}", f"<= {P99_GOAL_MS}",
         goals["p99_write_latency_le_1ms"]),
        ("baseline bare timer p99 (ms)", f"{base['p99_ms']:.3f}", "", None),
        ("p99 ratio bridge / bare timer", f"{timing['write_latency_p99_ms'] / max(base['p99_ms'], 1e-6):.2f}", "", None),
        ("round trip (ms)", f"{timing['round_trip_ms']:.2f}" if timing["round_trip_ms"] else "-", "", None),
        ("mock throughput (statements/s)", f"{throughput['statements_per_s']:.0f}", "", None),
    ]
    print(f"bench_aibo: {duration:.0f} s of frames against mock_urbi_server on loopback")
    print(f"{'metric':34s} {'value':>12s}  {'goal':14s} ok")
    for name, value, goal, ok in rows:
        print(f"{name:34s} {value:>12s}  {goal:14s} {'' if ok is None else ('yes' if ok else 'NO')}")
    result = {"benchmark": "aibo", "quick": args.quick, "realtime_priority": args.realtime_priority, "machine": platform.platform(),
              "python": platform.python_version(), "frame_timing": timing, "baseline_timer": base,
              "mock_throughput": throughput, "goals": goals}
    write_json(args.json, result)
    return 0


if __name__ == "__main__":
    sys.exit(main())
