"""bench_ros measures command latency by spotting the first target that departs from the trajectory's own cubic
extrapolation. Proven here on the real controller with jittered steps: silent before a gait switch, and the very
first step after it stands out by more than the benchmark's factor."""
from __future__ import annotations

import importlib.util
from pathlib import Path

import numpy as np
import pytest

from cpg_core import LocomotionController

BENCH = Path(__file__).resolve().parents[2] / "benchmarks" / "bench_ros.py"


@pytest.fixture(scope="module")
def bench_ros():
    spec = importlib.util.spec_from_file_location("bench_ros", BENCH)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


@pytest.mark.parametrize("rate_hz", [200.0, 1000.0])
def test_first_target_after_a_gait_switch_is_detected(bench_ros, rate_hz):
    ctrl = LocomotionController(limit_velocity=False)   # as bench_ros runs cpg_node: smooth raw targets
    rng = np.random.default_rng(7)
    rows, t_ns, switch_row = [], 0, None
    for k in range(int(1.0 * rate_hz)):
        dt = (1.0 / rate_hz) * (1.0 + 0.3 * rng.uniform(-1, 1)) * (3.0 if k % 40 == 5 else 1.0)  # jitter, skips
        t_ns += int(dt * 1e9)
        if k == int(0.8 * rate_hz):
            ctrl.set_gait("trot")
            switch_row = len(rows)
        rows.append((0, 0, t_ns, tuple(ctrl.step(dt).positions)))
    history = rows[switch_row - int(bench_ros.HISTORY_S * rate_hz):switch_row]
    threshold = bench_ros.DETECT_FACTOR * np.percentile(bench_ros._extrapolation_residuals(history),
                                                       bench_ros.DETECT_PERCENTILE)
    before = [bench_ros._residual(rows[i - 4:i], rows[i]) for i in range(switch_row - 50, switch_row)]
    assert max(before) < threshold
    assert bench_ros._residual(rows[switch_row - 4:switch_row], rows[switch_row]) > threshold
