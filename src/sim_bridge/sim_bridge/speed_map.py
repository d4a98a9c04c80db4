"""``sim_speed_map``: measure each gait's speed map in the simulator and write config/speed_map_<mapping>.yaml.

    sim_speed_map --mapping sim_tuned --out config/speed_map_sim_tuned.yaml

At every point (frequency, stride) of a gait's speed path (config/steering.yaml), with the sans-ROS runner:
1. yaw gain: two open-loop runs with turn differential +d and -d; gain = difference of their yaw rates / 2d
   (the gait's own drift cancels);
2. forward speed with the heading held closed loop on the simulated yaw (the speed along the heading the robot
   keeps, which is what cmd_vel asks for), using that gain.
The file says how it was made; cpg_core.steering reads it. Never edit the numbers by hand: rerun this.
"""
from __future__ import annotations

import argparse
import datetime as _dt
import math
import os
import sys
from typing import Sequence

import numpy as np
import yaml

from cpg_core.steering import GaitSpeedMap, load_steering_config

from .drive import Drive
from .physics import AiboSim
from .runner import run_gait, runner_defaults

MIN_GAIN = 0.02   # rad/s per unit: below this (or negative) the point cannot steer; it is reported, not used


def _point(gait: str, frequency_hz: float, stride: float, yaw_gain: float) -> dict[str, GaitSpeedMap]:
    """A one-point speed map: every speed command runs this frequency and stride."""
    one = np.array
    return {gait: GaitSpeedMap(gait, one([frequency_hz]), one([stride]), one([0.0]), one([yaw_gain]))}


def measure_point(gait: str, mapping: str, frequency_hz: float, stride: float, duration_s: float,
                  differential: float, friction: float | None, sim: AiboSim) -> dict:
    rates = []
    for d in (differential, -differential):   # unit gain: the yaw-rate command is the differential
        def command(t: float, d: float = d) -> tuple[float, float]:
            return 1e-3, d
        m = run_gait(gait, duration_s, mapping=mapping, friction=friction, sim=sim,
                     drive=Drive(command, closed_loop=False,
                                 speed_map=_point(gait, frequency_hz, stride, 1.0)))
        rates.append(math.radians(m.heading_drift_deg) / m.window_s if m.window_s > 0 and not m.fell else 0.0)
    gain = (rates[0] - rates[1]) / (2 * differential)
    m = run_gait(gait, duration_s, mapping=mapping, friction=friction, sim=sim,
                 drive=Drive(lambda t: (1e-3, 0.0), closed_loop=True,
                             speed_map=_point(gait, frequency_hz, stride, max(gain, MIN_GAIN))))
    return {"frequency_hz": float(frequency_hz), "stride": float(stride),
            "speed_mps": round(0.0 if m.fell else float(m.forward_speed_mps), 4),
            "yaw_gain_rad_s": round(float(gain), 4),
            "heading_held_deg": round(float(m.heading_drift_deg), 1),
            "yaw_rates_rad_s": [round(r, 4) for r in rates], "fell": bool(m.fell)}


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description="Measure the speed map of the steerable gaits in the simulator.")
    parser.add_argument("--mapping", default=runner_defaults()["mapping"])
    parser.add_argument("--gaits", nargs="+", default=None, help="default: every steerable gait")
    parser.add_argument("--duration", type=float, default=8.0, help="simulated s per run (3 s warm-up)")
    parser.add_argument("--turn-differential", type=float, default=0.25)
    parser.add_argument("--friction", type=float, default=None)
    parser.add_argument("--out", default=None, help="output YAML (default: print)")
    parser.add_argument("--update", action="store_true",
                        help="keep the other gaits of an existing --out file (each gait records its command)")
    args = parser.parse_args(argv)
    cfg = load_steering_config(mapping=args.mapping)   # with the mapping's own paths (steering.yaml `mappings`)
    gaits_to_measure = args.gaits or sorted(cfg.gaits)
    sim = AiboSim(friction=args.friction)
    command = "sim_speed_map " + " ".join(sys.argv[1:] if argv is None else argv)
    stamp = f"{command} on {_dt.date.today().isoformat()}"
    gaits = {}
    if args.update and args.out and os.path.exists(args.out):
        with open(args.out, encoding="utf-8") as existing:
            gaits = dict((yaml.safe_load(existing) or {}).get("gaits", {}))
    try:
        for gait in gaits_to_measure:
            points = []
            for f, s in cfg.for_gait(gait).path:
                p = measure_point(gait, args.mapping, f, s, args.duration, args.turn_differential, args.friction, sim)
                print(f"# {gait} {f:.2f} Hz stride {s:.2f}: {p['speed_mps']:+.3f} m/s (heading held "
                      f"{p['heading_held_deg']:+.1f} deg), yaw gain {p['yaw_gain_rad_s']:+.3f} rad/s"
                      f"{' FELL' if p['fell'] else ''}", file=sys.stderr, flush=True)
                if p["yaw_gain_rad_s"] >= MIN_GAIN and not p["fell"]:
                    points.append(p)
                else:
                    print(f"#   dropped: {'fell' if p['fell'] else 'turn gain too small or of the wrong sign'}",
                          file=sys.stderr, flush=True)
            gaits[gait] = {"measured_by": stamp, "path": points}
    finally:
        sim.close()
    header = (f"# Speed map of mapping '{args.mapping}', measured in the simulator by:\n#   {command}\n"
              f"# on {_dt.date.today().isoformat()} ({args.duration:g} s runs, 3 s warm-up, friction "
              f"{sim.friction:g}). GENERATED: do not edit, rerun the command.\n"
              "# Per point of the gait's path (config/steering.yaml): speed_mps with the heading held (closed loop),\n"
              "# yaw_gain_rad_s = yaw rate per unit turn differential (open loop, +-d runs: yaw_rates_rad_s),\n"
              "# heading_held_deg = heading change over the judged window of the closed-loop run.\n"
              "# Points that fell or could not turn the commanded way are left out. Each gait says which\n"
              "# command measured it (measured_by; --update re-measures some gaits and keeps the others).\n")
    text = header + yaml.safe_dump({"mapping": args.mapping, "gaits": gaits}, sort_keys=False,
                                   default_flow_style=None, width=120)
    if args.out:
        with open(args.out, "w", encoding="utf-8") as out:
            out.write(text)
        print(f"wrote {args.out}", file=sys.stderr)
    else:
        print(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
