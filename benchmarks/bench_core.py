"""Benchmark cpg_core: one controller tick (12-oscillator RK4 step + joint mapping) and batched integration.

The tick is compared with a straightforward per-oscillator pure-Python implementation of the same equations,
measured in the same run. Goals (see the issue): median tick <= 50 us; batch >= 5e6 oscillator-steps/s, B >= 1024.
Usage: python benchmarks/bench_core.py [--json PATH] [--quick]
"""
from __future__ import annotations

import math
import os
import platform
import statistics
import sys
import time
from pathlib import Path

# The kernel's matrix products are tiny ((B, N) x (N, N)); BLAS worker threads only add contention on a shared
# machine. Measure single-threaded unless the caller chose otherwise (recorded in the JSON).
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import numpy as np  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
try:
    import cpg_core  # noqa: F401  (installed tree)
except ImportError:  # running from a checkout without the workspace environment
    sys.path.insert(0, str(ROOT / "src" / "cpg_core"))
from cpg_core import LocomotionController, body_network, load_gait_table, load_network_config  # noqa: E402

sys.path.insert(0, str(ROOT / "benchmarks"))   # run as a file or imported: the benchmarks' helpers
from results import bench_parser, write_json  # noqa: E402

TICK_GOAL_US = 50.0
BATCH_GOAL = 5e6


class PurePythonController:
    """The baseline: the controller's network and mapping written as plain loops over oscillators and edges."""

    def __init__(self, ctrl: LocomotionController) -> None:
        net = ctrl.network
        self.n = net.n
        self.w = net.omega.tolist()
        self.lam = net.coupling.tolist()
        self.dphi = net.phase_offsets.tolist()
        self.R = net.amplitude.tolist()
        self.mu = net.mu.tolist()
        self.d = net.damping.tolist()
        self.theta = net.theta.tolist()
        self.r = net.r.tolist()
        self.rd = net.rdot.tolist()
        centre, signed_gain = ctrl._blend.in_force(0.0)   # the gait's mapping, no switch under way
        self.centre = centre.tolist()
        self.gain = signed_gain.tolist()
        self.rref = ctrl.config.aibo.amplitude_ref
        self.lower = ctrl.profile.lower.tolist()
        self.upper = ctrl.profile.upper.tolist()

    def f(self, theta, r, rd):
        n = self.n
        dth, dr, drd = [0.0] * n, [0.0] * n, [0.0] * n
        for i in range(n):
            acc = self.w[i]
            for j in range(n):
                if self.lam[i][j] != 0.0:
                    acc += self.lam[i][j] * math.sin(theta[j] - theta[i] - self.dphi[i][j])
            dth[i] = acc
            dr[i] = rd[i]
            drd[i] = self.mu[i] ** 2 * (self.R[i] - r[i]) - self.d[i] * self.mu[i] * rd[i]
        return dth, dr, drd

    def step(self, h: float):
        th, r, rd = self.theta, self.r, self.rd
        k1 = self.f(th, r, rd)
        k2 = self.f(*[[x + 0.5 * h * k for x, k in zip(s, ks)] for s, ks in zip((th, r, rd), k1)])
        k3 = self.f(*[[x + 0.5 * h * k for x, k in zip(s, ks)] for s, ks in zip((th, r, rd), k2)])
        k4 = self.f(*[[x + h * k for x, k in zip(s, ks)] for s, ks in zip((th, r, rd), k3)])
        new = []
        for c, state in enumerate((th, r, rd)):
            new.append([state[i] + h / 6.0 * (k1[c][i] + 2 * k2[c][i] + 2 * k3[c][i] + k4[c][i])
                        for i in range(self.n)])
        self.theta = [x % (2 * math.pi) for x in new[0]]
        self.r, self.rd = new[1], new[2]
        dth = self.f(self.theta, self.r, self.rd)[0]
        pos, vel, clamped = [], [], 0
        for i in range(self.n):
            s = self.r[i] * math.sin(self.theta[i]) / self.rref
            sd = (self.rd[i] * math.sin(self.theta[i]) + self.r[i] * math.cos(self.theta[i]) * dth[i]) / self.rref
            raw = self.centre[i] + self.gain[i] * s
            p = min(max(raw, self.lower[i]), self.upper[i])
            clamped += p != raw
            pos.append(p)
            vel.append(self.gain[i] * sd)
        return pos, vel, clamped


def _median_tick_us(fn, ticks: int) -> tuple[float, float]:
    for _ in range(min(200, ticks)):
        fn()
    samples = []
    clock = time.perf_counter_ns
    for _ in range(ticks):
        t0 = clock()
        fn()
        samples.append(clock() - t0)
    samples.sort()
    return statistics.median(samples) / 1e3, samples[int(0.99 * (len(samples) - 1))] / 1e3


