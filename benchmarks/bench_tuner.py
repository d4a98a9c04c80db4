"""Benchmark the gait tuner: trials per hour with 1 and 2 workers, and the runner's cost next to bare PyBullet.

1. Runner overhead (same run, same simulator, CPU time): sim_bridge.runner.run_gait (trot, tuned mapping) against
   bare stepping of the same model with the same joint targets: the targets the runner's controller produced,
   applied with one motor-array call per 5 ms and stepSimulation, nothing read back. Twice: with the controller
   in the loop (a single run) and replaying its cached targets (what the tuner does for every condition after
   the first at one command). All include the reset (settling), interleaved, median taken. Goal: <= 1.10 x bare.
2. Tuner throughput: `tune_gait` (the installed command) on a small fixed search space around the tuned trot
   (nothing falls, so every trial costs the same), --workers 1 and then --workers 2 for the same time, each on a
   fresh journal study. Trials per hour over the optimisation phase (first trial start -> last trial end), and
   the ratio. Goal: 2 workers >= 1.7 x one. On a shared 2-core machine the second worker competes with everyone.
Usage: python benchmarks/bench_tuner.py [--json PATH] [--quick]
"""
from __future__ import annotations

import json
import os
import platform
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import optuna
import yaml

from cpg_core.mapping import load_mapping
from sim_bridge.physics import AiboSim
from sim_bridge.runner import controller_trace, physics_steps_per_tick, run_gait, runner_defaults
from sim_bridge.tuning.study import FINISHED, JOURNAL_NAME, open_storage

sys.path.insert(0, str(Path(__file__).resolve().parent))   # run as a file or imported: the benchmarks' helpers
from results import bench_arguments, write_json  # noqa: E402

OVERHEAD_GOAL = 0.10
SPEEDUP_GOAL = 1.7
ROOT = Path(__file__).resolve().parent.parent

BENCH_SPACE = {
    "study": "bench", "gait": "trot", "base_mapping": "sim_tuned", "output_mapping": "bench_tuned",
    "parameters": [
        {"name": "hind_knee_lead", "paths": ["gaits.trot.legs.RH.j3.lead_cycles", "gaits.trot.legs.LH.j3.lead_cycles"],
         "low": 0.03, "high": 0.07, "knots": {"frequency_hz": [1.8, 2.2]}},
        {"name": "hind_knee_centre", "paths": ["gaits.trot.legs.RH.j3.centre_deg", "gaits.trot.legs.LH.j3.centre_deg"],
         "low": 68.0, "high": 72.0}],
    "conditions": {"frequency_hz": [2.0], "friction": [0.9], "mass_scale": [1.0], "seeds": [0, 1],
                   "duration_s": 3.0, "warmup_s": 1.0},
    "objective": {"max_lag_error_cycles": 0.5, "max_roll_pitch_rms_deg": 20.0},
    "prune": {"screen_s": 0},
}


def runner_overhead(duration_s: float, repeats: int) -> dict:
    defaults = runner_defaults()
    with AiboSim() as sim:
        substeps = physics_steps_per_tick(float(defaults["controller_rate_hz"]), sim.dt)
        control_dt = substeps * sim.dt
        mapping = load_mapping(defaults["mapping"], sim.profile)
        trace = controller_trace("trot", int(round(duration_s / control_dt)), control_dt, mapping, sim.profile)

        def bare() -> float:
            cpu = time.process_time()
            sim.reset(positions=trace.positions[0], seed=0)
            for q in trace.positions:
                sim.apply_targets(q)
                sim.step(substeps)
            return time.process_time() - cpu

        def runner() -> float:
            cpu = time.process_time()
            run_gait("trot", duration_s, mapping=mapping, sim=sim, seed=0)
            return time.process_time() - cpu

        def replay() -> float:
            cpu = time.process_time()
            run_gait("trot", duration_s, sim=sim, seed=0, trace=trace)
            return time.process_time() - cpu

        def controller() -> float:
            cpu = time.process_time()
            controller_trace("trot", len(trace.positions), control_dt, mapping, sim.profile)
            return time.process_time() - cpu

        runner()   # warm caches (imports, parsed config, first-call costs) before measuring
        times: dict[str, list[float]] = {"bare": [], "runner": [], "replay": [], "controller": []}
        for _ in range(repeats):   # interleaved, so a load change hits all of them alike
            for name, f in (("bare", bare), ("runner", runner), ("replay", replay), ("controller", controller)):
                times[name].append(f())
    med = {k: statistics.median(v) for k, v in times.items()}
    return {"sim_s_per_run": duration_s, "repeats": repeats, "cpu_s": times,
            "cpu_per_sim_s": {k: v / duration_s for k, v in med.items()},
            "overhead": med["runner"] / med["bare"] - 1.0, "overhead_replay": med["replay"] / med["bare"] - 1.0}


