"""``sim_speed_map``: measure each gait's speed map in the simulator and write config/speed_map_<mapping>.yaml.

    sim_speed_map --mapping sim_tuned --out config/speed_map_sim_tuned.yaml

Per gait (the gaits of config/steering.yaml), with the sans-ROS runner:
1. yaw gain per frequency: two open-loop runs at full stride with turn differential +d and -d; the gain is the
   difference of their yaw rates / 2d (so the gait's own drift cancels);
2. forward speed over frequency x stride with the heading held closed loop on the simulated yaw (the speed
   along the heading the robot keeps, which is what cmd_vel asks for).
The file says how it was made; cpg_core.steering reads it. Never edit the numbers by hand: rerun this.
"""
from __future__ import annotations

import argparse
import datetime as _dt
import math
import sys
from typing import Sequence

import numpy as np
import yaml

from cpg_core.steering import GaitSpeedMap, load_steering_config

from .drive import Drive
from .physics import AiboSim
from .runner import run_gait, runner_defaults


def _cell(gait: str, frequency_hz: float, stride: float, yaw_gain: float) -> dict[str, GaitSpeedMap]:
    """A one-cell speed map: every speed command runs this frequency and stride."""
    return {gait: GaitSpeedMap(gait, frequency_hz, np.array([frequency_hz]), np.array([stride]),
                               np.zeros((1, 1)), np.array([yaw_gain]))}


def measure_gait(gait: str, mapping: str, frequencies: Sequence[float], strides: Sequence[float],
                 base_frequency_hz: float, duration_s: float, turn_differential: float, friction: float | None,
                 sim: AiboSim, full_grid: bool = False, log=sys.stderr) -> dict:
    """Yaw gains and speeds of one gait; only the cells on the plan's path unless full_grid (others None)."""
    gains = []
    for f in frequencies:   # 1. yaw gain: differential +-d open loop (a unit-gain cell: yaw command = differential)
        rates = []
        for d in (turn_differential, -turn_differential):
            m = run_gait(gait, duration_s, mapping=mapping, friction=friction, sim=sim,
                         drive=Drive(lambda t, d=d: (1e-3, d), closed_loop=False, speed_map=_cell(gait, f, 1.0, 1.0)))
            rates.append(math.radians(m.heading_drift_deg) / m.window_s if m.window_s > 0 and not m.fell else 0.0)
        gains.append(max((rates[0] - rates[1]) / (2 * turn_differential), 0.05))
        print(f"# {gait} {f:.2f} Hz: yaw rate {rates[0]:+.3f} / {rates[1]:+.3f} rad/s at differential "
              f"+-{turn_differential:g} -> gain {gains[-1]:.3f} rad/s", file=log, flush=True)
    speeds = np.full((len(frequencies), len(strides)), np.nan)
    base = int(np.argmin(np.abs(np.asarray(frequencies) - base_frequency_hz)))
    for i, f in enumerate(frequencies):   # 2. speed with the heading held
        for k, s in enumerate(strides):
            on_path = i == base or (i > base and k == len(strides) - 1)
            if not (on_path or full_grid):
                continue
            m = run_gait(gait, duration_s, mapping=mapping, friction=friction, sim=sim,
                         drive=Drive(lambda t: (1e-3, 0.0), closed_loop=True, speed_map=_cell(gait, f, s, gains[i])))
            speeds[i, k] = 0.0 if m.fell else m.forward_speed_mps
            print(f"# {gait} {f:.2f} Hz stride {s:.2f}: {speeds[i, k]:+.3f} m/s, heading {m.heading_drift_deg:+.1f} "
                  f"deg{' FELL' if m.fell else ''}", file=log, flush=True)
    return {"frequencies_hz": [float(f) for f in frequencies], "strides": [float(s) for s in strides],
            "speed_mps": [[None if v != v else round(float(v), 4) for v in row] for row in speeds],
            "yaw_gain_rad_s": [round(float(g), 4) for g in gains]}


def main(argv: Sequence[str] | None = None) -> int:
    cfg = load_steering_config()
    parser = argparse.ArgumentParser(description="Measure the speed map of the steerable gaits in the simulator.")
    parser.add_argument("--mapping", default=runner_defaults()["mapping"])
    parser.add_argument("--gaits", nargs="+", default=sorted(cfg.gaits))
    parser.add_argument("--frequencies", type=float, nargs="+", default=[1.5, 2.0, 2.5, 3.0], help="Hz")
    parser.add_argument("--strides", type=float, nargs="+", default=[0.0, 0.25, 0.5, 0.75, 1.0, 1.25])
    parser.add_argument("--base-frequency", type=float, default=None,
                        help="Hz where the stride grows (default: the mapping's frequency)")
    parser.add_argument("--duration", type=float, default=12.0, help="simulated s per run (3 s warm-up)")
    parser.add_argument("--turn-differential", type=float, default=0.25)
    parser.add_argument("--friction", type=float, default=None)
    parser.add_argument("--full-grid", action="store_true", help="measure every cell, not only the plan's path")
    parser.add_argument("--out", default=None, help="output YAML (default: print)")
    args = parser.parse_args(argv)
    from cpg_core.mapping import load_mapping
    sim = AiboSim(friction=args.friction)
    try:
        mapping = load_mapping(args.mapping, sim.profile)
        gaits = {}
        for gait in args.gaits:
            base = args.base_frequency or mapping.for_gait(gait).frequency_hz
            data = measure_gait(gait, args.mapping, args.frequencies, args.strides, base, args.duration,
                                args.turn_differential, args.friction, sim, args.full_grid)
            gaits[gait] = {"base_frequency_hz": float(base), **data}
    finally:
        sim.close()
    command = "sim_speed_map " + " ".join(sys.argv[1:] if argv is None else argv)
    header = (f"# Speed map of mapping '{args.mapping}', measured in the simulator by:\n#   {command}\n"
              f"# on {_dt.date.today().isoformat()} ({args.duration:g} s runs, 3 s warm-up, friction "
              f"{sim.friction:g}). GENERATED: do not edit, rerun the command.\n"
              "# speed_mps[i][k]: forward speed at frequencies_hz[i], strides[k] with the heading held (closed loop;\n"
              "# null = not on the plan's path: stride at the base frequency, then frequency at full stride);\n"
              "# yaw_gain_rad_s[i]: yaw rate per unit turn differential at full stride (open loop, +-d runs).\n")
    text = header + yaml.safe_dump({"mapping": args.mapping, "gaits": gaits}, sort_keys=False,
                                   default_flow_style=None, width=120)
    if args.out:
        with open(args.out, "w", encoding="utf-8") as f:
            f.write(text)
        print(f"wrote {args.out}", file=sys.stderr)
    else:
        print(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
