"""The command-range check of the simulated gaits: every gait over a grid of frequency x amplitude x friction.

Command ``sim_gait_grid`` (``ros2 run sim_bridge sim_gait_grid``): runs the grid of config/gait_grid.yaml
(``--grid main``, 27 cells of 30 s, or ``--grid unseen``: values in between, 60 s) for each gait with the default
mapping (or ``--mapping``), in ``--workers`` processes, and prints one row per gait against the floors of the
same file: cells without a fall, cells faster than the minimum forward speed, whether speed rises with frequency
and with amplitude, cells whose footfall lags are on the gait table, the worst roll/pitch RMS, the best cell and
the open-loop heading drift. ``--json PATH`` writes every cell and the summary; ``--switches`` also runs the
gait-switch circuit (sim_bridge.gait_switches).
"""
from __future__ import annotations

import argparse
import itertools
import json
import math
import os
import sys
import time
from concurrent.futures import ProcessPoolExecutor, as_completed
from typing import Any, Sequence

import numpy as np

from cpg_core.config import load_yaml
from cpg_core.errors import CpgConfigError

from .runner import run_gait, runner_defaults

GRID_FILE = "gait_grid.yaml"
GAITS = ("walk", "trot", "pace", "bound")


def grid_cells(grid: dict[str, Any], gaits: Sequence[str]) -> list[tuple[str, float, float, float]]:
    """(gait, frequency Hz, amplitude, friction) of every cell, gait-major."""
    return [(g, float(f), float(a), float(mu)) for g in gaits
            for f, a, mu in itertools.product(grid["frequencies_hz"], grid["amplitudes"], grid["frictions"])]


def run_cell(gait: str, frequency_hz: float, amplitude: float, friction: float, duration_s: float,
             mapping: str, seed: int, profile: str = "aibo_ers7") -> dict[str, Any]:
    """One cell: the runner's metrics as a dict, plus the amplitude and the heading drift per 10 s."""
    m = run_gait(gait, duration_s, mapping=mapping, seed=seed, friction=friction, frequency_hz=frequency_hz,
                 amplitude=amplitude, profile=profile)
    d = m.to_dict()
    d["amplitude"] = amplitude
    d["heading_drift_deg_per_10s"] = (10.0 * m.heading_drift_deg / m.window_s
                                      if m.window_s > 0 and m.heading_drift_deg == m.heading_drift_deg else None)
    return d


def run_grid(cells: Sequence[tuple[str, float, float, float]], duration_s: float, mapping: str, seed: int = 0,
             workers: int = 1, progress=None, profile: str = "aibo_ers7") -> list[dict[str, Any]]:
    """Run the cells (in `workers` processes) and return their dicts in the cells' order."""
    args = [(g, f, a, mu, duration_s, mapping, seed, profile) for g, f, a, mu in cells]
    if workers <= 1:
        serial: list[dict[str, Any]] = []
        for a in args:
            serial.append(run_cell(*a))
            if progress:
                progress(len(serial), len(args), serial[-1])
        return serial
    results: list[dict[str, Any] | None] = [None] * len(args)
    with ProcessPoolExecutor(max_workers=workers) as pool:
        futures = {pool.submit(run_cell, *a): k for k, a in enumerate(args)}
        done = 0
        for fut in as_completed(futures):
            results[futures[fut]] = fut.result()
            done += 1
            if progress:
                progress(done, len(args), results[futures[fut]])
    return [r for r in results if r is not None]


def _rising_pairs(cells: list[dict[str, Any]], axis: str, others: tuple[str, str]) -> tuple[int, int]:
    """(pairs where speed rises, pairs) between neighbouring values of `axis` with the other two fixed."""
    groups: dict[tuple[float, float], list[tuple[float, float]]] = {}
    for c in cells:
        v = c["forward_speed_mps"]
        groups.setdefault((c[others[0]], c[others[1]]), []).append((c[axis], -math.inf if v is None else v))
    ok = total = 0
    for series in groups.values():
        series.sort()
        for (_, v0), (_, v1) in zip(series, series[1:]):
            total += 1
            ok += v1 > v0
    return ok, total


def _on_pattern(c: dict[str, Any], tolerance: float) -> bool:
    err = c.get("max_lag_error")
    return err is not None and err <= tolerance and not c["fell"]