def tuner_throughput(workers: int, seconds: float, workdir: Path, quick: bool = False) -> dict:
    space = workdir / f"bench_{workers}.yaml"
    spec = json.loads(json.dumps(BENCH_SPACE))
    if quick:   # a smoke check: one short trial per worker
        spec["conditions"].update(seeds=[0], duration_s=1.0, warmup_s=0.5)
    space.write_text(yaml.safe_dump(spec, sort_keys=False))
    report = workdir / f"report_{workers}"
    exe = ROOT / "install" / "sim_bridge" / "lib" / "sim_bridge" / "tune_gait"
    budget = ["--trials", str(workers)] if quick else ["--timeout", str(seconds)]
    cmd = [str(exe), str(space), "--workers", str(workers), *budget, "--report", str(report),
           "--output", str(workdir / f"mapping_{workers}.yaml"), "--no-progress", "--no-plots"]
    wall = time.perf_counter()
    out = subprocess.run(cmd, capture_output=True, text=True, timeout=seconds + 300)
    wall = time.perf_counter() - wall
    if out.returncode != 0:
        raise RuntimeError(f"tune_gait failed: {out.stderr[-2000:]}")
    trials = optuna.load_study(study_name="bench", storage=open_storage(str(report / JOURNAL_NAME))).get_trials()
    done = [t for t in trials if t.state in FINISHED]
    span = (max(t.datetime_complete for t in done) - min(t.datetime_start for t in done)).total_seconds()
    return {"workers": workers, "timeout_s": seconds, "command_wall_s": wall, "finished_trials": len(done),
            "pruned": sum(t.state.name == "PRUNED" for t in done), "span_s": span,
            "trials_per_hour": len(done) / span * 3600.0 if span > 0 else float("nan")}


def main(argv: list[str] | None = None) -> int:
    args = bench_arguments(__doc__, argv)
    overhead = runner_overhead(1.0 if args.quick else 10.0, 1 if args.quick else 5)
    seconds = 120.0
    with tempfile.TemporaryDirectory(prefix="bench_tuner_") as tmp:
        one = tuner_throughput(1, seconds, Path(tmp), args.quick)
        two = tuner_throughput(2, seconds, Path(tmp), args.quick)
    speedup = two["trials_per_hour"] / one["trials_per_hour"]
    result = {"benchmark": "tuner", "quick": args.quick, "python": platform.python_version(),
              "cpus": os.cpu_count(), "load_average": os.getloadavg(), "runner_overhead": overhead,
              "tuner_1_worker": one, "tuner_2_workers": two, "speedup_2_vs_1": speedup,
              "goal_overhead": OVERHEAD_GOAL, "goal_overhead_met": overhead["overhead"] <= OVERHEAD_GOAL,
              "goal_speedup": SPEEDUP_GOAL, "goal_speedup_met": speedup >= SPEEDUP_GOAL}
    cps = overhead["cpu_per_sim_s"]
    print(f"{'measurement':48}  {'value':>22}  {'baseline (same run)':>30}")
    print(f"{'runner CPU per simulated s (trot, controller in loop)':48}  {cps['runner'] * 1e3:>19.1f} ms  "
          f"{'bare stepping ' + format(cps['bare'] * 1e3, '.1f') + ' ms':>30}")
    print(f"{'  overhead over bare stepping':48}  {overhead['overhead'] * 100:>20.1f} %  "
          f"{'goal <= ' + format(OVERHEAD_GOAL * 100, '.0f') + ' %':>30}")
    print(f"{'  of which the controller (CPG RK4 + mapping)':48}  {cps['controller'] * 1e3:>19.1f} ms  "
          f"{format(cps['controller'] / cps['bare'] * 100, '.1f') + ' % of bare stepping':>30}")
    print(f"{'runner replaying cached targets (tuner)':48}  {cps['replay'] * 1e3:>19.1f} ms  "
          f"{'bare stepping ' + format(cps['bare'] * 1e3, '.1f') + ' ms':>30}")
    print(f"{'  overhead over bare stepping':48}  {overhead['overhead_replay'] * 100:>20.1f} %  "
          f"{'goal <= ' + format(OVERHEAD_GOAL * 100, '.0f') + ' %':>30}")
    for r in (one, two):
        print(f"{'tune_gait, ' + str(r['workers']) + ' worker(s)':48}  {r['trials_per_hour']:>13.0f} trials/h  "
              f"{str(r['finished_trials']) + ' trials in ' + format(r['span_s'], '.0f') + ' s':>30}")
    print(f"{'2 workers / 1 worker':48}  {speedup:>21.2f}x  {'goal >= ' + format(SPEEDUP_GOAL, '.1f') + 'x':>30}")
    print(f"load average during the run: {' / '.join(f'{x:.1f}' for x in os.getloadavg())} on {os.cpu_count()} CPUs")
    write_json(args.json, result)
    return 0


if __name__ == "__main__":
    sys.exit(main())
