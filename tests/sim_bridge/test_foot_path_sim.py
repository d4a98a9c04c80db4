"""The foot-path mapping sim_feet on the simulated robot (sans-ROS runner): every gait lands on its footfall pattern
and goes forward, the trot, walk and pace level, and cmd_vel turns the trot at the commanded rate (README "The
foot-path mapping sim_feet")."""
import math

import numpy as np
import pytest

from sim_bridge.drive import Drive
from sim_bridge.runner import run_gait

pytestmark = pytest.mark.sim


def test_the_foot_path_trot_lands_on_its_pattern_and_stays_level():
    m = run_gait("trot", 10.0, mapping="sim_feet", warmup_s=3.0)
    assert not m.fell and m.forward_speed_mps > 0.1, m.forward_speed_mps
    # 2 Hz is the middle of the grid, where the trimmed trot lands within 0.02 cycle (grid floor 0.05)
    assert m.max_lag_error < 0.05, (m.footfall_lag, m.expected_lag)
    assert math.degrees(max(m.roll_rms_rad, m.pitch_rms_rad)) < 4.0
    assert min(m.duty_factor.values()) > 0.4


@pytest.mark.parametrize("frequency_hz, amplitude, min_speed", [(2.0, 0.8, 0.08), (1.5, 1.0, 0.06)])
def test_the_foot_path_walk_lands_on_its_pattern_and_stays_level(frequency_hz, amplitude, min_speed):
    """The walk is tuned per frequency (its 1.5 Hz knot once landed its hind feet 0.08-0.13 cycle early); at
    2 Hz / amplitude 0.8 and 1.5 Hz / 1.0 it lands within 0.03 cycle in the 30 s grid at every friction (floor 0.05)."""
    m = run_gait("walk", 10.0, mapping="sim_feet", frequency_hz=frequency_hz, amplitude=amplitude, warmup_s=3.0)
    assert not m.fell and m.forward_speed_mps > min_speed, m.forward_speed_mps
    assert m.max_lag_error < 0.05, (m.footfall_lag, m.expected_lag)
    assert math.degrees(max(m.roll_rms_rad, m.pitch_rms_rad)) < 4.0


def test_the_swaying_foot_path_pace_goes_forward_on_its_pattern():
    """Without sway every pace candidate went backwards (the trunk fell onto the swinging side's feet); with it the
    pace goes forward in every grid cell, and at 2.5 Hz, amplitude 0.8 lands within 0.02 cycle, level."""
    m = run_gait("pace", 10.0, mapping="sim_feet", frequency_hz=2.5, amplitude=0.8, warmup_s=3.0)
    assert not m.fell and m.forward_speed_mps > 0.08, m.forward_speed_mps
    assert m.max_lag_error < 0.05, (m.footfall_lag, m.expected_lag)
    assert math.degrees(max(m.roll_rms_rad, m.pitch_rms_rad)) < 4.0


def test_the_swaying_foot_path_bound_goes_forward_on_its_pattern():
    """The untuned bound went backwards in every cell; the tuned, swaying one goes forward in every cell, and at
    2 Hz, amplitude 1.2 lands within 0.01 cycle. It pitches (5 deg RMS there), so no level assertion."""
    m = run_gait("bound", 10.0, mapping="sim_feet", frequency_hz=2.0, amplitude=1.2, warmup_s=3.0)
    assert not m.fell and m.forward_speed_mps > 0.05, m.forward_speed_mps
    assert m.max_lag_error < 0.05, (m.footfall_lag, m.expected_lag)
    assert math.degrees(m.pitch_rms_rad) < 8.0


@pytest.mark.parametrize("yaw_rate", [0.3, -0.3])
def test_cmd_vel_turns_the_foot_path_trot_at_the_commanded_rate(yaw_rate):
    """The turn sweep: at 0.2 m/s the joint mapping's trot turns 23-26 % short of 0.3 rad/s; this one within 25 %."""
    m = run_gait("trot", 9.0, mapping="sim_feet", drive=Drive(lambda t: (0.2, yaw_rate), closed_loop=True),
                 warmup_s=3.0, record_series=True)
    s = m.series
    judged = s["t"] >= 4.0
    yaw = np.unwrap(s["yaw"][judged])
    rate = (yaw[-1] - yaw[0]) / (s["t"][judged][-1] - s["t"][judged][0])
    assert not m.fell
    assert np.sign(rate) == np.sign(yaw_rate) and abs(rate - yaw_rate) < 0.25 * abs(yaw_rate), rate
