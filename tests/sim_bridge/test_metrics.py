"""Gait metrics on synthetic recordings with known answers (no simulator)."""
import math

import numpy as np
import pytest

from sim_bridge import metrics as m

LEGS = ("LF", "RF", "RH", "LH")   # the columns of the synthetic contacts (the profile order)
GAIT_LAGS = {"walk": {"LF": 0.0, "RF": 0.5, "RH": 0.25, "LH": 0.75},
             "trot": {"LF": 0.0, "RF": 0.5, "RH": 0.0, "LH": 0.5}}


def synthetic_contacts(t, freq, lags, duty):
    """Foot i is down while its cycle phase (f t - lag_i) mod 1 is in [0, duty): touchdown at phase 0."""
    phase = (freq * t[:, None] - np.asarray(lags)[None, :]) % 1.0
    return phase < duty


def test_debounce_fills_gaps_and_drops_blips_but_keeps_long_runs():
    c = np.array([0, 0, 0, 1, 1, 0, 1, 1, 1, 1, 0, 0, 0, 0, 1, 0, 0, 0], dtype=bool)
    out = m.debounce(c, 2)
    assert out.tolist() == [0, 0, 0, 1, 1, 1, 1, 1, 1, 1, 0, 0, 0, 0, 0, 0, 0, 0]
    assert m.debounce(c, 1).tolist() == c.tolist()


def test_touchdowns_and_duty_factor_of_a_square_wave():
    t = np.arange(0, 10, 0.001)
    c = synthetic_contacts(t, 2.0, [0.0], 0.75)[:, 0]
    td = m.touchdown_times(c, t)
    assert np.allclose(np.diff(td), 0.5, atol=2e-3)
    assert m.duty_factor(c) == pytest.approx(0.75, abs=0.01)


@pytest.mark.parametrize("gait", sorted(GAIT_LAGS))
def test_footfall_lags_recover_the_pattern(gait):
    t = np.arange(0, 8, 0.001)
    lags = [GAIT_LAGS[gait][leg] for leg in LEGS]
    c = synthetic_contacts(t, 2.0, lags, 0.6)
    tds = [m.touchdown_times(c[:, k], t) for k in range(4)]
    got, coherence, strides = m.footfall_lags(tds, 2.0)
    assert strides >= 15
    assert np.all(np.abs(m.wrap_cycles(got - np.array(lags))) < 0.005)
    assert np.all(coherence > 0.99)


def test_footfall_lags_detect_a_wrong_pattern():
    t = np.arange(0, 8, 0.001)
    c = synthetic_contacts(t, 2.0, [0.0, 0.5, 0.1, 0.6], 0.6)  # hind legs 0.15 cycle late for a walk
    got, _, _ = m.footfall_lags([m.touchdown_times(c[:, k], t) for k in range(4)], 2.0)
    err = m.wrap_cycles(got - np.array([0.0, 0.5, 0.25, 0.75]))
    assert err[2] == pytest.approx(-0.15, abs=0.005) and err[3] == pytest.approx(-0.15, abs=0.005)


def test_footfall_lags_ignore_a_missed_and_an_extra_step():
    t = np.arange(0, 8, 0.001)
    lags = [0.0, 0.5, 0.25, 0.75]
    c = synthetic_contacts(t, 2.0, lags, 0.6)
    c[(t > 3.0) & (t < 3.5), 1] = True         # RF misses a lift-off: one step less
    c[(t > 5.1) & (t < 5.12), 2] = False        # RH chatter: a 20 ms flight inside stance
    clean = [m.debounce(c[:, k], 50) for k in range(4)]  # 0.1 cycle at 1 kHz, 2 Hz
    got, coherence, _ = m.footfall_lags([m.touchdown_times(x, t) for x in clean], 2.0)
    assert np.all(np.abs(m.wrap_cycles(got - np.array(lags))) < 0.005)


def test_circular_mean_wraps_around_zero():
    lag, r = m.circular_mean_cycles(np.array([0.98, 0.02, 0.99, 0.01]))
    assert min(lag, 1 - lag) < 1e-9 and r > 0.99


