"""Touchdown trim of a foot-path mapping: put the hind feet's footfalls on the gait table over the command range.

With a foot-path mapping (cpg_core.foot_path) the feet land where their loci meet the ground, but the trunk's
pitch shifts the hind pair's touchdowns against the front pair's by a steady amount (every stride the same) that
depends on the frequency and the amplitude. This command measures it on the simulated robot and moves the hind
loci's phase (``touchdown_phase_cycles``, a schedule over frequency x amplitude) against it, a few times:

    trim += gain x (mean lag error of the hind legs at that frequency and amplitude, over the grid's frictions)

(lags are measured behind LF, so the front pair is the reference; a positive error is a late footfall, and a
larger trim moves the touchdown earlier). The simulated sensitivity is about -2 cycles of lag per cycle of trim,
hence the default gain 0.45. Each iteration runs the grid of config/gait_grid.yaml; the iteration written is the
one without falls and with the fewest cells tilting beyond the grid's roll/pitch floor, then with the most cells
on the pattern, then with the smallest mean error.

    sim_touchdown_trim --mapping sim_feet --gait trot --duration 8 --workers 2 --out config/mapping_sim_feet.yaml

(``ros2 run sim_bridge sim_touchdown_trim ...``.) The written file keeps the input's leading comments and gains a
provenance line per trimmed gait.
"""
from __future__ import annotations

import argparse
import copy
import datetime as dt
import math
import sys
import tempfile
from pathlib import Path
from typing import Any, Sequence

import numpy as np

from cpg_core.config import find_config, load_yaml
from cpg_core.errors import CpgConfigError
from cpg_core.foot_path import FIELDS
from cpg_core.mapping import mapping_file, mapping_from_dict
from cpg_core.profile import load_robot_profile

from .gait_grid import GRID_FILE, grid_cells, run_grid
from .tuning.output import write_mapping_file


def _timed(error: Any) -> bool:
    """A lag error there is: a leg that made no footfall to time has None (NaN after JSON)."""
    return error is not None and math.isfinite(error)


def _hind_legs(profile: Any) -> tuple[str, ...]:
    return tuple(leg for leg in profile.legs if not profile.is_front(leg))


def hind_lag_errors(cells: Sequence[dict[str, Any]], frequencies: Sequence[float], amplitudes: Sequence[float],
                    hind: Sequence[str]) -> np.ndarray:
    """Mean lag error (cycles) of the hind legs per (amplitude, frequency) knot, over the cells there."""
    errors = np.full((len(amplitudes), len(frequencies)), np.nan)
    for i, a in enumerate(amplitudes):
        for j, f in enumerate(frequencies):
            values = [e for c in cells if c["frequency_hz"] == f and c["amplitude"] == a
                      for e in (c["lag_error"].get(leg) for leg in hind)
                      if _timed(e)]
            if values:
                errors[i, j] = float(np.mean(values))
    return errors


def with_trim(data: dict[str, Any], gait: str, frequencies: Sequence[float], amplitudes: Sequence[float],
              trim: np.ndarray) -> dict[str, Any]:
    """A copy of the mapping dict with the gait's hind touchdown trim set to the schedule ``trim`` (A, F)."""
    out = copy.deepcopy(data)
    gaits = out.setdefault("gaits", {})
    gaits[gait] = section = gaits.get(gait) or {}
    hind = section.setdefault("foot_path", {}).setdefault("hind", {})
    hind["touchdown_phase_cycles"] = {"frequency_hz": [float(f) for f in frequencies],
                                      "amplitude": [float(a) for a in amplitudes],
                                      "values": [[round(float(v), 4) for v in row] for row in trim]}
    return out


def _start_trim(data: dict[str, Any], gait: str, profile: Any, frequencies: Sequence[float],
                amplitudes: Sequence[float]) -> np.ndarray:
    """The hind trim the mapping gives now at every (amplitude, frequency) knot, whatever its layering."""
    path = mapping_from_dict(data, profile).for_gait(gait).foot_path
    if path is None:
        raise CpgConfigError("mapping", data.get("name"), "a foot-path mapping (a foot_path section)")
    field, leg = FIELDS.index("touchdown_phase_cycles"), profile.legs.index(_hind_legs(profile)[0])
    return np.array([[path.at(f, a).values[field, leg] for f in frequencies] for a in amplitudes])


