"""Every benchmark in scripts/bench.py's BENCHMARKS runs in its --quick form the way `make bench` runs it, and
writes its JSON: the keys of its registry entry and a same-run baseline that was really measured.

Only that: the speed goals stay in the benchmarks' own output and never decide this test (on a shared or slow
machine they fail for reasons the benchmark reports). What this catches is a benchmark that no longer runs,
e.g. after a node parameter was renamed. A new benchmark joins by its one line in BENCHMARKS.
"""
from __future__ import annotations

import json
import math
import subprocess
import sys
import time
from pathlib import Path

import pytest

import bench   # scripts/bench.py (tests/conftest.py puts scripts/ on sys.path)

REPO = Path(__file__).resolve().parents[2]
TIMEOUT_S = 180     # a hang, not a slow run: --quick takes seconds


def run_bench(*args: str, out: Path) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, str(REPO / "scripts" / "bench.py"), *args, "--out", str(out)],
                          cwd=REPO, capture_output=True, text=True, timeout=TIMEOUT_S)


def test_every_benchmark_script_is_registered():
    stray = [p.name for p in bench.unregistered_scripts()]
    assert not stray, f"{stray} have no entry in BENCHMARKS (scripts/bench.py): neither run nor smoke-tested"


def test_an_unknown_benchmark_name_is_refused_with_the_allowed_ones(tmp_path):
    proc = run_bench("--quick", "--only", "nosuch", out=tmp_path)
    assert proc.returncode == 2
    assert "'nosuch'" in proc.stderr and all(b.name in proc.stderr for b in bench.BENCHMARKS)


@pytest.mark.ros
@pytest.mark.parametrize("entry", bench.BENCHMARKS, ids=lambda b: b.name)
def test_quick_form_runs_and_writes_its_json_with_the_baseline(entry, tmp_path):
    start = time.monotonic()
    proc = run_bench("--quick", "--only", entry.name, out=tmp_path)
    took = time.monotonic() - start
    assert proc.returncode == 0, (f"bench {entry.name} --quick exited {proc.returncode} after {took:.1f} s\n"
                                  f"{proc.stdout[-4000:]}\n{proc.stderr[-4000:]}")
    data = json.loads((tmp_path / f"{entry.name}.json").read_text())
    assert data.get("benchmark") == entry.name and data.get("quick") is True, \
        f"JSON names {data.get('benchmark')!r}, quick={data.get('quick')!r}"
    missing = [k for k in entry.keys if k not in data]
    assert not missing, f"{entry.name}.json lacks {missing}; it has {sorted(data)}"
    baseline = bench.lookup(data, entry.baseline)
    assert baseline and all(isinstance(v, (int, float)) and math.isfinite(v) and v > 0 for v in baseline), \
        f"same-run baseline {entry.baseline} not measured: {baseline}"
    print(f"bench {entry.name} --quick: {took:.1f} s")
