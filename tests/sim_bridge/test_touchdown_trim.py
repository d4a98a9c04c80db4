"""sim_touchdown_trim: the hind loci's touchdown phase moves against the hind footfalls' measured lag error, and
what it writes is a loadable foot-path mapping with the trim as a schedule over frequency x amplitude."""
import subprocess

import numpy as np
import pytest

from cpg_core.config import load_yaml
from cpg_core.mapping import mapping_from_dict
from cpg_core.profile import load_robot_profile
from sim_bridge.touchdown_trim import calibrate, hind_lag_errors
from support.processes import executable_path, ros_env

pytestmark = pytest.mark.sim

PROFILE = load_robot_profile("aibo_ers7")


def test_the_trim_moves_against_the_measured_hind_error_and_keeps_the_best_iteration():
    data = load_yaml("mapping_sim_feet.yaml")
    data["gaits"]["trot"]["foot_path"]["hind"]["touchdown_phase_cycles"] = -0.05   # hind feet land late
    grid = {"frequencies_hz": [2.0], "amplitudes": [1.0], "frictions": [0.9], "duration_s": 5.0}
    best, history = calibrate(data, "trot", grid, iterations=2, gain=0.45, duration_s=5.0, log=lambda s: None)
    first, second = history
    assert first["trim"] == [[-0.05]]
    assert first["hind_error"][0][0] > 0.02            # late: positive error
    np.testing.assert_allclose(second["trim"], np.array(first["trim"]) + 0.45 * np.array(first["hind_error"]),
                               atol=1e-4)
    assert abs(second["hind_error"][0][0]) < abs(first["hind_error"][0][0])   # the trim took some of it out
    assert best is second["data"]
    trim = best["gaits"]["trot"]["foot_path"]["hind"]["touchdown_phase_cycles"]
    assert trim["frequency_hz"] == [2.0] and trim["amplitude"] == [1.0]
    assert mapping_from_dict(best, PROFILE).for_gait("trot").foot_path.scheduled


def test_a_leg_without_footfalls_is_left_out_of_the_hind_error_not_a_crash():
    """A cell where a hind foot never lifts has no lag to time (None, or NaN after JSON); the knot then averages
    the legs and cells that have one, and a knot with none stays NaN (no change of trim there)."""
    def cell(f, rh, lh):
        return {"frequency_hz": f, "amplitude": 1.0, "lag_error": {"LF": 0.0, "RH": rh, "LH": lh}}
    cells = [cell(2.0, None, 0.1), cell(2.0, float("nan"), 0.3), cell(2.5, None, None)]
    errors = hind_lag_errors(cells, [2.0, 2.5], [1.0], ("RH", "LH"))
    assert errors[0, 0] == pytest.approx(0.2) and np.isnan(errors[0, 1])


def test_a_joint_mapping_is_refused_with_exit_2(tmp_path):
    out = subprocess.run([str(executable_path("sim_bridge", "sim_touchdown_trim")), "--mapping", "sim_gaits",
                          "--gait", "trot", "--out", str(tmp_path / "m.yaml")],
                         capture_output=True, text=True, env=ros_env(), timeout=60)
    assert out.returncode == 2, out.stderr
    assert "a foot-path mapping" in out.stderr and not (tmp_path / "m.yaml").exists()