def calibrate(data: dict[str, Any], gait: str, grid: dict[str, Any], iterations: int, gain: float,
              duration_s: float, workers: int = 1, profile: str = "aibo_ers7", log=print,
              floors: dict[str, Any] | None = None) -> tuple[dict, list]:
    """Iterate the trim; returns (the best iteration's mapping dict, one record per iteration).

    Best: no falls, then the fewest cells tilting beyond ``floors["max_tilt_rms_deg"]``, then the most cells
    within ``floors["lag_tolerance_cycles"]`` of the pattern, then the smallest mean error."""
    floors = floors or {"max_tilt_rms_deg": 4.0, "lag_tolerance_cycles": 0.05}
    tilt_max, tolerance = math.radians(floors["max_tilt_rms_deg"]), floors["lag_tolerance_cycles"]
    prof = load_robot_profile(profile)
    frequencies, amplitudes = list(grid["frequencies_hz"]), list(grid["amplitudes"])
    trim = _start_trim(data, gait, prof, frequencies, amplitudes)
    cells = grid_cells(grid, [gait])
    history: list[dict[str, Any]] = []
    with tempfile.TemporaryDirectory() as tmp:
        for it in range(iterations):
            candidate = with_trim(data, gait, frequencies, amplitudes, trim)
            path = Path(tmp) / f"mapping_trim_{it}.yaml"
            write_mapping_file(candidate, [], path, prof)   # refuses a file that would not load
            results = run_grid(cells, duration_s, str(path), workers=workers, profile=profile)
            errors = hind_lag_errors(results, frequencies, amplitudes, _hind_legs(prof))
            on = sum(1 for c in results if _timed(c["max_lag_error"]) and c["max_lag_error"] <= tolerance)
            tilted = sum(1 for c in results if max(c["roll_rms_rad"], c["pitch_rms_rad"]) > tilt_max)
            record = {"iteration": it, "trim": trim.round(4).tolist(), "hind_error": np.round(errors, 4).tolist(),
                      "on_pattern": on, "cells": len(results), "mean_abs_error": float(np.nanmean(np.abs(errors))),
                      "falls": sum(1 for c in results if c["fell"]), "tilted": tilted, "data": candidate}
            history.append(record)
            log(f"iteration {it}: {on}/{len(results)} cells on the pattern, falls {record['falls']}, "
                f"tilting {tilted}, mean |hind lag error| {record['mean_abs_error']:.3f} cycle")
            trim = np.clip(trim + gain * np.nan_to_num(errors), -1.0, 1.0)
    best = max(history, key=lambda r: (-r["falls"], -r["tilted"], r["on_pattern"], -r["mean_abs_error"]))
    return best["data"], history


def _leading_comments(path: str, gait: str) -> list[str]:
    """The file's comment block, without this gait's previous trim line and the schema line (both rewritten)."""
    lines = []
    for line in Path(path).read_text(encoding="utf-8").splitlines():
        if not line.startswith("#"):
            break
        lines.append(line[1:].strip() if line.startswith("# ") or line == "#" else line[1:])
    return [ln for ln in lines if not ln.startswith(f"Touchdown trim of {gait} ") and not ln.startswith("Schema: see")]


def main(argv: Sequence[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--mapping", default="sim_feet", help="a foot-path mapping (name or path)")
    p.add_argument("--gait", required=True)
    p.add_argument("--grid", default="main", help=f"grid of {GRID_FILE} whose frequencies x amplitudes are knots")
    p.add_argument("--iterations", type=int, default=4)
    p.add_argument("--gain", type=float, default=0.45, help="trim change per cycle of lag error")
    p.add_argument("--duration", type=float, help="simulated s per cell (default: the grid's duration_s)")
    p.add_argument("--workers", type=int, default=1)
    p.add_argument("--profile", default="aibo_ers7")
    p.add_argument("--out", required=True, help="mapping file to write (e.g. config/mapping_sim_feet.yaml)")
    args = p.parse_args(argv)
    try:
        source = str(find_config(mapping_file(args.mapping)))
        data = load_yaml(source)
        spec = load_yaml(GRID_FILE)
        if args.grid not in spec["grids"]:
            raise CpgConfigError("--grid", args.grid, f"one of {sorted(spec['grids'])}")
        if args.iterations < 1 or not 0.0 < args.gain <= 2.0:
            raise CpgConfigError("--iterations/--gain", (args.iterations, args.gain), ">= 1 and (0, 2]")
        grid = spec["grids"][args.grid]
        duration = float(args.duration or grid["duration_s"])
        best, history = calibrate(data, args.gait, grid, args.iterations, args.gain, duration, args.workers,
                                  args.profile, log=lambda s: print(f"sim_touchdown_trim: {s}", file=sys.stderr),
                                  floors=spec["floors"])
    except CpgConfigError as exc:
        print(f"sim_touchdown_trim: {exc}", file=sys.stderr)
        return 2
    chosen = next(r for r in history if r["data"] is best)
    stamp = dt.datetime.now(dt.timezone.utc).strftime("%Y-%m-%d %H:%M UTC")
    header = _leading_comments(source, args.gait) + [
        f"Touchdown trim of {args.gait} by sim_touchdown_trim on {stamp}: iteration {chosen['iteration']} of "
        f"{len(history)}, grid {args.grid} at {duration:g} s per cell, {chosen['on_pattern']}/{chosen['cells']} cells "
        f"on the pattern, {chosen['tilted']} tilting over {spec['floors']['max_tilt_rms_deg']:g} deg, "
        f"mean |hind lag error| {chosen['mean_abs_error']:.3f} cycle."]
    out = write_mapping_file(best, header, args.out, load_robot_profile(args.profile))
    print(f"sim_touchdown_trim: wrote {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
