"""Run every benchmark in benchmarks/ (or those named with --only), print their tables, write JSON.

Each benchmarks/bench_<name>.py has `main(argv) -> int`, prints a table and writes bench_results/<name>.json.
Usage: make bench [BENCH_ARGS="--only core ros --quick"]
"""
from __future__ import annotations

import argparse
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--only", nargs="*", default=None, help="benchmark names (core, ros, sim, aibo, tuner)")
    parser.add_argument("--quick", action="store_true", help="shorter runs, for a smoke check")
    args = parser.parse_args()
    names = sorted(p.stem[len("bench_"):] for p in (ROOT / "benchmarks").glob("bench_*.py"))
    if args.only:
        names = [n for n in names if n in args.only]
    out_dir = ROOT / "bench_results"
    out_dir.mkdir(exist_ok=True)
    failed = []
    for name in names:
        print(f"\n=== benchmark: {name} ===", flush=True)
        cmd = [sys.executable, str(ROOT / "benchmarks" / f"bench_{name}.py"),
               "--json", str(out_dir / f"{name}.json")] + (["--quick"] if args.quick else [])
        if subprocess.run(cmd, cwd=ROOT).returncode != 0:
            failed.append(name)
    print(f"\nJSON results in {out_dir}/" + (f"; FAILED: {', '.join(failed)}" if failed else ""))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
