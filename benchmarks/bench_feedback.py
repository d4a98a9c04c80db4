"""Sensory feedback side by side with open loop (issue 12): pushes, rough ground, slopes, flat ground, Fig. 5.

Every condition runs twice in the same run, open loop (the baseline) and with config/feedback.yaml, through the
sans-ROS runner (sim_bridge.runner: real PyBullet, the shipped mapping, 2 Hz), for trot and walk:

1. pushes: a lateral (+y, trunk frame) force over 0.1 s, impulses swept upwards from --push-start in
   --push-step steps; each impulse at --phases random times within one gait cycle after --push-at s (the
   same times for both modes); the run goes on --push-after s. The largest impulse survived at every phase
   (the sweep stops at the first impulse with a fall). Goal: feedback >= 1.5x open loop.
2. rough ground: heightfields of +-1 cm and +-2 cm, --rough-duration s, --seeds seeds: falls and the worst
   footfall lag error (cycles) of the runs that did not fall. Goal: no fall with feedback where open loop falls,
   lags within 0.1 cycle.
3. slopes: +-5 and +-10 deg, --slope-duration s: fall, forward speed, trunk pitch RMS about its mean (the
   slope's own inclination is not an error). Goal: no fall, progress, pitch RMS below open loop.
4. flat: --flat-duration s: forward speed. Goal: within 10 % of open loop.
5. paper Fig. 5: the LF J1 oscillator held for 0.1 s in walk; re-lock time = from the release until the body
   oscillators' worst pairwise error stays below 0.05 rad (reported with and without feedback).
Usage: python benchmarks/bench_feedback.py [--json PATH] [--quick] [--workers 2] [sizes, see --help]
"""
from __future__ import annotations

import argparse
import math
import sys
import time
from concurrent.futures import ProcessPoolExecutor
from typing import Any, Optional

import numpy as np
from results import bench_parser, write_json

from cpg_core.network import pattern_error
from sim_bridge.disturbances import Terrain
from sim_bridge.feedback_loop import Push
from sim_bridge.runner import run_gait, runner_defaults

GAITS = ("trot", "walk")
MODES = ("open", "feedback")
FREQUENCY_HZ = 2.0
FEEDBACK_FILE = "feedback.yaml"
PUSH_DURATION_S = 0.1
RELOCK_TOLERANCE_RAD = 0.05


def _run(gait: str, mode: str, duration_s: float, **kw: Any) -> Any:
    return run_gait(gait, duration_s, frequency_hz=FREQUENCY_HZ, feedback=FEEDBACK_FILE if mode == "feedback" else None,
                    **kw)


def push_trial(job: tuple[str, str, float, float, float, float]) -> bool:
    """True if the robot survives one push (gait, mode, impulse N s, push time s, time after s, warm-up s)."""
    gait, mode, impulse, at_s, after_s, warmup_s = job
    force = (0.0, impulse / PUSH_DURATION_S, 0.0)
    m = _run(gait, mode, at_s + after_s, pushes=[Push(at_s, force, PUSH_DURATION_S)], warmup_s=warmup_s)
    return not m.fell


def push_sweep(pool: ProcessPoolExecutor, args: argparse.Namespace) -> dict:
    rng = np.random.default_rng(12)
    times = args.push_at + rng.uniform(0.0, 1.0 / FREQUENCY_HZ, args.phases)
    out: dict[str, dict] = {}
    for gait in GAITS:
        for mode in MODES:
            survived, tried = None, []
            impulse = args.push_start
            while impulse <= args.push_max + 1e-9:
                jobs = [(gait, mode, impulse, float(t), args.push_after, min(args.push_at, 1.0)) for t in times]
                ok = list(pool.map(push_trial, jobs))
                tried.append({"impulse_ns": round(impulse, 3), "survived": int(sum(ok)), "of": len(ok)})
                print(f"  push {gait:5s} {mode:8s} {impulse:.2f} N s: {sum(ok)}/{len(ok)}", flush=True)
                if not all(ok):
                    break
                survived = round(impulse, 3)
                impulse += args.push_step
            out[f"{gait}/{mode}"] = {"largest_survived_ns": survived, "sweep": tried}
    return out


def ground_run(job: tuple[str, str, dict, float]) -> dict:
    gait, mode, terrain, duration_s = job
    m = _run(gait, mode, duration_s, terrain=Terrain(**terrain), record_series=True)
    pitch, t = np.asarray(m.series["pitch"]), np.asarray(m.series["t"])
    w = t >= float(runner_defaults()["warmup_s"])
    pitch_w = pitch[w] if w.any() else pitch
    return {"fell": bool(m.fell), "v_mps": m.forward_speed_mps, "max_lag_error": m.max_lag_error,
            "pitch_rms_about_mean_rad": float(np.std(pitch_w)) if pitch_w.size else math.nan,
            "roll_rms_rad": m.roll_rms_rad, "duration_s": m.duration_s}


