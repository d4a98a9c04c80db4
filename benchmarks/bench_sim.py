"""Benchmark the simulated AIBO without ROS: real-time factor of the gait runner next to the bare physics.

1. Bare physics (baseline, same run): the ERS-7 model standing with its servo targets held, stepSimulation only
   (1 kHz steps), no Python work between steps. Steps per second and the real-time factor it allows.
2. Gait runner: sim_bridge.runner.run_gait (trot, tuned mapping): LocomotionController at 200 Hz, 12 servo
   targets every 5 ms (one motor-array call), foot contacts, trunk pose and joint power read every tick.
   Real-time factor = simulated time / wall time, and its ratio to the bare physics.
3. The controller alone (LocomotionController.step at 200 Hz), for the breakdown.
Wall-clock rates are noisy on a shared machine; the CPU-time column (process_time) is less so.
Goal (issue 5): gait runner >= 20x real time.
Usage: python benchmarks/bench_sim.py [--json PATH] [--quick]
"""
from __future__ import annotations

import platform
import sys
import time
from pathlib import Path

from cpg_core.controller import LocomotionController
from sim_bridge.physics import AiboSim
from sim_bridge.runner import run_gait, runner_defaults

sys.path.insert(0, str(Path(__file__).resolve().parent))   # run as a file or imported: the benchmarks' helpers
from results import bench_arguments, write_json  # noqa: E402

RTF_GOAL = 20.0


def bare_physics(steps: int) -> dict:
    with AiboSim() as sim:
        sim.reset()
        start, cpu = time.perf_counter(), time.process_time()
        sim.step(steps)
        wall, cpu = time.perf_counter() - start, time.process_time() - cpu
        return {"steps": steps, "wall_s": wall, "cpu_s": cpu, "steps_per_s": steps / wall,
                "cpu_us_per_step": cpu / steps * 1e6, "rtf": steps * sim.dt / wall, "rtf_cpu": steps * sim.dt / cpu}


def gait_runner(duration_s: float, gait: str = "trot") -> dict:
    cpu = time.process_time()
    m = run_gait(gait, duration_s)
    cpu = time.process_time() - cpu  # includes set-up and settling; wall_s is the gait loop alone
    return {"gait": gait, "mapping": m.mapping, "sim_s": m.duration_s, "wall_s": m.wall_time_s, "cpu_s": cpu,
            "rtf": m.duration_s / m.wall_time_s, "rtf_cpu": m.duration_s / cpu, "fell": m.fell}


def controller_only(ticks: int, rate_hz: float) -> dict:
    ctrl = LocomotionController(gait="trot", mapping=runner_defaults()["mapping"])
    start = time.perf_counter()
    for _ in range(ticks):
        ctrl.step(1.0 / rate_hz)
    wall = time.perf_counter() - start
    return {"ticks": ticks, "us_per_tick": wall / ticks * 1e6, "rtf": ticks / rate_hz / wall}


def main(argv: list[str] | None = None) -> int:
    args = bench_arguments(__doc__, argv)
    sim_s = 1.0 if args.quick else 30.0
    rate = float(runner_defaults()["controller_rate_hz"])
    bare = bare_physics(int(sim_s * 1000))
    runner = gait_runner(sim_s)
    ctrl = controller_only(int(sim_s * rate), rate)
    result = {
        "benchmark": "sim", "quick": args.quick, "python": platform.python_version(),
        "bare_physics": bare, "gait_runner": runner, "controller_only": ctrl,
        "runner_vs_bare": runner["rtf"] / bare["rtf"],
        "goal_rtf": RTF_GOAL, "goal_met": runner["rtf"] >= RTF_GOAL,
    }
    rows = [("bare physics (baseline), 1 kHz", f"{bare['steps_per_s']:.0f} steps/s", f"{bare['rtf']:.1f}x",
             f"{bare['rtf_cpu']:.1f}x ({bare['cpu_us_per_step']:.0f} us/step)"),
            (f"gait runner ({runner['gait']}, CPG {rate:.0f} Hz)", f"{runner['sim_s']:.0f} s in {runner['wall_s']:.1f} s",
             f"{runner['rtf']:.1f}x", f"{runner['rtf_cpu']:.1f}x"),
            ("controller alone", f"{ctrl['us_per_tick']:.0f} us/tick", f"{ctrl['rtf']:.0f}x", "")]
    width = max(len(r[0]) for r in rows)
    print(f"{'':{width}}  {'rate':>22}  {'real-time (wall)':>16}  {'real-time (CPU)':>24}")
    for name, rate_s, rtf, rtf_cpu in rows:
        print(f"{name:{width}}  {rate_s:>22}  {rtf:>16}  {rtf_cpu:>24}")
    print(f"runner / bare physics = {result['runner_vs_bare']:.2f}; goal runner >= {RTF_GOAL:.0f}x: "
          f"{'met' if result['goal_met'] else 'NOT met'}")
    write_json(args.json, result)
    return 0


if __name__ == "__main__":
    sys.exit(main())