def test_planar_motion_in_the_start_heading_frame():
    yaw0 = math.radians(30)
    s = np.linspace(0, 1, 101)
    xy = np.c_[np.cos(yaw0) * s, np.sin(yaw0) * s] + np.c_[-np.sin(yaw0), np.cos(yaw0)] * 0.1 * s[:, None]
    yaw = yaw0 + np.linspace(0, 0.2, 101)
    v, lateral, heading = m.planar_motion(xy, yaw, 2.0)
    assert v == pytest.approx(0.5) and lateral == pytest.approx(0.1) and heading == pytest.approx(0.2)


def test_tilt_and_fall_detection():
    angles = np.array([0.0, 0.3, 0.6])
    quat = np.c_[np.sin(angles / 2), np.zeros(3), np.zeros(3), np.cos(angles / 2)]  # roll about x
    roll, pitch, yaw = m.tilt_from_quaternions(quat)
    assert np.allclose(roll, angles) and np.allclose(pitch, 0) and np.allclose(yaw, 0)
    assert m.fall_index(roll, pitch, np.full(3, 0.14), 0.14) == 2
    assert m.fall_index(np.zeros(3), np.zeros(3), np.array([0.14, 0.08, 0.06]), 0.14) == 2
    assert m.fall_index(np.zeros(3), np.zeros(3), np.full(3, 0.14), 0.14) is None


def test_cost_of_transport_and_its_undefined_case():
    power = np.full(1000, 3.0)  # 3 W for 1 s
    assert m.cost_of_transport(power, 0.001, 1.5, 0.5) == pytest.approx(3.0 / (1.5 * 9.81 * 0.5))
    assert math.isnan(m.cost_of_transport(power, 0.001, 1.5, -0.1))


def test_compute_metrics_end_to_end_and_json_safe():
    t = np.arange(0, 12, 0.005)
    ct = np.arange(0, 12, 0.001)
    lags = [GAIT_LAGS["walk"][leg] for leg in LEGS]
    xyz = np.c_[0.1 * t, np.zeros_like(t), np.full_like(t, 0.14)]
    quat = np.tile([0, 0, 0, 1.0], (t.size, 1))
    r = m.compute_metrics(gait="walk", mapping="paper", frequency_hz=2.0, expected_lags=GAIT_LAGS["walk"],
                          t=t, xyz=xyz, quat=quat, power_w=np.ones_like(t), contact_t=ct,
                          contacts=synthetic_contacts(ct, 2.0, lags, 0.75), nominal_height=0.14, mass_kg=1.6,
                          warmup_s=2.0, friction=0.9)
    assert r.forward_speed_mps == pytest.approx(0.1, rel=1e-6)
    assert not r.fell and r.strides >= 10 and r.max_lag_error < 0.01
    assert all(abs(d - 0.75) < 0.01 for d in r.duty_factor.values())
    assert r.cost_of_transport == pytest.approx(1.0 / (1.6 * 9.81 * 0.1), rel=0.01)
    d = r.to_dict()
    assert d["footfall_lag"]["RH"] == pytest.approx(0.25, abs=0.01) and "series" not in d


def test_compute_metrics_reports_a_fall_and_stops_measuring_there():
    t = np.arange(0, 6, 0.005)
    xyz = np.c_[0.1 * t, np.zeros_like(t), np.where(t < 4.0, 0.14, 0.03)]
    quat = np.tile([0, 0, 0, 1.0], (t.size, 1))
    ct = np.arange(0, 6, 0.001)
    r = m.compute_metrics(gait="trot", mapping="paper", frequency_hz=2.0, expected_lags=GAIT_LAGS["trot"],
                          t=t, xyz=xyz, quat=quat, power_w=np.zeros_like(t), contact_t=ct,
                          contacts=np.ones((ct.size, 4), bool), nominal_height=0.14, mass_kg=1.6,
                          warmup_s=1.0, friction=0.9)
    assert r.fell and r.fall_time_s == pytest.approx(4.0, abs=0.01)
    assert r.window_s == pytest.approx(3.0, abs=0.01)
    assert r.to_dict()["footfall_lag"]["LF"] is None  # no strides: no lag, reported as null