def rough(pool: ProcessPoolExecutor, args: argparse.Namespace) -> dict:
    out = {}
    for height in args.heights:
        for gait in GAITS:
            for mode in MODES:
                jobs = [(gait, mode, {"kind": "rough", "height_m": height, "seed": s}, args.rough_duration)
                        for s in range(args.seeds)]
                runs = list(pool.map(ground_run, jobs))
                lag = [r["max_lag_error"] for r in runs if not r["fell"]]
                out[f"{height * 100:g}cm/{gait}/{mode}"] = {
                    "falls": sum(r["fell"] for r in runs), "runs": len(runs),
                    "fell_seeds": [s for s, r in enumerate(runs) if r["fell"]],
                    "worst_lag_error": max(lag) if lag else None, "runs_detail": runs}
                falls = out[f"{height * 100:g}cm/{gait}/{mode}"]["falls"]
                print(f"  rough +-{height * 100:g} cm {gait:5s} {mode:8s}: falls {falls}/{len(runs)}", flush=True)
    return out


def slopes(pool: ProcessPoolExecutor, args: argparse.Namespace) -> dict:
    keys = [(deg, gait, mode) for deg in args.slopes for gait in GAITS for mode in MODES]
    jobs = [(gait, mode, {"kind": "slope", "slope_deg": deg}, args.slope_duration) for deg, gait, mode in keys]
    return {f"{deg:+g}deg/{gait}/{mode}": r for (deg, gait, mode), r in zip(keys, pool.map(ground_run, jobs))}


def flat(pool: ProcessPoolExecutor, args: argparse.Namespace) -> dict:
    keys = [(gait, mode) for gait in GAITS for mode in MODES]
    jobs = [(gait, mode, {"kind": "flat"}, args.flat_duration) for gait, mode in keys]
    return {f"{gait}/{mode}": r for (gait, mode), r in zip(keys, pool.map(ground_run, jobs))}


def relock(job: tuple[str, float, float]) -> dict:
    """Hold LF J1 for hold_s at at_s in walk; re-lock time = from the release until the body oscillators' worst
    pairwise error from the gait's pattern is back, for good, within RELOCK_TOLERANCE_RAD of the largest error of
    the second before the hold (with feedback the pattern breathes with the loads even undisturbed)."""
    mode, at_s, hold_s = job
    log: list[tuple[float, float]] = []
    state: dict[str, Any] = {"pattern": None, "held": False}

    def on_tick(t: float, ctrl: Any) -> None:
        body = ctrl.topology.body
        if state["pattern"] is None:   # the network starts exactly on its pattern
            state["pattern"] = ctrl.network.theta[body].copy()
        if t >= at_s and not state["held"]:
            ctrl.perturb(int(ctrl.topology.root), hold_s)
            state["held"] = True
        log.append((t, float(pattern_error(ctrl.network.theta[body], state["pattern"]))))

    m = _run("walk", mode, at_s + 3.0, on_tick=on_tick)
    release = at_s + hold_s
    t, err = np.array([a for a, _ in log]), np.array([b for _, b in log])
    before = err[(t >= at_s - 1.0) & (t < at_s)]
    level = (float(before.max()) if before.size else 0.0) + RELOCK_TOLERANCE_RAD
    bad = np.flatnonzero((t >= release) & (err > level))
    return {"fell": bool(m.fell), "peak_error_rad": float(err.max()) if err.size else math.nan,
            "error_before_rad": level - RELOCK_TOLERANCE_RAD,
            "relock_s": float(t[bad[-1]] - release) if bad.size else 0.0}


def fig5(pool: ProcessPoolExecutor, args: argparse.Namespace) -> dict:
    jobs = [(mode, args.push_at, 0.1) for mode in MODES]
    return dict(zip(MODES, pool.map(relock, jobs)))


PARTS = {"flat": flat, "fig5": fig5, "pushes": push_sweep, "slopes": slopes, "rough": rough}


def _fmt(v: Optional[float], spec: str = ".2f") -> str:
    return "-" if v is None or (isinstance(v, float) and math.isnan(v)) else format(v, spec)


def _pairs(section: dict) -> list[tuple[str, str, dict, dict]]:
    """(condition, gait, open-loop result, feedback result) of a section keyed "condition/gait/mode"."""
    out = []
    for key, r in section.items():
        condition, gait, mode = key.split("/")
        if mode == "open":
            out.append((condition, gait, r, section[f"{condition}/{gait}/feedback"]))
    return out


