"""cpg_core.limits: joint targets never faster than max_velocity, continuous, and the controller applies it."""
import math

import numpy as np
import pytest

from cpg_core import CpgConfigError, LocomotionController
from cpg_core.errors import quote
from cpg_core.limits import VelocityLimiter


def test_a_jump_is_spread_at_max_velocity_and_slow_targets_pass_unchanged():
    lim = VelocityLimiter(np.array([1.0, 2.0]), np.zeros(2))
    pos, vel, n = lim.apply(np.array([1.0, 0.001]), np.array([0.0, 0.1]), 0.01)
    assert n == 1 and pos == pytest.approx([0.01, 0.001]) and vel == pytest.approx([1.0, 0.1])
    for _ in range(200):
        pos, vel, n = lim.apply(np.array([1.0, 0.001]), np.array([0.0, 0.1]), 0.01)
    assert pos == pytest.approx([1.0, 0.001]) and n == 0       # arrived, then follows exactly
    stats = lim.stats()
    assert stats.ticks == 201 and 0 < stats.limited_fraction < 1


def test_velocities_are_capped_and_the_worst_commanded_ratio_is_reported():
    lim = VelocityLimiter(np.array([2.0]), np.zeros(1))
    _, vel, _ = lim.apply(np.zeros(1), np.array([-6.0]), 0.005)
    assert vel == pytest.approx([-2.0])
    assert lim.stats().worst_ratio == pytest.approx(3.0)
    assert lim.reset_worst() == pytest.approx(3.0) and lim.reset_worst() == 0.0
    assert lim.stats().worst_ratio == pytest.approx(3.0)        # the total survives a window reset


@pytest.mark.parametrize("bad", [np.array([1.0, 0.0]), np.array([1.0, math.nan]), np.array([-1.0, 1.0])])
def test_bad_limits_and_steps_are_rejected(bad):
    with pytest.raises(CpgConfigError, match="max_velocity"):
        VelocityLimiter(bad, np.zeros(2))
    with pytest.raises(CpgConfigError, match="dt"):
        VelocityLimiter(np.ones(2), np.zeros(2)).apply(np.zeros(2), np.zeros(2), 0.0)


@pytest.mark.parametrize("gait,frequency_hz,amplitude", [("walk", None, 1.0), ("trot", 5.0, 1.5)])
def test_controller_targets_stay_within_max_velocity(gait, frequency_hz, amplitude):
    raw = LocomotionController(mapping="sim_tuned", gait=gait, frequency_hz=frequency_hz, amplitude=amplitude,
                               limit_velocity=False)
    ctrl = LocomotionController(mapping="sim_tuned", gait=gait, frequency_hz=frequency_hz, amplitude=amplitude,
                                limit_velocity=True)
    vmax = ctrl.profile.max_velocity
    dt = 0.005
    prev = ctrl.targets.positions.copy()
    raw_ratio = 0.0
    for _ in range(400):
        t = ctrl.step(dt)
        raw_ratio = max(raw_ratio, float(np.max(np.abs(raw.step(dt).velocities) / vmax)))
        assert np.all(np.abs(t.positions - prev) <= vmax * dt * (1 + 1e-12))
        assert np.all(np.abs(t.velocities) <= vmax)
        assert np.all(t.positions <= ctrl.profile.upper) and np.all(t.positions >= ctrl.profile.lower)
        prev = t.positions.copy()
    assert raw_ratio > 1.5                                         # the raw targets do break the limit
    assert ctrl.velocity_limiter.stats().worst_ratio == pytest.approx(raw_ratio, rel=1e-6)


def test_quote_keeps_a_short_escaped_prefix_of_any_value():
    assert quote("walk") == "'walk'"
    assert quote("walk\x00trot") == "'walk\\x00trot'"
    long = quote("g" * 1_000_000)
    assert len(long) < 100 and "1000000 characters" in long
    assert len(quote(list(range(10_000)))) < 100
    assert "is not allowed" in str(CpgConfigError("gait", "x" * 10**6, "one of [walk]"))
    assert len(str(CpgConfigError("gait", "x" * 10**6, "one of [walk]"))) < 200


def test_measure_only_passes_targets_unchanged_and_counts_what_would_be_limited():
    # cpg_node's default (limit_joint_velocity false): the ratio is measured, the targets are not touched
    lim = VelocityLimiter(np.array([2.0]), np.zeros(1), enforce=False)
    assert lim.stats().limited_fraction == 0.0 and lim.stats().worst_ratio == 0.0     # nothing seen yet
    jump = np.array([5.0])
    pos, vel, n = lim.apply(jump, np.array([-6.0]), 0.01)
    assert pos is jump and vel[0] == -6.0 and n == 0
    for v in (2.0, 0.1, 3.0, 2.2):     # exactly at the limit (not over it), under it, over it twice
        lim.apply(np.array([5.0]), np.array([v]), 0.01)
    stats = lim.stats()
    assert (stats.ticks, stats.limited_ticks) == (5, 3) and stats.worst_ratio == pytest.approx(3.0)
    assert lim.reset_worst() == pytest.approx(3.0)           # a smaller ratio later does not replace the worst
    lim.apply(np.array([5.0]), np.array([0.1]), 0.01)
    assert lim.reset_worst() == pytest.approx(0.05) and lim.stats().worst_ratio == pytest.approx(3.0)


def test_a_jump_down_is_limited_too_and_a_new_dt_gives_a_new_step_bound():
    lim = VelocityLimiter(np.array([3.0]), np.zeros(1))
    pos, vel, n = lim.apply(np.array([-1.0]), np.array([0.0]), 0.01)
    assert n == 1 and pos == pytest.approx([-0.03]) and vel == pytest.approx([-3.0])
    pos, vel, n = lim.apply(np.array([-1.0]), np.array([0.0]), 0.02)   # a longer step moves further
    assert n == 1 and pos == pytest.approx([-0.09])
    assert lim.stats().limited_ticks == 2 and lim.stats().worst_ratio == 0.0   # asked for no speed at all
    with pytest.raises(CpgConfigError, match="dt"):
        lim.apply(np.zeros(1), np.zeros(1), -0.01)


@pytest.mark.parametrize("vmax, initial, match", [
    (np.ones((2, 2)), np.zeros((2, 2)), "max_velocity"),    # not one speed per joint
    (np.array(1.0), np.zeros(()), "max_velocity"),
    (np.ones(2), np.zeros(3), "initial"),                   # not one start position per joint
    (np.ones(2), np.zeros(1), "initial"),
])
def test_limits_and_start_positions_of_the_wrong_shape_are_rejected(vmax, initial, match):
    with pytest.raises(CpgConfigError, match=match):
        VelocityLimiter(vmax, initial)


def test_the_first_window_reports_its_own_worst_ratio():
    lim = VelocityLimiter(np.array([2.0]), np.zeros(1))
    lim.apply(np.zeros(1), np.array([0.1]), 0.01)
    assert lim.reset_worst() == pytest.approx(0.05)
