"""Acceptance (issue 5): walk and trot for the full 60 s simulated each, pace and bound reported.

The issue asks for 60 s runs: no fall (|roll|, |pitch| < 0.5 rad, trunk above half its height: the runner's fall
detector, config/sim_physics.yaml `fall`), forward motion, and footfall lags from contacts within +-0.05 cycle of
the gait table. tests/sim_bridge/test_locomotion.py checks 15 s; slow drift of the lags only shows over the
whole minute, so this file runs the minute (about 5 s wall per gait on this machine).
"""
import math

import pytest

from cpg_core import load_gait_table, load_yaml
from sim_bridge.metrics_table import metrics_table
from sim_bridge.runner import run_gait, runner_defaults

pytestmark = pytest.mark.sim

FULL_S = 60.0
GAITS = load_gait_table()


@pytest.mark.parametrize("gait", ["walk", "trot"])
def test_sixty_seconds_without_a_fall_forward_and_on_the_gait_table(gait):
    fall = load_yaml("sim_physics.yaml")["fall"]
    assert fall["max_tilt_rad"] == 0.5 and fall["min_height_fraction"] == 0.5   # the fall criteria
    m = run_gait(gait, FULL_S, mapping=runner_defaults()["mapping"], seed=0)
    assert m.duration_s == pytest.approx(FULL_S) and not m.fell, m.fall_time_s
    assert m.forward_speed_mps > 0.0, m.forward_speed_mps
    assert m.expected_lag == {leg: GAITS[gait].lag(leg) for leg in GAITS.legs}
    assert m.strides >= 100                                   # ~2 Hz over the 57 s window
    assert m.max_lag_error <= 0.05, (gait, m.footfall_lag, m.lag_error)


@pytest.mark.parametrize("gait", ["pace", "bound"])
def test_pace_and_bound_report_the_same_metrics(gait):
    m = run_gait(gait, 5.0, mapping=runner_defaults()["mapping"], seed=0, warmup_s=1.0)
    d = m.to_dict()
    for key in ("forward_speed_mps", "lateral_drift_m", "heading_drift_deg", "roll_rms_rad", "pitch_rms_rad",
                "cost_of_transport"):
        assert isinstance(d[key], (float, type(None))), (key, d[key])
    assert isinstance(m.fell, bool) and (m.fall_time_s is None) == (not m.fell)
    assert set(m.duty_factor) == set(m.footfall_lag) == set(GAITS.legs)
    assert m.expected_lag == {leg: GAITS[gait].lag(leg) for leg in GAITS.legs}
    assert all(math.isfinite(v) for v in (m.forward_speed_mps, m.roll_rms_rad, m.pitch_rms_rad))
    row = [line for line in metrics_table([m]).splitlines() if gait in line]
    assert row, metrics_table([m])


def test_installed_command_prints_a_metrics_table_per_gait():
    import subprocess

    from support.processes import executable_path, ros_env
    exe = executable_path("sim_bridge", "sim_gait_metrics")
    out = subprocess.run([str(exe), "--gaits", "walk", "trot", "pace", "bound", "--duration", "2"],
                         capture_output=True, text=True, timeout=60, env=ros_env())
    assert out.returncode == 0, out.stderr
    lines = out.stdout.splitlines()
    header = next(l for l in lines if l.split()[:2] == ["gait", "mapping"])
    for column in ("v m/s", "lat m", "yaw deg", "roll rms", "pitch rms", "fell", "lags", "duty", "CoT"):
        assert column in header, header
    rows = {l.split()[0]: l for l in lines[lines.index(header) + 1:] if l.strip()}
    assert set(rows) == {"walk", "trot", "pace", "bound"}, rows