def summarise(gait: str, cells: list[dict[str, Any]], floors: dict[str, Any]) -> dict[str, Any]:
    """One gait's row of the floor table (counts, worst values, best cell, which floors fail)."""
    n = len(cells)
    tol = float(floors["lag_tolerance_cycles"])
    speeds = [c["forward_speed_mps"] if c["forward_speed_mps"] is not None else -math.inf for c in cells]
    no_fall = sum(not c["fell"] for c in cells)
    forward = sum(v > floors["min_forward_speed_mps"] for v in speeds)
    rise_f = _rising_pairs(cells, "frequency_hz", ("amplitude", "friction"))
    rise_a = _rising_pairs(cells, "amplitude", ("frequency_hz", "friction"))
    on = [c for c in cells if _on_pattern(c, tol)]
    tilt = max(max(c["roll_rms_rad"] or 0.0, c["pitch_rms_rad"] or 0.0) for c in cells)
    worst_roll = math.degrees(max(c["roll_rms_rad"] or 0.0 for c in cells))
    worst_pitch = math.degrees(max(c["pitch_rms_rad"] or 0.0 for c in cells))
    best = max(on, key=lambda c: c["forward_speed_mps"], default=None)
    drift = [abs(c["heading_drift_deg_per_10s"]) for c in cells if c["heading_drift_deg_per_10s"] is not None]
    target = floors["best_cell"].get(gait, {})
    failed = []
    if no_fall < n:
        failed.append("fall")
    if forward < n:
        failed.append("forward")
    if rise_f[0] < rise_f[1] or rise_a[0] < rise_a[1]:
        failed.append("rising")
    if len(on) < floors["min_cells_on_pattern"] * n:
        failed.append("lags")
    if math.degrees(tilt) > floors["max_tilt_rms_deg"]:
        failed.append("tilt")
    best_duty = float(np.mean(list(best["duty_factor"].values()))) if best else float("nan")
    if best is None or best["forward_speed_mps"] < target.get("min_speed_mps", -math.inf) \
            or not best_duty >= target.get("min_mean_duty", -math.inf):
        failed.append("best cell")
    return {
        "gait": gait, "cells": n, "no_fall": no_fall, "forward": forward,
        "rising_with_frequency": list(rise_f), "rising_with_amplitude": list(rise_a),
        "on_pattern": len(on), "on_pattern_fraction": len(on) / n if n else float("nan"),
        "worst_roll_rms_deg": worst_roll, "worst_pitch_rms_deg": worst_pitch,
        "best_cell": None if best is None else {
            "frequency_hz": best["frequency_hz"], "amplitude": best["amplitude"], "friction": best["friction"],
            "forward_speed_mps": best["forward_speed_mps"], "max_lag_error": best["max_lag_error"],
            "mean_duty": best_duty},
        "heading_drift_deg_per_10s_median": float(np.median(drift)) if drift else None,
        "heading_drift_deg_per_10s_worst": max(drift) if drift else None,
        "failed_floors": failed,
    }


def floor_table(rows: Sequence[dict[str, Any]], markdown: bool = True) -> str:
    """The per-gait floor table (markdown by default)."""
    header = ["gait", "no fall", "v > 0.05 m/s", "v rises with f", "v rises with amp", "lags within 0.05",
              "worst roll / pitch RMS deg", "best cell (f Hz, amp, mu): v m/s", "heading drift deg/10 s median / worst",
              "floors missed"]
    lines = []
    for r in rows:
        n = r["cells"]
        b = r["best_cell"]
        best = "-" if b is None else (f"({b['frequency_hz']:g}, {b['amplitude']:g}, {b['friction']:g}): "
                                      f"{b['forward_speed_mps']:+.3f}"
                                      + (f", duty {b['mean_duty']:.2f}" if r["gait"] == "walk" else ""))
        drift = ("-" if r["heading_drift_deg_per_10s_median"] is None else
                 f"{r['heading_drift_deg_per_10s_median']:.1f} / {r['heading_drift_deg_per_10s_worst']:.1f}")
        lines.append([r["gait"], f"{r['no_fall']}/{n}", f"{r['forward']}/{n}",
                      "{}/{}".format(*r["rising_with_frequency"]), "{}/{}".format(*r["rising_with_amplitude"]),
                      f"{r['on_pattern']}/{n} ({100 * r['on_pattern_fraction']:.0f} %)",
                      f"{r['worst_roll_rms_deg']:.1f} / {r['worst_pitch_rms_deg']:.1f}", best, drift,
                      ", ".join(r["failed_floors"]) or "none"])
    if markdown:
        out = ["| " + " | ".join(header) + " |", "|" + "|".join("---" for _ in header) + "|"]
        return "\n".join(out + ["| " + " | ".join(row) + " |" for row in lines])
    widths = [max(len(h), *(len(row[i]) for row in lines)) if lines else len(h) for i, h in enumerate(header)]
    return "\n".join("  ".join(c.ljust(w) for c, w in zip(row, widths)) for row in [header] + lines)