def bench_tick(ticks: int) -> dict:
    ctrl = LocomotionController(gait="walk")
    dt = ctrl.config.max_step_s / 2          # one RK4 step per tick
    med, p99 = _median_tick_us(lambda: ctrl.step(dt), ticks)
    py = PurePythonController(LocomotionController(gait="walk"))
    # Same equations, same results: check the baseline before timing it.
    ref = LocomotionController(gait="walk")
    for _ in range(50):
        a, b = ref.step(dt), py.step(dt)
    assert np.max(np.abs(a.positions - np.array(b[0]))) < 1e-9, "baseline disagrees with the controller"
    py_med, py_p99 = _median_tick_us(lambda: py.step(dt), max(200, ticks // 10))
    # During a gait transition the set point and the dphi matrix are updated every tick as well.
    trans = LocomotionController(gait="trot")

    def switching():
        if not trans.scheduler.moving:
            trans.set_gait("pace" if trans.gait == "trot" else "trot")
        trans.step(dt)
    tr_med, tr_p99 = _median_tick_us(switching, ticks)
    return {"dt_s": dt, "ticks": ticks, "median_us": med, "p99_us": p99,
            "transition_median_us": tr_med, "transition_p99_us": tr_p99,
            "pure_python_median_us": py_med, "pure_python_p99_us": py_p99, "speedup_vs_pure_python": py_med / med,
            "goal_median_us": TICK_GOAL_US, "meets_goal": med <= TICK_GOAL_US}


def bench_batch(batch: int, n_kind: str, steps: int) -> dict:
    cfg = load_network_config()
    gait = load_gait_table()["walk"]
    if n_kind == "body":
        net = body_network(gait, cfg.body, batch=batch,
                           theta0=np.random.default_rng(1).uniform(0, 2 * math.pi, (batch, 4)))
    else:
        ctrl = LocomotionController()
        from cpg_core import OscillatorNetwork
        src = ctrl.network
        net = OscillatorNetwork(src.omega, src.coupling, src.phase_offsets, src.amplitude, src.mu, src.damping,
                                batch=batch, theta0=np.random.default_rng(1).uniform(0, 2 * math.pi, (batch, 12)))
    for _ in range(5):
        net.step(1e-3)
    t0 = time.perf_counter()
    for _ in range(steps):
        net.step(1e-3)
    elapsed = time.perf_counter() - t0
    rate = batch * net.n * steps / elapsed
    return {"network": n_kind, "batch": batch, "oscillators": net.n, "steps": steps, "seconds": elapsed,
            "oscillator_steps_per_s": rate, "goal": BATCH_GOAL, "meets_goal": rate >= BATCH_GOAL and batch >= 1024}


def main(argv: list[str] | None = None) -> int:
    parser = bench_parser(__doc__, "shorter runs, for a smoke check")
    args = parser.parse_args(argv)
    ticks = 500 if args.quick else 20000
    steps = 10 if args.quick else 400
    tick = bench_tick(ticks)
    batches = [bench_batch(b, kind, steps) for kind in ("body", "aibo") for b in (1024, 4096)]
    print(f"{'case':<44}{'median':>12}{'p99':>12}")
    print(f"{'controller tick, RK4 + mapping (numpy kernel)':<44}{tick['median_us']:>10.1f}us{tick['p99_us']:>10.1f}us")
    print(f"{'controller tick during a gait transition':<44}{tick['transition_median_us']:>10.1f}us"
          f"{tick['transition_p99_us']:>10.1f}us")
    print(f"{'pure-Python per-oscillator loop (baseline)':<44}{tick['pure_python_median_us']:>10.1f}us"
          f"{tick['pure_python_p99_us']:>10.1f}us")
    print(f"speedup vs pure Python: {tick['speedup_vs_pure_python']:.1f}x; goal median <= {TICK_GOAL_US:.0f} us: "
          f"{'met' if tick['meets_goal'] else 'NOT met'}")
    print(f"\n{'batch (RK4, dt 1 ms)':<28}{'B':>6}{'N':>4}{'osc-steps/s':>14}{'goal 5e6':>10}")
    for b in batches:
        print(f"{b['network'] + ' network':<28}{b['batch']:>6}{b['oscillators']:>4}"
              f"{b['oscillator_steps_per_s']:>14.3g}{'met' if b['meets_goal'] else 'NOT met':>10}")
    result = {"benchmark": "core", "python": platform.python_version(), "numpy": np.__version__,
              "openblas_num_threads": os.environ.get("OPENBLAS_NUM_THREADS"),
              "quick": args.quick, "tick": tick, "batch": batches}
    write_json(args.json, result)
    return 0


if __name__ == "__main__":
    sys.exit(main())
