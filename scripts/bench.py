"""Run every benchmark in BENCHMARKS (or those named with --only), print their tables, write JSON.

Each benchmarks/bench_<name>.py has `main(argv) -> int`, takes `--json PATH` and `--quick`, prints a table and
writes the JSON (with at least "benchmark" and "quick"). `make test` runs every registered benchmark's --quick
form (tests/benchmarks/test_bench_quick.py) and checks its JSON against the entry below.
Usage: make bench [BENCH_ARGS="--only core ros --quick"]
"""
from __future__ import annotations

import argparse
import subprocess
import sys
from dataclasses import dataclass
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
BENCH_DIR = ROOT / "benchmarks"


@dataclass(frozen=True)
class Benchmark:
    """benchmarks/bench_<name>.py and what its JSON must hold.

    keys: top-level JSON keys every run writes (besides "benchmark" and "quick").
    baseline: dotted path to the same-run baseline's measurement, a number that is > 0 when the baseline ran;
    `*` stands for every value of a mapping (e.g. one entry per rate).
    """
    name: str
    keys: tuple[str, ...]
    baseline: str

    @property
    def script(self) -> Path:
        return BENCH_DIR / f"bench_{self.name}.py"


# The registry. A new benchmark = its benchmarks/bench_<name>.py plus one line here (append at the end): `make bench`
# runs it and the smoke test in `make test` runs its --quick form. bench_machine comes first: it is the context.
BENCHMARKS: tuple[Benchmark, ...] = (
    Benchmark("machine", ("busy_loop", "sleep_overshoot"), "busy_loop.seconds"),
    Benchmark("core", ("tick", "batch"), "tick.pure_python_median_us"),
    Benchmark("ros", ("results",), "results.*.bare.messages"),
    Benchmark("aibo", ("frame_timing", "baseline_timer", "mock_throughput", "goals"), "baseline_timer.ticks"),
    Benchmark("sim", ("bare_physics", "gait_runner", "controller_only", "goal_met"), "bare_physics.steps_per_s"),
    Benchmark("sim_ros", ("results", "goal"), "results.bare_publisher.stamp_to_receive.n"),
    Benchmark("render", ("unrendered", "rendered_inline", "files"), "unrendered.rtf"),
    Benchmark("tuner", ("runner_overhead", "tuner_1_worker", "tuner_2_workers"), "runner_overhead.cpu_per_sim_s.bare"),
    Benchmark("soak", ("processes", "goals", "messages", "streams", "cpg_gaps_not_in_bare"), "messages.bare"),
    Benchmark("steering", ("straight", "ros", "goals", "open_loop"), "open_loop.runs"),
    Benchmark("feedback", ("pushes", "rough", "slopes", "flat", "fig5", "open_loop"), "open_loop.runs"),
    Benchmark("robots", ("results", "timestep_s"), "results.*.bare_pybullet.steps"),
)


def registered(name: str) -> Benchmark:
    for bench in BENCHMARKS:
        if bench.name == name:
            return bench
    raise KeyError(f"benchmark {name!r} is not registered: allowed {', '.join(b.name for b in BENCHMARKS)}")


def unregistered_scripts() -> list[Path]:
    """benchmarks/bench_*.py files with no entry in BENCHMARKS (neither run nor smoke-tested)."""
    names = {b.name for b in BENCHMARKS}
    return sorted(p for p in BENCH_DIR.glob("bench_*.py") if p.stem[len("bench_"):] not in names)


def lookup(data: object, path: str) -> list:
    """The values at a dotted path of a JSON document (`*` = every value of a mapping); KeyError if absent."""
    values = [data]
    for part in path.split("."):
        if part == "*":
            values = [v for d in values for v in d.values()]
        else:
            values = [d[part] for d in values]
    return values


def command(bench: Benchmark, json_path: Path, quick: bool) -> list[str]:
    """The command line that runs one benchmark (the smoke test runs bench.py itself, which uses this)."""
    return [sys.executable, str(bench.script), "--json", str(json_path)] + (["--quick"] if quick else [])


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--only", nargs="*", default=None, metavar="NAME",
                        help=f"benchmark names ({', '.join(b.name for b in BENCHMARKS)})")
    parser.add_argument("--quick", action="store_true", help="a few seconds each, for a smoke check")
    parser.add_argument("--out", type=Path, default=ROOT / "bench_results", help="folder of the JSON files")
    args = parser.parse_args(argv)
    stray = unregistered_scripts()
    if stray:
        print(f"error: {', '.join(p.name for p in stray)} not registered in BENCHMARKS (scripts/bench.py)",
              file=sys.stderr)
        return 2
    try:
        selected = [registered(n) for n in args.only] if args.only else list(BENCHMARKS)
    except KeyError as exc:
        print(f"error: {exc.args[0]}", file=sys.stderr)
        return 2
    args.out.mkdir(parents=True, exist_ok=True)
    failed = []
    for bench in selected:
        print(f"\n=== benchmark: {bench.name} ===", flush=True)
        if subprocess.run(command(bench, args.out / f"{bench.name}.json", args.quick), cwd=ROOT).returncode != 0:
            failed.append(bench.name)
    print(f"\nJSON results in {args.out}/" + (f"; FAILED: {', '.join(failed)}" if failed else ""))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
