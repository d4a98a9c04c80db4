"""Issue 14's floor table from `sim_gait_grid --profile P --json` files: one row per gait and frequency cell.

    python scripts/robot_floors.py reports/robots/a1.json reports/robots/mini_cheetah.json

Froude number = v^2 / (g * leg length), the leg length from the profile (simulation.leg_length_m). Floors:
no fall, every footfall lag within 0.05 cycle of the gait table, every foot on the ground at least 10 % of the
time (a gait on four feet: "feet" otherwise), and for the trot Froude >= 0.2 and roll/pitch RMS <= 4 deg (pace
and bound: reported, not judged).
"""
from __future__ import annotations

import argparse
import json
import math
import sys

from cpg_core.profile import load_robot_profile
from sim_bridge.metrics import GRAVITY
from sim_bridge.robot_model import sim_model

LAG_TOLERANCE = 0.05
TROT_MIN_FROUDE = 0.2
TROT_MAX_TILT_DEG = 4.0
MIN_FOOT_DUTY = 0.1          # every foot on the ground at least this fraction of the time: a gait of four feet


def misses(c: dict, froude: float) -> list[str]:
    out = []
    if c["fell"]:
        out.append("fell")
    if min((d for d in c["duty_factor"].values() if d is not None), default=0.0) < MIN_FOOT_DUTY:
        out.append("feet")
    err = c["max_lag_error"]
    if err is None or err > LAG_TOLERANCE:
        out.append("lags")
    if c["gait"] == "trot":
        if not froude >= TROT_MIN_FROUDE:
            out.append("Froude")
        if max(math.degrees(c["roll_rms_rad"] or 0), math.degrees(c["pitch_rms_rad"] or 0)) > TROT_MAX_TILT_DEG:
            out.append("tilt")
    return out


def rows(grid: dict) -> list[str]:
    profile = grid.get("profile", "aibo_ers7")
    leg = sim_model(load_robot_profile(profile)).leg_length_m or float("nan")
    out = []
    for c in grid["cells"]:
        v = c["forward_speed_mps"] if c["forward_speed_mps"] is not None else float("nan")
        froude = v * abs(v) / (GRAVITY * leg)
        duty_legs = "/".join("-" if d is None else f"{d:.2f}" for d in c["duty_factor"].values())
        lags = "/".join("-" if x is None else f"{x:.2f}" for k, x in c["footfall_lag"].items() if k != "LF")
        judged = c["gait"] in ("walk", "trot")
        miss = misses(c, froude)
        verdict = ("met" if not miss else "missed: " + ", ".join(miss)) if judged else "reported"
        err = "-" if c["max_lag_error"] is None else f"{c['max_lag_error']:.3f}"
        fell = f"at {c['fall_time_s']:.1f} s" if c["fell"] else "no"
        out.append(f"| {profile} | {c['gait']} | {c['frequency_hz']:g} | {v:+.3f} | {froude:.3f} | {fell} | {lags} | "
                   f"{err} | {math.degrees(c['roll_rms_rad'] or 0):.1f} / {math.degrees(c['pitch_rms_rad'] or 0):.1f} "
                   f"| {duty_legs} | {verdict} |")
    return out


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("grids", nargs="+", help="sim_gait_grid --json files")
    args = parser.parse_args(argv)
    print("| robot | gait | f Hz | v m/s | Froude | fell | lags RF/RH/LH | max lag err | roll / pitch RMS deg "
          "| duty LF/RF/RH/LH | floors |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for path in args.grids:
        with open(path, encoding="utf-8") as f:
            grid = json.load(f)
        print("\n".join(rows(grid)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
