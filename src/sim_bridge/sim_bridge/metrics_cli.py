"""Command ``sim_gait_metrics``: simulate gaits with sim_bridge.runner and print a metrics table per gait.

``--json`` for JSON, ``--report DIR`` for the README's table and pictures (sim_bridge.report).
"""
from __future__ import annotations

import argparse
import json
import sys
from typing import Sequence

from cpg_core.errors import CpgConfigError

from .metrics_table import metrics_table
from .runner import run_gait, runner_defaults


def main(argv: Sequence[str] | None = None) -> int:
    defaults = runner_defaults()
    parser = argparse.ArgumentParser(description="Simulate CPG gaits on the PyBullet robot and print metrics.")
    parser.add_argument("--gaits", nargs="+", default=["walk", "trot", "pace", "bound"])
    parser.add_argument("--profile", default="aibo_ers7", help="robot profile (config/<name>.yaml)")
    parser.add_argument("--frequency", type=float, help="gait frequency, Hz (default: the mapping's)")
    parser.add_argument("--mappings", nargs="+",
                        help="mapping profiles (config/mapping_<name>.yaml), e.g. paper sim_tuned (default: the "
                             "profile's runner mapping)")
    parser.add_argument("--duration", type=float, default=float(defaults["duration_s"]), help="simulated s per run")
    parser.add_argument("--friction", type=float, nargs="+", default=[None], help="foot friction value(s)")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--json", metavar="PATH", help="also write the metrics as JSON ('-' for stdout only)")
    parser.add_argument("--report", metavar="DIR", help="write table.md and PNG figures for the README to DIR")
    args = parser.parse_args(argv)
    try:
        args.mappings = args.mappings or [runner_defaults(profile=args.profile)["mapping"]]
    except CpgConfigError as exc:
        print(f"sim_gait_metrics: {exc}", file=sys.stderr)
        return 2
    if args.report:
        from .report import write_report
        write_report(args.report, gaits=args.gaits, mappings=args.mappings, duration_s=args.duration,
                     seed=args.seed, profile=args.profile, frequency_hz=args.frequency)
        return 0
    rows = []
    try:
        for mapping in args.mappings:
            for gait in args.gaits:
                for mu in args.friction:
                    m = run_gait(gait, args.duration, mapping=mapping, seed=args.seed, friction=mu,
                                 profile=args.profile, frequency_hz=args.frequency)
                    rows.append(m)
                    if args.json != "-":
                        print(f"# {gait} / {mapping}: {m.duration_s:.1f} s simulated in {m.wall_time_s:.1f} s",
                              file=sys.stderr, flush=True)
    except CpgConfigError as exc:
        print(f"sim_gait_metrics: {exc}", file=sys.stderr)
        return 2
    data = [m.to_dict() for m in rows]
    if args.json == "-":
        print(json.dumps(data, indent=2))
        return 0
    print(metrics_table(rows))
    if args.json:
        with open(args.json, "w", encoding="utf-8") as f:
            json.dump(data, f, indent=2)
    return 0


if __name__ == "__main__":
    sys.exit(main())
