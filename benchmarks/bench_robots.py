"""Benchmark every robot profile's simulation: the gait runner's real-time factor next to bare PyBullet stepping.

Per robot (the ERS-7's generated URDF, pybullet_data's A1 and Mini Cheetah), in the same run:
1. Bare PyBullet (baseline): the robot's URDF loaded with pb.loadURDF and nothing else (PyBullet's defaults, the
   physics config's 1 kHz step), stepSimulation only: what PyBullet costs for that URDF.
2. Simulator model: the same URDF as sim_bridge.physics.AiboSim builds it (servo targets held, the config's
   solver), stepSimulation only.
3. Gait runner: sim_bridge.runner.run_gait (trot with the profile's own mapping; CPG at 200 Hz, targets every
   5 ms, contacts, pose and joint power read every tick). Real-time factor = simulated time / wall time.
Wall-clock rates are noisy on a shared machine; the CPU-time columns (process_time) are less so.
Usage: python benchmarks/bench_robots.py [--json PATH] [--quick]
"""
from __future__ import annotations

import platform
import sys
import time
from pathlib import Path

import pybullet as pb

from cpg_core.config import load_yaml
from sim_bridge.physics import AiboSim
from sim_bridge.runner import run_gait

sys.path.insert(0, str(Path(__file__).resolve().parent))   # run as a file or imported: the benchmarks' helpers
from results import bench_arguments, write_json  # noqa: E402

ROBOTS = ("aibo_ers7", "a1", "mini_cheetah")


def timed_steps(client: int, steps: int, dt: float) -> dict:
    start, cpu = time.perf_counter(), time.process_time()
    for _ in range(steps):
        pb.stepSimulation(physicsClientId=client)
    wall, cpu = time.perf_counter() - start, time.process_time() - cpu
    return {"steps": steps, "wall_s": wall, "cpu_s": cpu, "rtf": steps * dt / wall, "rtf_cpu": steps * dt / cpu}


def bare_pybullet(urdf: str, steps: int, dt: float) -> dict:
    """The URDF on a plane with PyBullet's defaults (motors at their default velocity hold), 1 kHz."""
    client = pb.connect(pb.DIRECT)
    try:
        pb.setGravity(0, 0, -9.81, physicsClientId=client)
        pb.setPhysicsEngineParameter(fixedTimeStep=dt, physicsClientId=client)
        pb.createMultiBody(0, pb.createCollisionShape(pb.GEOM_PLANE, physicsClientId=client), physicsClientId=client)
        pb.loadURDF(urdf, [0, 0, 0.5], physicsClientId=client)
        return timed_steps(client, steps, dt)
    finally:
        pb.disconnect(physicsClientId=client)


def sim_model(robot: str, steps: int) -> dict:
    with AiboSim(robot) as sim:
        sim.reset()
        return timed_steps(sim.client_id, steps, sim.dt)


def gait_runner(robot: str, duration_s: float) -> dict:
    cpu = time.process_time()
    m = run_gait("trot", duration_s, profile=robot)
    cpu = time.process_time() - cpu   # includes set-up and settling; wall_s is the gait loop alone
    return {"mapping": m.mapping, "sim_s": m.duration_s, "wall_s": m.wall_time_s, "cpu_s": cpu,
            "rtf": m.duration_s / m.wall_time_s, "rtf_cpu": m.duration_s / cpu, "fell": m.fell}


def main(argv: list[str] | None = None) -> int:
    args = bench_arguments(__doc__ or "", argv)
    sim_s = 1.0 if args.quick else 10.0
    dt = float(load_yaml("sim_physics.yaml")["physics"]["timestep_s"])
    results = {}
    for robot in ROBOTS:
        with AiboSim(robot) as probe:
            urdf = str(probe._urdf_path)
        steps = int(round(sim_s / dt))
        results[robot] = {"urdf": urdf, "bare_pybullet": bare_pybullet(urdf, steps, dt),
                          "sim_model": sim_model(robot, steps), "gait_runner": gait_runner(robot, sim_s)}
        for key, rtf in (("runner_vs_bare", "rtf"), ("runner_vs_bare_cpu", "rtf_cpu")):
            results[robot][key] = results[robot]["gait_runner"][rtf] / results[robot]["bare_pybullet"][rtf]
    result = {"benchmark": "robots", "quick": args.quick, "python": platform.python_version(),
              "timestep_s": dt, "results": results}
    head = ("robot", "bare PyBullet", "sim model", "gait runner (trot)", "runner / bare (CPU)")
    print(f"real-time factor at {1 / dt:.0f} Hz physics, wall (CPU), {sim_s:g} simulated s each")
    print(f"{head[0]:<14}{head[1]:>20}{head[2]:>20}{head[3]:>24}{head[4]:>22}")
    for robot, r in results.items():
        cells = [f"{r[k]['rtf']:.1f}x ({r[k]['rtf_cpu']:.1f}x)" for k in ("bare_pybullet", "sim_model", "gait_runner")]
        fell = " FELL" if r["gait_runner"]["fell"] else ""
        ratio = f"{r['runner_vs_bare']:.2f} ({r['runner_vs_bare_cpu']:.2f})"
        print(f"{robot:<14}{cells[0]:>20}{cells[1]:>20}{cells[2] + fell:>24}{ratio:>22}")
    write_json(args.json, result)
    return 0


if __name__ == "__main__":
    sys.exit(main())