def switch_table(segments) -> str:
    """Markdown table of a switch run (sim_bridge.gait_switches)."""
    out = ["| switch | at s | transition s | forward m | max tilt deg | fell |", "|---|---|---|---|---|---|"]
    for s in segments:
        name = s.gait if s.previous is None else f"{s.previous} -> {s.gait}"
        fell = f"at {s.fall_time_s:.2f} s" if s.fell else "no"
        out.append(f"| {name} | {s.start_s:.2f} | {s.transition_s:.2f} | {s.forward_m:+.3f} | "
                   f"{s.max_tilt_deg:.1f} | {fell} |")
    return "\n".join(out)


def main(argv: Sequence[str] | None = None) -> int:
    spec = load_yaml(GRID_FILE)
    parser = argparse.ArgumentParser(description="Run every gait over a command grid on the simulated AIBO and "
                                                 "print the floor table (config/gait_grid.yaml).")
    parser.add_argument("--grid", default="main", help=f"grid name in {GRID_FILE}: {', '.join(spec['grids'])}")
    parser.add_argument("--gaits", nargs="+", default=list(GAITS))
    parser.add_argument("--profile", default="aibo_ers7", help="robot profile (config/<name>.yaml)")
    parser.add_argument("--mapping", help="config/mapping_<name>.yaml (default: the profile's runner mapping)")
    parser.add_argument("--duration", type=float, help="simulated s per cell (default: the grid's duration_s)")
    for axis, key in (("frequencies", "frequencies_hz"), ("amplitudes", "amplitudes"), ("frictions", "frictions")):
        parser.add_argument(f"--{axis}", type=float, nargs="+", dest=key, help=f"instead of the grid's {key}")
    parser.add_argument("--workers", type=int, default=1, help="parallel simulation processes")
    parser.add_argument("--json", metavar="PATH", help="write every cell and the summary as JSON")
    parser.add_argument("--switches", action="store_true", help="also run the 12-switch circuit")
    parser.add_argument("--quiet", action="store_true", help="no per-cell progress lines on stderr")
    args = parser.parse_args(argv)
    try:
        args.mapping = args.mapping or runner_defaults(profile=args.profile)["mapping"]
    except CpgConfigError as exc:
        print(f"sim_gait_grid: {exc}", file=sys.stderr)
        return 2
    if args.grid not in spec["grids"]:
        print(f"sim_gait_grid: grid {args.grid!r} is not in {GRID_FILE}; allowed: {sorted(spec['grids'])}",
              file=sys.stderr)
        return 2
    if args.workers < 1:
        print(f"sim_gait_grid: --workers {args.workers}: allowed is an integer >= 1", file=sys.stderr)
        return 2
    grid = dict(spec["grids"][args.grid])
    grid.update({k: getattr(args, k) for k in ("frequencies_hz", "amplitudes", "frictions") if getattr(args, k)})
    duration = float(grid["duration_s"] if args.duration is None else args.duration)
    started = time.perf_counter()

    def progress(done: int, total: int, c: dict[str, Any]) -> None:
        if args.quiet:
            return
        err = c["max_lag_error"]
        print(f"# [{done}/{total}] {c['gait']} f {c['frequency_hz']:g} amp {c['amplitude']:g} mu {c['friction']:g}: "
              f"v {c['forward_speed_mps'] or float('nan'):+.3f} lag err {err if err is not None else float('nan'):.3f}"
              f" roll/pitch {math.degrees(c['roll_rms_rad'] or 0):.1f}/{math.degrees(c['pitch_rms_rad'] or 0):.1f}"
              f"{' FELL' if c['fell'] else ''} ({time.perf_counter() - started:.0f} s)", file=sys.stderr, flush=True)

    try:
        cells = run_grid(grid_cells(grid, args.gaits), duration, args.mapping, int(spec.get("seed", 0)),
                         args.workers, progress, args.profile)
    except CpgConfigError as exc:
        print(f"sim_gait_grid: {exc}", file=sys.stderr)
        return 2
    rows = [summarise(g, [c for c in cells if c["gait"] == g], spec["floors"]) for g in args.gaits]
    print(f"grid {args.grid}: f {grid['frequencies_hz']} Hz x amplitude {grid['amplitudes']} x friction "
          f"{grid['frictions']}, {duration:g} s per cell, mapping {args.mapping}, profile {args.profile}")
    print(floor_table(rows))
    result: dict[str, Any] = {"grid": args.grid, "spec": dict(grid, duration_s=duration), "mapping": args.mapping,
                              "profile": args.profile, "floors": spec["floors"], "summary": rows, "cells": cells}
    if args.switches:
        from .gait_switches import run_switch_sequence
        segments = run_switch_sequence(mapping=args.mapping)
        print()
        print(switch_table(segments))
        result["switches"] = [s.__dict__ for s in segments]
    if args.json:
        os.makedirs(os.path.dirname(os.path.abspath(args.json)), exist_ok=True)
        with open(args.json, "w", encoding="utf-8") as f:
            json.dump(result, f, indent=2)
    return 0


if __name__ == "__main__":
    sys.exit(main())
