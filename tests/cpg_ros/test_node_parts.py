"""The node's ROS-free parts: defaults from the one params file, command validation, loop timing."""
from __future__ import annotations

import math

import pytest

from cpg_core import CpgConfigError, load_yaml
from cpg_node_kit.parameters import load_defaults
from cpg_ros.timing import RateMonitor, StepClock
from cpg_ros.validation import check_gait, check_number, check_range


def test_defaults_come_from_the_params_file():
    defaults, descriptions = load_defaults("cpg_node.yaml", "cpg_node")
    assert defaults == load_yaml("cpg_node.yaml")["/**"]["ros__parameters"]
    assert {"gait", "amplitude", "rate_hz", "max_step_s", "frequency_range_hz", "amplitude_range"} <= set(defaults)
    assert all(descriptions.get(name) for name in defaults), "every parameter is described in the file"


@pytest.mark.parametrize("value", [float("nan"), float("inf"), -1.0, 0.0, 5.0001, True, "2", None])
def test_check_number_rejects_with_value_and_range(value):
    with pytest.raises(CpgConfigError) as err:
        check_number("frequency_hz", value, (0.1, 5.0), "Hz")
    assert repr(value) in str(err.value) and "[0.1, 5] Hz" in str(err.value)


def test_check_number_accepts_integers_and_bounds():
    assert check_number("frequency_hz", 2, (0.1, 5.0)) == 2.0
    assert check_number("frequency_hz", 5.0, (0.1, 5.0)) == 5.0


@pytest.mark.parametrize("value", ["gallop", "", "Walk", None, 3])
def test_check_gait(value):
    with pytest.raises(CpgConfigError, match="one of \\['walk', 'trot'\\]"):
        check_gait(value, ("walk", "trot"))
    assert check_gait("trot", ("walk", "trot")) == "trot"


@pytest.mark.parametrize("value", [[1.0], [2.0, 1.0], [0.0, math.inf], "ab", 3])
def test_check_range(value):
    with pytest.raises(CpgConfigError):
        check_range("frequency_range_hz", value)
    assert check_range("r", [0, 5]) == (0.0, 5.0)


def test_step_clock_measures_and_clamps():
    clock = StepClock(nominal_step_s=0.005, max_step_s=0.05)
    assert clock.step(1_000_000_000) == 0.005                 # first tick: one nominal period
    assert clock.step(1_007_000_000) == pytest.approx(0.007)  # measured, not nominal
    assert clock.step(3_000_000_000) == 0.05 and clock.clamped_steps == 1   # a 2 s stall
    assert clock.step(2_000_000_000) == 0.0 and clock.backward_jumps == 1   # clock reset
    assert clock.step(2_005_000_000) == pytest.approx(0.005)


def test_rate_monitor_statistics():
    mon = RateMonitor(100.0)
    for k in range(101):
        mon.tick(k * 10_000_000 + (2_000_000 if k == 50 else 0))
    stats = mon.summary()
    assert stats.ticks == 100 and stats.rate_hz == pytest.approx(100.0)
    assert stats.jitter_p50_s == pytest.approx(0.0, abs=1e-9) and stats.jitter_max_s == pytest.approx(0.002)
    mon.tick(1_010_000_000)       # the next window continues from the last tick
    assert mon.summary().ticks == 1