def table(res: dict) -> str:
    rows = ["| part | gait | condition | open loop | feedback | goal |", "|---|---|---|---|---|---|"]
    for gait in GAITS if "pushes" in res else ():
        o, f = res["pushes"][f"{gait}/open"], res["pushes"][f"{gait}/feedback"]
        lo, lf = o["largest_survived_ns"], f["largest_survived_ns"]
        ratio = f" ({lf / lo:.2f}x)" if lo and lf else ""
        rows.append(f"| push, {res['sizes']['phases']} phases | {gait} | lateral, 0.1 s | {_fmt(lo)} N s | "
                    f"{_fmt(lf)} N s{ratio} | >= 1.5x open |")
    for height, gait, r, f in _pairs(res.get("rough", {})):
        rows.append(f"| rough +-{height}, {res['sizes']['seeds']} seeds x {res['sizes']['rough_duration_s']:g} s | "
                    f"{gait} | falls, worst lag error | {r['falls']}/{r['runs']}, "
                    f"{_fmt(r['worst_lag_error'], '.3f')} | "
                    f"{f['falls']}/{f['runs']}, {_fmt(f['worst_lag_error'], '.3f')} | no new falls, lags <= 0.1 |")
    for deg, gait, r, f in _pairs(res.get("slopes", {})):
        def cell(x: dict) -> str:
            return (f"{'FELL ' if x['fell'] else ''}{x['v_mps']:+.3f} m/s, pitch "
                    f"{math.degrees(x['pitch_rms_about_mean_rad']):.2f} deg")
        rows.append(f"| slope {deg}, {res['sizes']['slope_duration_s']:g} s | {gait} | v, pitch RMS | {cell(r)} | "
                    f"{cell(f)} | no fall, v > 0, pitch below open |")
    for gait in GAITS if "flat" in res else ():
        o, f = res["flat"][f"{gait}/open"], res["flat"][f"{gait}/feedback"]
        rel = (f["v_mps"] / o["v_mps"] - 1.0) * 100 if o["v_mps"] else math.nan
        rows.append(f"| flat, {res['sizes']['flat_duration_s']:g} s | {gait} | v | {o['v_mps']:+.3f} m/s | "
                    f"{f['v_mps']:+.3f} m/s ({rel:+.0f} %) | within 10 % |")
    if "fig5" not in res:
        return "\n".join(rows)
    o, f = res["fig5"]["open"], res["fig5"]["feedback"]
    rows.append(f"| Fig. 5, LF held 0.1 s | walk | re-lock < {RELOCK_TOLERANCE_RAD} rad | {o['relock_s']:.2f} s | "
                f"{f['relock_s']:.2f} s | reported |")
    return "\n".join(rows)


def main(argv: list[str] | None = None) -> int:
    ap = bench_parser(__doc__, "one of everything, about a second each")
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--parts", nargs="+", default=list(PARTS), choices=list(PARTS))
    ap.add_argument("--phases", type=int, default=10)
    ap.add_argument("--push-start", type=float, default=0.3)
    ap.add_argument("--push-step", type=float, default=0.1)
    ap.add_argument("--push-max", type=float, default=3.0, help="N s (the open-loop trot survives 1.4)")
    ap.add_argument("--push-at", type=float, default=3.0, help="s of walking before the push window")
    ap.add_argument("--push-after", type=float, default=2.0, help="s after the push that must pass without a fall")
    ap.add_argument("--heights", type=float, nargs="+", default=[0.01, 0.02])
    ap.add_argument("--seeds", type=int, default=5)
    ap.add_argument("--rough-duration", type=float, default=60.0)
    ap.add_argument("--slopes", type=float, nargs="+", default=[5.0, -5.0, 10.0, -10.0])
    ap.add_argument("--slope-duration", type=float, default=30.0)
    ap.add_argument("--flat-duration", type=float, default=30.0)
    a = ap.parse_args(argv)
    if a.quick:
        a.phases, a.push_start, a.push_max, a.push_at, a.push_after = 1, 0.2, 0.2, 0.5, 0.5
        a.heights, a.seeds, a.rough_duration, a.slopes = [0.01], 1, 1.0, [5.0]
        a.slope_duration = a.flat_duration = 1.0
    started = time.time()
    res: dict[str, Any] = {"benchmark": "feedback", "quick": a.quick, "frequency_hz": FREQUENCY_HZ,
                           "feedback_file": FEEDBACK_FILE,
                           "sizes": {"phases": a.phases, "seeds": a.seeds, "rough_duration_s": a.rough_duration,
                                     "slope_duration_s": a.slope_duration, "flat_duration_s": a.flat_duration,
                                     "push_step_ns": a.push_step, "push_after_s": a.push_after}}
    with ProcessPoolExecutor(max_workers=max(1, a.workers)) as pool:
        for part in a.parts:
            print(f"{part} ...", flush=True)
            res[part] = PARTS[part](pool, a)
            write_json(a.json, res)   # partial results survive a stopped run
    # the same-run baseline: how many open-loop conditions ran
    res["open_loop"] = {"runs": sum(1 for p in a.parts for k in res[p] if k.endswith("open"))}
    res["wall_s"] = time.time() - started
    print(table(res))
    write_json(a.json, res)
    return 0


if __name__ == "__main__":
    sys.exit(main())
