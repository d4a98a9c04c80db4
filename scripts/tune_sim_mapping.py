"""Small search over a few mapping fields of one gait, in the PyBullet AIBO (sim_bridge.runner).

Starts from a mapping profile (default: config/mapping_paper.yaml) and sets per-gait overrides of a few fields.
A field is ``GROUP.ROLE.FIELD`` with GROUP all | front | hind | LF | RF | RH | LH, ROLE j1 | j2 | j3 and FIELD
centre_deg | gain_deg | lead_cycles | polarity; ``frequency_hz`` is the gait frequency. Give values as a list
(grid: ``hind.j3.lead_cycles=0.05,0.15``) or a range (random search with --random N: ``all.j2.gain_deg=4:14``).

Each candidate runs once per friction value. It must not fall and must move forward in every run; among those,
candidates are ranked by their worst footfall-lag error. Prints one line per candidate and the best ones last.
The result is copied BY HAND (the smallest change that works) into config/mapping_sim_tuned.yaml; this script
writes nothing.

Usage (workspace env):
  scripts/in_workspace.sh python scripts/tune_sim_mapping.py --gait trot hind.j3.lead_cycles=0,0.1 hind.j2.lead_cycles=0,0.1
  scripts/in_workspace.sh python scripts/tune_sim_mapping.py --gait walk --random 30 all.j2.gain_deg=4:14 hind.j3.lead_cycles=-0.1:0.3
"""
from __future__ import annotations

import argparse
import copy
import itertools
import sys

import numpy as np

from cpg_core.config import load_yaml
from cpg_core.mapping import mapping_from_dict
from cpg_core.profile import load_robot_profile
from sim_bridge.runner import run_gait

GROUPS = {"all": ("LF", "RF", "RH", "LH"), "front": ("LF", "RF"), "hind": ("RH", "LH"),
          "LF": ("LF",), "RF": ("RF",), "RH": ("RH",), "LH": ("LH",)}


def candidate(base: dict, gait: str, values: dict[str, float]) -> dict:
    """The base mapping plus a per-gait override (gaits.<gait>.legs / frequency_hz) setting `values`."""
    d = copy.deepcopy(base)
    d["name"] = f"{base.get('name', 'mapping')}+{gait}" + "".join(f" {k}={v:g}" for k, v in values.items())
    spec: dict = {}
    for key, value in values.items():
        if key == "frequency_hz":
            spec["frequency_hz"] = value
            continue
        group, role, field = key.split(".")
        for leg in GROUPS[group]:
            spec.setdefault("legs", {}).setdefault(leg, {}).setdefault(role, {})[field] = value
    d.setdefault("gaits", {})[gait] = spec
    return d


def parse_fields(items: list[str]) -> tuple[list[str], list[list[float]], list[tuple[float, float]]]:
    keys, grids, ranges = [], [], []
    for item in items:
        key, _, spec = item.partition("=")
        if key != "frequency_hz":
            group, role, field = key.split(".")
            if group not in GROUPS or role not in ("j1", "j2", "j3"):
                raise SystemExit(f"field {key!r}: expected GROUP.ROLE.FIELD with GROUP in {list(GROUPS)}")
        keys.append(key)
        if ":" in spec:
            lo, hi = (float(v) for v in spec.split(":"))
            ranges.append((lo, hi))
            grids.append([])
        else:
            grids.append([float(v) for v in spec.split(",")])
            ranges.append((float("nan"), float("nan")))
    return keys, grids, ranges


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--gait", required=True)
    parser.add_argument("fields", nargs="*", help="GROUP.ROLE.FIELD=v1,v2 (grid) or =lo:hi (with --random)")
    parser.add_argument("--base", default="mapping_paper.yaml")
    parser.add_argument("--random", type=int, default=0, help="random candidates instead of the grid")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--friction", type=float, nargs="+", default=[0.9, 0.6, 1.2])
    parser.add_argument("--duration", type=float, default=12.0)
    parser.add_argument("--give-up-error", type=float, default=0.15,
                        help="skip a candidate's remaining frictions once a run's lag error exceeds this")
    args = parser.parse_args(argv)
    profile = load_robot_profile("aibo_ers7")
    base = load_yaml(args.base)
    keys, grids, ranges = parse_fields(args.fields)
    if args.random:
        rng = np.random.default_rng(args.seed)
        points = [[round(float(rng.uniform(lo, hi)), 3) if not grid else float(rng.choice(grid))
                   for grid, (lo, hi) in zip(grids, ranges)] for _ in range(args.random)]
    else:
        if any(not g for g in grids):
            raise SystemExit("ranges (lo:hi) need --random N")
        points = [list(p) for p in itertools.product(*grids)]
    results = []
    for point in points:
        values = dict(zip(keys, point))
        mapping = mapping_from_dict(candidate(base, args.gait, values), profile)
        runs = []
        for mu in args.friction:  # stop at the first run that already rules the candidate out
            runs.append(run_gait(args.gait, args.duration, mapping=mapping, friction=mu))
            r = runs[-1]
            if r.fell or not r.forward_speed_mps > 0 or not r.max_lag_error <= args.give_up_error:
                break
        ok = len(runs) == len(args.friction) and all(not r.fell and r.forward_speed_mps > 0 for r in runs)
        errors = [r.max_lag_error if r.max_lag_error == r.max_lag_error else 1.0 for r in runs]
        worst = max(errors)
        line = (f"{values}  ok={ok}  worst lag err {worst:.3f}  "
                + "  ".join(f"[mu {r.friction:.1f}: v {r.forward_speed_mps:+.3f} yaw {r.heading_drift_deg:+.0f} "
                            f"err {r.max_lag_error:.3f}{' FELL' if r.fell else ''}]" for r in runs))
        print(line, flush=True)
        results.append((ok, -worst, line))
    print("\nbest (last is best):")
    for _, _, line in sorted(results)[-3:]:
        print(line)
    return 0


if __name__ == "__main__":
    sys.exit(main())
