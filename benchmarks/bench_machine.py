"""How well can this machine keep time? The context for every absolute timing goal in the other benchmarks.

1. Busy loop: a single thread reading the clock as fast as it can for a few seconds, with nothing else to do.
   Every gap between two reads longer than 2 ms is time the process was not running (the OS or, on a virtual
   machine, the host took the CPU away). No program on the machine can be more punctual than this.
2. Sleep overshoot: time.sleep(32 ms) (one URBI frame) repeated; how late each wake-up is.
Usage: python benchmarks/bench_machine.py [--json PATH] [--quick]
"""
from __future__ import annotations

import os
import platform
import sys
import time

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))   # run as a file or imported: the helpers
from results import bench_parser, write_json  # noqa: E402

GAP_S = 0.002


def busy_loop_gaps(seconds: float) -> dict:
    gaps = []
    last = start = time.perf_counter()
    while last - start < seconds:
        now = time.perf_counter()
        if now - last > GAP_S:
            gaps.append(now - last)
        last = now
    g = np.sort(np.asarray(gaps)) * 1e3
    return {"seconds": seconds, "gaps_over_2ms": int(g.size), "gaps_over_10ms": int(np.sum(g > 10)),
            "largest_gap_ms": float(g[-1]) if g.size else 0.0, "frozen_fraction": float(g.sum() / 1e3 / seconds)}


def sleep_overshoot(period_s: float, count: int) -> dict:
    late = []
    for _ in range(count):
        t = time.perf_counter()
        time.sleep(period_s)
        late.append(time.perf_counter() - t - period_s)
    ms = np.asarray(late) * 1e3
    return {"period_ms": period_s * 1e3, "count": count, "p50_ms": float(np.percentile(ms, 50)),
            "p99_ms": float(np.percentile(ms, 99)), "max_ms": float(ms.max())}


def main(argv: list[str] | None = None) -> int:
    parser = bench_parser(__doc__, "1.5 s busy loop and 50 sleeps (a smoke check)")
    args = parser.parse_args(argv)
    busy = busy_loop_gaps(1.5 if args.quick else 10.0)
    sleep = sleep_overshoot(0.032, 50 if args.quick else 300)
    print(f"machine: {platform.machine()}, {os.cpu_count()} CPUs, load average {os.getloadavg()[0]:.2f}")
    print(f"busy loop {busy['seconds']:.0f} s: {busy['gaps_over_2ms']} stalls > 2 ms, {busy['gaps_over_10ms']} > 10 ms, "
          f"largest {busy['largest_gap_ms']:.1f} ms, {100 * busy['frozen_fraction']:.2f} % of the time not running")
    print(f"sleep(32 ms) x {sleep['count']}: late by p50 {sleep['p50_ms']:.3f} ms, p99 {sleep['p99_ms']:.3f} ms, "
          f"max {sleep['max_ms']:.3f} ms")
    print("(absolute latency goals below about the largest stall cannot be met by any process on this machine)")
    write_json(args.json, {"benchmark": "machine", "quick": args.quick, "cpus": os.cpu_count(), "busy_loop": busy,
                           "sleep_overshoot": sleep, "load_average": os.getloadavg()[0]})
    return 0


if __name__ == "__main__":
    sys.exit(main())
